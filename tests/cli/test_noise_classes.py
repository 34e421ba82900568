"""Noise classes and merges of the class table (--classes): LAS/LAZ points of noise classes are
left out on reading, never run nor scored; a table's merges act as --class-map's."""

import json

import numpy as np
import pytest

from cli_support import assert_error, grid_mesh, grid_points, las_bytes, read_ply, write_ply


@pytest.fixture
def noisy(tmp_path):
    """A 10 m grid, its points labeled 2 and 6 as LAS, and the same file with 300 noise points
    (7 and 18) among them, on the surface, on the class of the other side: wrong if scored."""
    vertices, faces = grid_mesh()
    points, labels = grid_points(count=3000)
    rng = np.random.default_rng(8)
    noise = np.column_stack([rng.uniform(1, 9, (300, 2)), np.zeros(300)])
    noise_labels = np.where(np.arange(300) % 3, 7, 18)
    order = rng.permutation(3300)  # the noise spread through the file
    noisy_points, noisy_labels = np.concatenate([points, noise])[order], np.concatenate([labels, noise_labels])[order]
    (tmp_path / "clean.las").write_bytes(las_bytes(points, labels))
    (tmp_path / "noisy.las").write_bytes(las_bytes(noisy_points, noisy_labels))
    # The noise as labels of a PLY cloud, which keeps them: 7 and 18 where 2 or 6 are.
    wrong = np.where(noisy_labels > 6, np.where(noisy_points[:, 0] < 5, 6, 2), noisy_labels)
    write_ply(tmp_path / "noisy.ply", noisy_points, vertex_properties={"label": wrong})
    return write_ply(tmp_path / "mesh.ply", vertices, faces), tmp_path


def test_noise_is_left_out_of_the_run_and_said_so(semcollapse, noisy):
    mesh, folder = noisy
    clean, dirty = folder / "clean_out.ply", folder / "noisy_out.ply"
    assert semcollapse("simplify", mesh, folder / "clean.las", "-o", clean, "--ratio", 0.3, "--quiet").returncode == 0
    run = semcollapse("simplify", mesh, folder / "noisy.las", "-o", dirty, "--ratio", 0.3)
    assert run.returncode == 0, run.stderr
    assert "points: 3000, labels from property 'classification' (2 classes); 300 of noise classes 7 (200), " \
           "18 (100), left out\n" in run.stdout, run.stdout
    assert dirty.read_bytes() == clean.read_bytes()


def test_evaluate_does_not_score_the_noise(semcollapse, noisy):
    mesh, folder = noisy
    result = folder / "result.ply"
    assert semcollapse("simplify", mesh, folder / "clean.las", "-o", result, "--ratio", 0.3, "--quiet").returncode == 0
    scores = {}
    for name in ["clean.las", "noisy.las", "noisy.ply"]:
        run = semcollapse("evaluate", mesh, folder / name, result, "--json")
        assert run.returncode == 0, run.stderr
        scores[name] = json.loads(run.stdout)
    assert scores["noisy.las"] == scores["clean.las"]
    assert scores["noisy.ply"]["wrong_point_percent"] > scores["clean.las"]["wrong_point_percent"] + 5
    table = semcollapse("evaluate", mesh, folder / "noisy.las", result)
    assert "; 300 of noise classes 7 (200), 18 (100), left out" in table.stdout, table.stdout


def test_a_table_without_noise_keeps_the_noise(semcollapse, noisy):
    mesh, folder = noisy
    result = folder / "result.ply"
    assert semcollapse("simplify", mesh, folder / "clean.las", "-o", result, "--ratio", 0.3, "--quiet").returncode == 0
    run = semcollapse("evaluate", mesh, folder / "noisy.las", result, "--classes", "generic")
    assert run.returncode == 0 and "noise" not in run.stdout, run.stderr
    assert "points: 3300, labels from property 'classification' (4 classes)" in run.stdout, run.stdout


