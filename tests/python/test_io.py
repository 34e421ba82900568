import json
import subprocess

import numpy as np
import pytest

import semcollapse as sc

VERTICES = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0.5]], dtype=float) + [650000.123456, 6860000.654321, 100]
FACES = np.array([[0, 1, 2], [0, 2, 3]], dtype=np.int32)


def test_mesh_round_trip_in_single_precision(tmp_path):
    path = tmp_path / "mesh.ply"
    sc.write_mesh(path, VERTICES, FACES, [6, 2], face_instances=[3, 0], classes=sc.ClassTable.asprs())
    mesh = sc.read_mesh(path)
    assert isinstance(mesh, sc.Mesh) and not mesh.double_precision
    np.testing.assert_array_equal(mesh.vertices, VERTICES.astype(np.float32))
    assert mesh.vertices.dtype == np.float64 and mesh.faces.dtype == np.int32
    np.testing.assert_array_equal(mesh.faces, FACES)
    assert mesh.face_labels.tolist() == [6, 2] and mesh.face_instances.tolist() == [3, 0]


def test_mesh_round_trip_in_double_precision_without_labels(tmp_path):
    path = tmp_path / "mesh.ply"
    sc.write_mesh(path, VERTICES, FACES, None, double_precision=True)
    mesh = sc.read_mesh(path)
    assert mesh.double_precision
    np.testing.assert_array_equal(mesh.vertices, VERTICES)
    assert mesh.face_labels.tolist() == [-1, -1] and mesh.face_instances is None


def test_mesh_attributes_are_read_only(tmp_path):
    path = tmp_path / "mesh.ply"
    sc.write_mesh(path, VERTICES, FACES, [1, 1])
    mesh = sc.read_mesh(path)
    with pytest.raises(AttributeError):
        mesh.vertices = None
    assert "shape=(4, 3)" in repr(mesh)


def test_points_round_trip(tmp_path):
    path = tmp_path / "points.ply"
    points = VERTICES + 0.25
    sc.write_points(path, points, [2, 6, 6, 5], instances=[0, 1, 1, 7])
    cloud = sc.read_points(path)
    assert isinstance(cloud, sc.PointCloud)
    np.testing.assert_array_equal(cloud.points, points)
    assert cloud.labels.tolist() == [2, 6, 6, 5] and cloud.instances.tolist() == [0, 1, 1, 7]
    assert (cloud.label_property, cloud.instance_property) == ("label", "instance")

    sc.write_points(path, points, [2, 6, 6, 5])
    cloud = sc.read_points(path)
    assert cloud.instances is None and cloud.instance_property is None


def test_points_from_named_properties(tmp_path):
    path = tmp_path / "points.ply"
    sc.write_points(path, VERTICES, [2, 6, 6, 5], instances=[0, 1, 1, 7])
    swapped = sc.read_points(path, label_property="instance", instance_property="label")
    assert swapped.labels.tolist() == [0, 1, 1, 7] and swapped.instances.tolist() == [2, 6, 6, 5]
    with pytest.raises(ValueError, match="colour"):
        sc.read_points(path, label_property="colour")


def test_missing_file_is_file_not_found(tmp_path):
    for read in (sc.read_mesh, sc.read_points):
        with pytest.raises(FileNotFoundError):
            read(tmp_path / "absent.ply")


def test_bad_file_is_value_error(tmp_path):
    path = tmp_path / "bad.ply"
    path.write_text("not a ply file\n")
    for read in (sc.read_mesh, sc.read_points):
        with pytest.raises(ValueError):
            read(path)


def test_label_share_and_point_counts_round_trip(tmp_path):
    vertices = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]], dtype=float)
    faces = np.array([[0, 1, 2], [1, 3, 2]], dtype=np.int32)
    path = tmp_path / "support.ply"
    sc.write_mesh(path, vertices, faces, [2, -1], face_label_share=[0.5, np.nan], face_point_counts=[6, 0])
    mesh = sc.read_mesh(path)
    assert mesh.face_label_share.dtype == np.float32 and mesh.face_label_share[0] == 0.5
    assert np.isnan(mesh.face_label_share[1])
    assert mesh.face_point_counts.tolist() == [6, 0]
    sc.write_mesh(path, vertices, faces, [2, -1])  # without them: None when read
    assert sc.read_mesh(path).face_label_share is None and sc.read_mesh(path).face_point_counts is None
    with pytest.raises(ValueError, match="face_label_share"):
        sc.write_mesh(path, vertices, faces, [2, -1], face_label_share=[0.5, 1.5])
    with pytest.raises(ValueError, match="face_point_counts"):
        sc.write_mesh(path, vertices, faces, [2, -1], face_point_counts=[1])


