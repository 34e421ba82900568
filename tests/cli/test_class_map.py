"""Labels as the command line reads them: --class-map merges classes (of the points and of a labeled
mesh's faces); points of the unknown label are unlabeled."""

import json

import numpy as np
import pytest

from cli_support import assert_error, read_ply, write_ply


def test_merged_classes_are_the_outputs_classes(semcollapse, three_classes, tmp_path):
    mesh, points = three_classes
    plain, merged = tmp_path / "plain.ply", tmp_path / "merged.ply"
    assert semcollapse("simplify", mesh, points, "-o", plain, "--ratio", 0.3, "--quiet").returncode == 0
    run = semcollapse("simplify", mesh, points, "-o", merged, "--ratio", 0.3, "--class-map", "3,4,5=4")
    assert run.returncode == 0, run.stderr
    assert {3, 4, 5} <= set(np.unique(read_ply(plain)["face"]["label"]))
    assert set(np.unique(read_ply(merged)["face"]["label"])) == {4, 6}
    # Scored with the same map, the merged run is right but at the one boundary left (x = 6);
    # without it, every point of classes 3 and 5 is wrong.
    mapped = semcollapse("evaluate", mesh, points, merged, "--class-map", "3,4,5=4", "--json")
    unmapped = semcollapse("evaluate", mesh, points, merged, "--json")
    assert mapped.returncode == unmapped.returncode == 0, mapped.stderr + unmapped.stderr
    assert json.loads(mapped.stdout)["wrong_point_percent"] < 2 < 30 < json.loads(unmapped.stdout)["wrong_point_percent"]
    # The map merges the result's classes too: the unmerged run scores as well as the merged one.
    plain_mapped = semcollapse("evaluate", mesh, points, plain, "--class-map", "3,4,5=4", "--json")
    assert json.loads(plain_mapped.stdout)["wrong_point_percent"] < 2, plain_mapped.stderr


def test_unlabeled_points_are_counted_in_the_summary_and_not_scored(semcollapse, three_classes, tmp_path):
    mesh, points = three_classes
    cloud = read_ply(points)["vertex"]
    labels = np.where(np.arange(len(cloud)) % 3 == 0, -1, cloud["label"])  # a third unlabeled
    xyz = np.column_stack([cloud["x"], cloud["y"], cloud["z"]])
    partly = write_ply(tmp_path / "partly.ply", xyz, vertex_properties={"label": labels})
    labeled = write_ply(tmp_path / "labeled.ply", xyz[labels >= 0], vertex_properties={"label": labels[labels >= 0]})
    out = tmp_path / "out.ply"
    run = semcollapse("simplify", mesh, partly, "-o", out, "--ratio", 0.3)
    assert run.returncode == 0, run.stderr
    assert "1000 unlabeled (label -1)" in run.stdout
    assert -1 not in set(np.unique(read_ply(out)["face"]["label"]))
    scored = [json.loads(semcollapse("evaluate", mesh, p, out, "--json").stdout)["wrong_point_percent"]
              for p in (partly, labeled)]
    assert scored[0] == scored[1]  # the unlabeled points are not scored


@pytest.mark.parametrize("text, fragment", [("3,4", "has no '='"), ("3,x=4", "'x' is not a label"),
                                            ("3=4;3=5", "merged into two classes")])
def test_a_bad_class_map_is_a_usage_error(semcollapse, three_classes, tmp_path, text, fragment):
    mesh, points = three_classes
    run = semcollapse("simplify", mesh, points, "-o", tmp_path / "out.ply", "--ratio", 0.3, "--class-map", text)
    assert_error(run, 2, fragment)
    assert not (tmp_path / "out.ply").exists()