# The ASPRS rows of the classes the three_classes scene uses, and its noise.
ASPRS_ROWS = [(3, "low vegetation", [170, 230, 120]), (4, "medium vegetation", [80, 190, 60]),
              (5, "high vegetation", [20, 120, 30]), (6, "building", [220, 60, 50]),
              (7, "low point (noise)", [255, 0, 255]), (18, "high noise", [255, 100, 180])]


def asprs_table(path, merges):
    """ASPRS_ROWS as a JSON table, 7 and 18 noise, with the merges {id: into}."""
    path.write_text(json.dumps([{"id": id, "name": name, "color": color, **({"noise": True} if id in (7, 18) else {}),
                                 **({"merge": merges[id]} if id in merges else {})} for id, name, color in ASPRS_ROWS]))
    return path


def test_a_table_merge_is_a_class_map(semcollapse, three_classes, tmp_path):
    mesh, points = three_classes
    table = asprs_table(tmp_path / "merged.json", {3: 4, 5: 4})
    by_table, by_map = tmp_path / "table.ply", tmp_path / "map.ply"
    common = ["--ratio", 0.3, "--quiet"]
    assert semcollapse("simplify", mesh, points, "-o", by_table, "--classes", table, *common).returncode == 0
    assert semcollapse("simplify", mesh, points, "-o", by_map, "--class-map", "3,4,5=4", *common).returncode == 0
    assert set(np.unique(read_ply(by_table)["face"]["label"])) == {4, 6}
    assert by_table.read_bytes() == by_map.read_bytes()
    scored = [json.loads(semcollapse("evaluate", mesh, points, by_table, *options, "--json").stdout)
              for options in (["--classes", table], ["--class-map", "3,4,5=4"], [])]
    assert scored[0] == scored[1] and scored[0]["wrong_point_percent"] < 2 < 30 < scored[2]["wrong_point_percent"]
    # --class-map overrides the table's merge of the labels it names, and keeps the others.
    over, expected = tmp_path / "over.ply", tmp_path / "expected.ply"
    assert semcollapse("simplify", mesh, points, "-o", over, "--classes", table, "--class-map", "5=6",
                       *common).returncode == 0
    assert semcollapse("simplify", mesh, points, "-o", expected, "--class-map", "3=4;5=6", *common).returncode == 0
    assert over.read_bytes() == expected.read_bytes()


@pytest.mark.parametrize("command", ["simplify", "evaluate", "mesh"])
def test_bad_roles_are_errors_naming_the_file(semcollapse, three_classes, tmp_path, command):
    mesh, points = three_classes
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps([{"id": 3, "name": "low", "color": [1, 2, 3], "noise": "yes"}]))
    args = {"simplify": [mesh, points, "-o", tmp_path / "out.ply", "--ratio", 0.3],
            "evaluate": [mesh, points, mesh], "mesh": [points, "-o", tmp_path / "out.ply"]}[command]
    assert_error(semcollapse(command, *args, "--classes", bad), 1, f"{bad}: entry 0: noise must be true or false")
    assert not (tmp_path / "out.ply").exists()
    assert_error(semcollapse(command, *args, "--classes", "asprs2"), 2, "unknown class table 'asprs2'")


def test_a_las_file_of_noise_alone_is_an_error(semcollapse, three_classes, tmp_path):
    mesh, _ = three_classes
    points, _ = grid_points(count=50)
    noise = tmp_path / "noise.las"
    noise.write_bytes(las_bytes(points, np.full(50, 18)))
    for args in (["simplify", mesh, noise, "-o", tmp_path / "out.ply", "--ratio", 0.3], ["mesh", noise, "-o", tmp_path / "out.ply"]):
        assert_error(semcollapse(*args), 1, f"{noise}: all 50 points are left out: 50 of noise classes (18)")
    assert not (tmp_path / "out.ply").exists()