def test_write_mesh_checks_its_arrays(tmp_path):
    with pytest.raises(ValueError, match="face_labels"):
        sc.write_mesh(tmp_path / "m.ply", VERTICES, FACES, [1, 2, 3])
    with pytest.raises(TypeError, match="ClassTable"):
        sc.write_mesh(tmp_path / "m.ply", VERTICES, FACES, [1, 2], classes="asprs")
    assert not (tmp_path / "m.ply").exists()


def cli_metrics(cli, mesh, points, result):
    run = subprocess.run([str(cli), "evaluate", str(mesh), str(points), str(result), "--json"],
                         capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    return json.loads(run.stdout)


@pytest.mark.parametrize("name", ["example", "bunny", "fandisk"])
def test_reading_equals_the_cli(name, cli, request, tmp_path):
    """The CLI's metrics of files equal sc.evaluate() of the arrays the package reads from them."""
    if name == "example":
        mesh_path, points_path = request.getfixturevalue("example_paths")
    else:
        datasets = request.getfixturevalue("datasets")
        mesh_path, points_path = datasets / f"{name}_mesh.ply", datasets / f"{name}_pc_labeled.ply"
    mesh, cloud = sc.read_mesh(mesh_path), sc.read_points(points_path)
    labels = sc.label_faces(mesh.vertices, mesh.faces, cloud.points, cloud.labels)
    result_path = tmp_path / "labeled.ply"
    sc.write_mesh(result_path, mesh.vertices, mesh.faces, labels, double_precision=True)

    expected = cli_metrics(cli, mesh_path, points_path, result_path)
    metrics = sc.evaluate(mesh.vertices, mesh.faces, cloud.points, cloud.labels, mesh.vertices, mesh.faces, labels)
    assert metrics.as_dict() == pytest.approx(expected, rel=1e-9, abs=1e-12)


@pytest.mark.parametrize("name, wrong_percent", [("bunny", 0.050), ("fandisk", 0.90)])
def test_majority_labels_of_the_datasets_match_the_published_figures(name, wrong_percent, datasets):
    """The datasets' README: the unsimplified meshes labeled by majority vote have these wrong-point shares."""
    mesh, cloud = sc.read_mesh(datasets / f"{name}_mesh.ply"), sc.read_points(datasets / f"{name}_pc_labeled.ply")
    assert cloud.label_property == "p:label"
    labels = sc.label_faces(mesh.vertices, mesh.faces, cloud.points, cloud.labels)
    metrics = sc.evaluate(mesh.vertices, mesh.faces, cloud.points, cloud.labels, mesh.vertices, mesh.faces, labels)
    assert metrics.wrong_point_percent == pytest.approx(wrong_percent, abs=0.01)
    assert metrics.mean_distance == pytest.approx(0, abs=1e-9)


def write_json(tmp_path, document):
    path = tmp_path / "classes.json"
    path.write_text(document if isinstance(document, str) else json.dumps(document))
    return path


def test_class_table_from_json(tmp_path):
    table = sc.ClassTable.from_json(write_json(tmp_path, [
        {"id": 3, "name": "roof", "color": [200, 40, 30]},
        {"id": -2, "name": "water", "color": "#1E90ff"},
    ]))
    assert table.items() == [(-2, "water", (30, 144, 255)), (3, "roof", (200, 40, 30))]
    assert table.lookup(3) == ("roof", (200, 40, 30))
    name, rgb = table.lookup(7)
    assert name == "class 7" and len(rgb) == 3 and rgb == sc.ClassTable.generic().lookup(7)[1]


@pytest.mark.parametrize("document, message", [
    ("[{", "not valid JSON"),
    ({"id": 1}, "expected a JSON list"),
    ([3], "entry 0: expected an object"),
    ([{"id": 1, "name": "a"}], "entry 0: missing color"),
    ([{"id": 1, "name": "a", "color": [1, 2, 3], "colour": [1, 2, 3]}], "entry 0: unknown key colour"),
    ([{"id": "1", "name": "a", "color": [1, 2, 3]}], "entry 0: id must be a 32-bit integer"),
    ([{"id": True, "name": "a", "color": [1, 2, 3]}], "id must be"),
    ([{"id": 2**40, "name": "a", "color": [1, 2, 3]}], "id must be"),
    ([{"id": 1, "name": "", "color": [1, 2, 3]}], "name must be a non-empty string"),
    ([{"id": 1, "name": "a", "color": [1, 2, 3]}, {"id": 1, "name": "b", "color": [1, 2, 3]}],
     "entry 1: id 1 appears twice"),
    ([{"id": 1, "name": "a", "color": [1, 2, 256]}], "color must be"),
    ([{"id": 1, "name": "a", "color": [1, 2]}], "color must be"),
    ([{"id": 1, "name": "a", "color": [1.0, 2, 3]}], "color must be"),
    ([{"id": 1, "name": "a", "color": "#12345"}], "color must be"),
    ([{"id": 1, "name": "a", "color": "red"}], "color must be"),
])
def test_class_table_json_errors(tmp_path, document, message):
    path = write_json(tmp_path, document)
    with pytest.raises(ValueError, match=message) as error:
        sc.ClassTable.from_json(path)
    assert str(path) in str(error.value)


def test_class_table_json_missing_file(tmp_path):
    with pytest.raises(FileNotFoundError):
        sc.ClassTable.from_json(tmp_path / "absent.json")


def test_standard_class_tables():
    assert sc.ClassTable.asprs().lookup(6)[0] == "building"
    assert sc.ClassTable.named("asprs").items() == sc.ClassTable.asprs().items()
    assert sc.ClassTable.sum().items() and sc.ClassTable.generic().items() == []
    assert sc.ClassTable.generic().lookup(-1)[0] == "unknown"
    with pytest.raises(ValueError, match="unknown class table 'lidar'"):
        sc.ClassTable.named("lidar")


def test_class_table_from_mapping():
    table = sc.ClassTable({1: ("grass", "#00ff00"), 2: ("stone", (90, 90, 90))})
    assert table.items() == [(1, "grass", (0, 255, 0)), (2, "stone", (90, 90, 90))]
    with pytest.raises(ValueError, match="class 2: color"):
        sc.ClassTable({2: ("stone", (90, 90))})


def test_class_table_load_takes_a_name_or_a_json_file(tmp_path):
    path = write_json(tmp_path, [{"id": 3, "name": "roof", "color": [200, 40, 30]}])
    assert sc.ClassTable.load(path).items() == sc.ClassTable.from_json(path).items() == [(3, "roof", (200, 40, 30))]
    assert sc.ClassTable.load("sum").items() == sc.ClassTable.sum().items()
    names = [name for name, _, _ in sc.ClassTable.standard_tables()]
    assert names == ["asprs", "sum", "generic"]
    with pytest.raises(ValueError, match="unknown class table"):
        sc.ClassTable.load("roofs")


def test_read_points_merges_classes_with_a_class_map(tmp_path):
    path = tmp_path / "points.ply"
    sc.write_points(path, np.zeros((4, 3)) + [[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]], [3, 4, 5, 6])
    assert sc.read_points(path, class_map="3,4,5=4").labels.tolist() == [4, 4, 4, 6]
    assert sc.read_points(path).labels.tolist() == [3, 4, 5, 6]
    with pytest.raises(ValueError, match="class map"):
        sc.read_points(path, class_map="3=")
    # A class table's merges, as ClassTable.class_map() gives them.
    assert sc.read_points(path, class_map={3: 4, np.int32(5): 4}).labels.tolist() == [4, 4, 4, 6]
    with pytest.raises(ValueError, match="4.0 is not an integer label"):
        sc.read_points(path, class_map={3: 4.0})
