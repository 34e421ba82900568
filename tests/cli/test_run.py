"""Runs: the bundled example end to end (result file, summary, evaluate, Ctrl-C),
small runs for the other stopping criterion and LAS input, and the project's
acceptance test: the point cloud lowers the share of wrong points."""
import json
import re
import signal
import subprocess

import numpy as np
import pytest

from cli_support import EXAMPLE_MESH, EXAMPLE_POINTS, grid_points, las_bytes, read_ply

EDGES = 6000  # a fifth of the example's edges: a real simplification, in a minute or two
METRIC_KEYS = {
    "mean_original_to_result", "max_original_to_result", "mean_result_to_original", "max_result_to_original",
    "mean_distance", "max_distance", "wrong_point_percent", "floor_wrong_point_percent",
    "on_surface_wrong_point_percent", "off_surface_wrong_point_percent",
    "floor_on_surface_wrong_point_percent", "floor_off_surface_wrong_point_percent", "off_surface_points", "contour_length",
    "vertices", "edges", "faces",
    "unknown_faces", "non_manifold_edges", "border_edges", "degenerate_faces",
}
CLASSES = {2, 5, 6, 11}  # ground, high vegetation, building, road


def simplify_example(semcollapse, out, *options):
    result = semcollapse("simplify", EXAMPLE_MESH, EXAMPLE_POINTS, "-o", out, "--edges", EDGES, *options, timeout=900)
    assert result.returncode == 0, result.stderr
    return result


@pytest.fixture(scope="module")
def complete(semcollapse, tmp_path_factory):
    """The complete method on the example: (output path, CompletedProcess)."""
    out = tmp_path_factory.mktemp("complete") / "city.ply"
    return out, simplify_example(semcollapse, out)


@pytest.fixture(scope="module")
def geometric(semcollapse, tmp_path_factory):
    """The method without the point cloud (Table 1), quietly."""
    out = tmp_path_factory.mktemp("geometric") / "city.ply"
    return out, simplify_example(semcollapse, out, "--no-point-cloud", "--quiet", "--no-metrics")


def evaluate_json(semcollapse, result_path):
    run = semcollapse("evaluate", EXAMPLE_MESH, EXAMPLE_POINTS, result_path, "--json")
    assert run.returncode == 0, run.stderr
    return json.loads(run.stdout)


def summary(stdout, pattern):
    match = re.search(pattern, stdout, re.MULTILINE)
    assert match, f"no /{pattern}/ in:\n{stdout}"
    return match


def test_summary_matches_the_written_file(complete):
    out, run = complete
    faces = read_ply(out)["face"]
    output = summary(run.stdout, r"^output: +(\d+) faces, (\d+) edges")
    assert int(output[1]) == len(faces)
    assert int(output[2]) <= EDGES
    summary(run.stdout, r"^stopped: +target edges$")
    summary(run.stdout, r"labels from property 'label' \(4 classes\), instances from 'instance'")
    assert int(summary(run.stdout, r"^  faces +(\d+)$")[1]) == len(faces)  # the metrics table
    assert list(out.parent.iterdir()) == [out]  # no temporary left behind


def test_result_is_a_labeled_mesh(complete):
    ply = read_ply(complete[0])
    vertex, face = ply["vertex"], ply["face"]
    assert {"vertex_indices", "label", "instance", "red", "green", "blue"} <= set(face.dtype.names)
    assert face["vertex_indices"].shape[1] == 3 and face["vertex_indices"].max() < len(vertex)
    assert vertex.dtype["x"] == np.float64 and 649_990 < vertex["x"].min() < vertex["x"].max() < 650_110
    assert CLASSES <= set(np.unique(face["label"])) <= CLASSES | {-1}
    assert set(np.unique(face["instance"][face["label"] == 6])) <= set(range(1, 7))  # one per building


def test_progress_on_stderr(complete):
    lines = complete[1].stderr.splitlines()
    assert lines and all(re.fullmatch(r"[a-z]+ \d+%", line) for line in lines), complete[1].stderr
    assert any(line.startswith("collapse ") for line in lines)


