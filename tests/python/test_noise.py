"""Noise classes: the points of LAS and LAZ clouds of a noise class (ASPRS 7 and 18 by default, or
those a class table marks) are left out on reading and counted; a PLY cloud keeps every label."""

import json
from pathlib import Path

import numpy as np
import pytest

import semcollapse as sc

laspy = pytest.importorskip("laspy")
pytest.importorskip("lazrs")

CLASSES = np.array([1, 2, 7, 18, 6, 7, 65, 1, 2, 6])


def write_las(path, labels, point_format):
    """A LAS (LAZ for a .laz path) of one point per label, at x = 0, 1, 2, ..., written by laspy."""
    header = laspy.LasHeader(point_format=point_format, version="1.4")
    header.offsets, header.scales = [0, 0, 0], [0.001, 0.001, 0.001]
    las = laspy.LasData(header)
    las.x, las.y, las.z = np.arange(len(labels), dtype=float), np.zeros(len(labels)), np.zeros(len(labels))
    las.classification = labels
    las.write(str(path), laz_backend=laspy.LazBackend.Lazrs if str(path).endswith(".laz") else None)
    return path


def table_file(path, entries):
    path.write_text(json.dumps([{"color": [1, 2, 3], "name": f"class {entry['id']}", **entry} for entry in entries]))
    return path


@pytest.mark.parametrize("suffix", [".las", ".laz"])
@pytest.mark.parametrize("point_format", [1, 6])
def test_las_and_laz_leave_the_noise_out_and_count_it(tmp_path, suffix, point_format):
    labels = CLASSES if point_format > 5 else np.where(CLASSES == 65, 9, CLASSES)  # formats 0-5: classes 0-31
    path = write_las(tmp_path / f"cloud{suffix}", labels, point_format)
    cloud = sc.read_points(path)
    kept = ~np.isin(labels, (7, 18))
    np.testing.assert_array_equal(cloud.labels, labels[kept])  # 1, unclassified, is a label
    np.testing.assert_array_equal(cloud.points[:, 0], np.flatnonzero(kept))
    assert cloud.noise == {7: 2, 18: 1} and cloud.withheld == 0
    # The class map applies to what is left: 7 merged into 2 changes nothing.
    np.testing.assert_array_equal(sc.read_points(path, class_map="7,6=2").labels, np.where(labels == 6, 2, labels)[kept])
    assert sc.read_points(path, noise_labels=()).noise == {}
    np.testing.assert_array_equal(sc.read_points(path, noise_labels=[]).labels, labels)


@pytest.mark.parametrize("suffix", [".las", ".laz"])
def test_a_class_table_names_ign_artefacts_noise(tmp_path, suffix):
    path = write_las(tmp_path / f"ign{suffix}", CLASSES, 6)
    table = sc.ClassTable.from_json(table_file(tmp_path / "ign.json", [
        {"id": 2, "name": "ground"}, {"id": 7, "noise": True}, {"id": 18, "noise": True},
        {"id": 65, "name": "artefact", "noise": True}]))
    assert table.noise_labels() == (7, 18, 65)
    cloud = sc.read_points(path, noise_labels=table.noise_labels())
    np.testing.assert_array_equal(cloud.labels, [1, 2, 6, 1, 2, 6])
    assert cloud.noise == {7: 2, 18: 1, 65: 1}
    assert 65 in sc.read_points(path).labels  # not ASPRS noise


def test_ply_clouds_keep_labels_7_and_18(tmp_path):
    path = tmp_path / "cloud.ply"
    sc.write_points(path, np.column_stack([np.arange(10.0), np.zeros(10), np.zeros(10)]), CLASSES)
    cloud = sc.read_points(path)
    np.testing.assert_array_equal(cloud.labels, CLASSES)
    assert cloud.noise == {}


def test_a_las_file_of_noise_alone_is_an_error_naming_it(tmp_path):
    path = write_las(tmp_path / "noise.las", np.array([7, 18, 7]), 1)
    with pytest.raises(ValueError, match=r"noise\.las: all 3 points are left out: 3 of noise classes \(7, 18\)"):
        sc.read_points(path)
    with pytest.raises(TypeError, match="noise_labels"):
        sc.read_points(path, noise_labels=7)


def test_class_table_roles(tmp_path):
    assert sc.ClassTable.asprs().noise_labels() == (7, 18)
    assert sc.ClassTable.asprs().class_map() == {} and sc.ClassTable.sum().noise_labels() == ()
    table = sc.ClassTable.from_json(table_file(tmp_path / "merge.json", [
        {"id": 3, "merge": 4}, {"id": 4}, {"id": 5, "merge": 4}, {"id": 7, "noise": True}]))
    assert table.class_map() == {3: 4, 5: 4} and table.noise_labels() == (7,)


@pytest.mark.parametrize("entry, message", [
    ({"id": 7, "noise": "yes"}, "entry 0: noise must be true or false"),
    ({"id": 3, "merge": 4.5}, "entry 0: merge must be a 32-bit integer"),
    ({"id": 3, "merge": 4, "noise": True}, "entry 0: a noise class is left out"),
])
def test_bad_roles_are_errors_naming_the_file_and_entry(tmp_path, entry, message):
    path = table_file(tmp_path / "bad.json", [entry])
    with pytest.raises(ValueError, match=f"bad.json: {message}"):
        sc.ClassTable.from_json(path)


def test_the_bundled_ign_table_is_asprs_with_ign_s_classes():
    table = sc.ClassTable.from_json(Path(__file__).parents[2] / "examples" / "classes" / "ign_lidar_hd.json")
    assert table.noise_labels() == (7, 18, 65)
    asprs = sc.ClassTable.named("asprs")
    assert all(table.lookup(i) == asprs.lookup(i) for i in range(19))
    assert table.lookup(65)[0] == "artefact (noise)" and table.class_map() == {}