def test_evaluate_json_keys(semcollapse, complete):
    metrics = evaluate_json(semcollapse, complete[0])
    assert set(metrics) == METRIC_KEYS
    assert metrics["faces"] == len(read_ply(complete[0])["face"])
    assert metrics["non_manifold_edges"] == 0


def test_evaluate_agrees_with_the_summary(semcollapse, complete):
    out, run = complete
    table = semcollapse("evaluate", EXAMPLE_MESH, EXAMPLE_POINTS, out)
    assert table.returncode == 0, table.stderr
    wrong = r"^  wrong points \(%\) +(\S+)$"
    assert float(summary(table.stdout, wrong)[1]) == float(summary(run.stdout, wrong)[1])


def test_point_cloud_lowers_wrong_points(semcollapse, complete, geometric):
    """Acceptance: at the same edge count the complete method mislabels fewer points
    than geometry-only simplification (paper, Table 1)."""
    with_points = evaluate_json(semcollapse, complete[0])
    geometry_only = evaluate_json(semcollapse, geometric[0])
    assert geometry_only["edges"] <= EDGES
    assert with_points["wrong_point_percent"] < geometry_only["wrong_point_percent"], (with_points, geometry_only)


def test_quiet_prints_nothing(geometric):
    assert geometric[1].stdout == "" and geometric[1].stderr == ""


def test_ctrl_c_cancels_without_writing(executable, tmp_path):
    out = tmp_path / "city.ply"
    process = subprocess.Popen([executable, "simplify", EXAMPLE_MESH, EXAMPLE_POINTS, "-o", out, "--edges", "100"],
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    first = process.stderr.readline()  # the first progress line: the run has started
    process.send_signal(signal.SIGINT)
    rest = process.communicate(timeout=300)[1]
    assert process.returncode == 130, first + rest
    assert (first + rest).splitlines()[-1] == "semcollapse: error: cancelled"
    assert list(tmp_path.iterdir()) == []


def test_ratio_and_las_points(semcollapse, small_inputs, tmp_path):
    mesh, _ = small_inputs
    points, labels = grid_points()
    las = tmp_path / "points.las"
    las.write_bytes(las_bytes(points, labels))
    out = tmp_path / "half.ply"
    run = semcollapse("simplify", mesh, las, "-o", out, "--ratio", "0.5")
    assert run.returncode == 0, run.stderr
    summary(run.stdout, r"labels from property '[Cc]lassification'")
    summary(run.stdout, r"^stopped: +target ratio$")
    assert len(read_ply(out)["face"]) <= 100  # half of the 200 input faces


def test_explicit_options_override_the_preset(semcollapse, small_inputs, tmp_path):
    def svm_fits(*options):
        run = semcollapse("simplify", *small_inputs, "-o", tmp_path / "r.ply", "--ratio", "0.5", *options)
        assert run.returncode == 0, run.stderr
        return int(summary(run.stdout, r"(\d+) SVM fits")[1])
    assert svm_fits("--preset", "complete") > 0
    assert svm_fits("--no-point-cloud", "--preset", "complete") == 0  # wherever --preset appears


def test_a_json_class_table_colours_the_faces(semcollapse, small_inputs, tmp_path):
    table = tmp_path / "classes.json"
    table.write_text(json.dumps([{"id": 2, "name": "lawn", "color": [1, 2, 3]},
                                 {"id": 6, "name": "house", "color": "#0a0b0c"}]))
    out = tmp_path / "coloured.ply"
    run = semcollapse("simplify", *small_inputs, "-o", out, "--ratio", "0.5", "--classes", table)
    assert run.returncode == 0, run.stderr
    faces = read_ply(out)["face"]
    colours = {2: (1, 2, 3), 6: (10, 11, 12)}
    assert set(faces["label"]) == {2, 6}
    for face in faces:
        assert (face["red"], face["green"], face["blue"]) == colours[face["label"]]
    # A broken table is an input error naming the file (exit 1), not a usage error.
    table.write_text("[{")
    run = semcollapse("simplify", *small_inputs, "-o", tmp_path / "never.ply", "--ratio", "0.5", "--classes", table)
    assert run.returncode == 1 and str(table) in run.stderr and "not valid JSON" in run.stderr
    assert not (tmp_path / "never.ply").exists()
