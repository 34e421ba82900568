"""Bad input is refused with a message naming the argument; lossless conversions are accepted."""

import numpy as np
import pytest

import semcollapse as sc
from scenes import make_plane

FAST = sc.Params(threads=1)  # small inputs: sparing thread start-ups on a busy machine


def with_nan(a, row):
    a = np.array(a, dtype=float)
    a[row, 1] = np.nan
    return a


def replaced(a, index, value, dtype=None):
    a = np.array(a, dtype=dtype)
    a[index] = value
    return a


# (changes to the arguments given the plane scene, exception, message)
SIMPLIFY_CASES = {
    "vertices 2 columns": (lambda s: {"vertices": s.vertices[:, :2]}, ValueError,
                           r"vertices: expected shape \(n, 3\), got \(289, 2\)"),
    "vertices flat": (lambda s: {"vertices": s.vertices.ravel()}, ValueError, "vertices: expected shape"),
    "vertices NaN": (lambda s: {"vertices": with_nan(s.vertices, 3)}, ValueError, "vertices: row 3 is not finite"),
    "vertices inf": (lambda s: {"vertices": replaced(s.vertices, (5, 0), np.inf)}, ValueError,
                     "vertices: row 5 is not finite"),
    "vertices complex": (lambda s: {"vertices": s.vertices + 0j}, ValueError,
                         "vertices: expected numbers, got an array of dtype complex128"),
    "vertices objects": (lambda s: {"vertices": s.vertices.astype(object)}, ValueError, "dtype object"),
    "vertices text": (lambda s: {"vertices": [["0", "0", "0"]] * 3}, ValueError, "vertices: expected numbers"),
    "vertices ragged": (lambda s: {"vertices": [[0, 0, 0], [1, 0]]}, ValueError, "vertices: not an array"),
    "vertices empty": (lambda s: {"vertices": np.zeros((0, 3))}, ValueError, "vertices: is empty"),
    "faces fractional": (lambda s: {"faces": replaced(s.faces, (2, 1), 0.5, float)}, ValueError,
                         "faces: expected integers, got 0.5 at row 2"),
    "faces index too large": (lambda s: {"faces": replaced(s.faces, (7, 2), 289)}, ValueError,
                              r"faces: row 7 .* has a vertex index outside \[0, 289\)"),
    "faces negative": (lambda s: {"faces": replaced(s.faces, (0, 0), -1)}, ValueError,
                       r"faces: row 0 .* outside \[0, 289\)"),
    "faces beyond int32": (lambda s: {"faces": replaced(s.faces, (1, 1), 2**40, np.int64)}, ValueError,
                           "faces: 1099511627776 at row 1 is outside the int32 range"),
    "faces 4 columns": (lambda s: {"faces": np.hstack([s.faces, s.faces[:, :1]])}, ValueError,
                        r"faces: expected shape \(m, 3\)"),
    "faces empty": (lambda s: {"faces": np.zeros((0, 3), dtype=int)}, ValueError, "faces: is empty"),
    "faces bool": (lambda s: {"faces": s.faces > 3}, ValueError, "faces: expected numbers, got an array of dtype bool"),
    "face repeats a vertex": (lambda s: {"faces": replaced(s.faces, (4, 1), s.faces[4, 0]),
                                         "params": sc.Params(threads=1, repair=False)}, ValueError,
                              "face 4 repeats a vertex"),
    "points NaN": (lambda s: {"points": with_nan(s.points, 10)}, ValueError, "points: row 10 is not finite"),
    "points 4 columns": (lambda s: {"points": np.hstack([s.points, s.points[:, :1]])}, ValueError,
                         "points: expected shape"),
    "points elsewhere": (lambda s: {"points": s.points + 1000}, ValueError, "does not overlap the mesh"),
    "labels too short": (lambda s: {"labels": s.labels[:-1]}, ValueError,
                         r"labels: expected shape \(4096,\), one value per point, got \(4095,\)"),
    "labels 2-D": (lambda s: {"labels": s.labels[:, None]}, ValueError, "labels: expected shape"),
    "labels fractional": (lambda s: {"labels": replaced(s.labels, 9, 1.5, float)}, ValueError,
                          "labels: expected integers, got 1.5 at index 9"),
    "labels NaN": (lambda s: {"labels": replaced(s.labels, 0, np.nan, float)}, ValueError, "labels: expected integers"),
    "labels complex": (lambda s: {"labels": s.labels + 0j}, ValueError, "labels: expected numbers"),
    "instances too long": (lambda s: {"instances": np.zeros(4097)}, ValueError, "instances: expected shape"),
    "instance boundaries without instances": (lambda s: {"params": sc.Params(boundaries="instance")}, ValueError,
                                              "no instance ids"),
    "target_ratio 0": (lambda s: {"target_ratio": 0}, ValueError, r"target_ratio: expected a value in \(0, 1\]"),
    "target_ratio 1.5": (lambda s: {"target_ratio": 1.5}, ValueError, "target_ratio"),
    "target_ratio NaN": (lambda s: {"target_ratio": float("nan")}, ValueError, "target_ratio: is NaN"),
    "target_ratio text": (lambda s: {"target_ratio": "half"}, TypeError, "target_ratio: expected a number"),
    "target_edges negative": (lambda s: {"target_edges": -5}, ValueError, "target_edges: expected an integer in"),
    "target_edges 0": (lambda s: {"target_edges": 0}, ValueError, "target_edges"),
    "target_edges fractional": (lambda s: {"target_edges": 2.5}, TypeError, "target_edges: expected an integer"),
    "target_edges bool": (lambda s: {"target_edges": True}, TypeError, "target_edges"),
    "max_cost NaN": (lambda s: {"max_cost": float("nan")}, ValueError, "max_cost: is NaN"),
    "no stopping criterion": (lambda s: {"target_edges": None}, ValueError, "no stopping criterion"),
    "params out of range": (lambda s: {"params": sc.Params(lambda1=-1)}, ValueError, "lambda1"),
    "params not Params": (lambda s: {"params": {"alpha": 1}}, TypeError, "params: expected a semcollapse.Params"),
    "progress not callable": (lambda s: {"progress": 3}, TypeError, "progress: expected a callable"),
    "cancel not a token": (lambda s: {"cancel": True}, TypeError, "cancel: expected a semcollapse.CancelToken"),
}


@pytest.mark.parametrize("case", SIMPLIFY_CASES)
def test_simplify_refuses(case):
    scene = make_plane()
    change, error, message = SIMPLIFY_CASES[case]
    args = dict(vertices=scene.vertices, faces=scene.faces, points=scene.points, labels=scene.labels,
                target_edges=50, params=FAST)
    args.update(change(scene))
    copies = {name: np.array(value, copy=True) for name, value in args.items() if isinstance(value, np.ndarray)}
    with pytest.raises(error, match=message):
        sc.simplify(**args)
    for name, copy in copies.items():
        np.testing.assert_array_equal(args[name], copy, err_msg=f"{name} was modified")


SQUARE = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=float)
SQUARE_FACES = np.array([[0, 1, 2], [0, 2, 3]], dtype=np.int32)
POINTS = np.array([[0.8, 0.2, 0], [0.7, 0.1, 0], [0.2, 0.8, 0], [0.1, 0.7, 0]])
LABELS = np.array([5, 5, 7, 7], dtype=np.int32)


@pytest.mark.parametrize("kwargs, error, message", [
    (dict(min_occupancy=-0.1), ValueError, "min_occupancy: expected a value >= 0"),
    (dict(min_occupancy="low"), TypeError, "min_occupancy: expected a number"),
    (dict(unknown=1.5), TypeError, "unknown: expected an integer"),
    (dict(unknown=2**31), ValueError, "unknown: expected an integer in"),
    (dict(labels=[5, 5, 7]), ValueError, r"labels: expected shape \(4,\)"),
    (dict(faces=[[0, 1, 4]]), ValueError, r"faces: row 0 \[0, 1, 4\] has a vertex index outside \[0, 4\)"),
])
def test_label_faces_refuses(kwargs, error, message):
    args = dict(vertices=SQUARE, faces=SQUARE_FACES, points=POINTS, labels=LABELS)
    args.update(kwargs)
    with pytest.raises(error, match=message):
        sc.label_faces(**args)


@pytest.mark.parametrize("kwargs, error, message", [
    (dict(result_face_labels=[5]), ValueError, r"result_face_labels: expected shape \(2,\), one value per face"),
    (dict(result_faces=[[0, 1, 9]]), ValueError, "result_faces: row 0"),
    (dict(original_vertices=SQUARE[:, :2]), ValueError, "original_vertices: expected shape"),
    (dict(samples=-1), ValueError, "samples: expected an integer in"),
    (dict(seed=-1), ValueError, "seed: expected an integer in"),
    (dict(seed=1.0), TypeError, "seed: expected an integer"),
])
def test_evaluate_refuses(kwargs, error, message):
    args = dict(original_vertices=SQUARE, original_faces=SQUARE_FACES, points=POINTS, labels=LABELS,
                result_vertices=SQUARE, result_faces=SQUARE_FACES, result_face_labels=[5, 7])
    args.update(kwargs)
    with pytest.raises(error, match=message):
        sc.evaluate(**args)


@pytest.mark.parametrize("name, value", [
    ("vertices", SQUARE.astype(np.float32)),
    ("vertices", SQUARE.astype(np.int16)),
    ("vertices", SQUARE.tolist()),
    ("vertices", np.asfortranarray(SQUARE)),
    ("faces", SQUARE_FACES.astype(np.int64)),
    ("faces", SQUARE_FACES.astype(np.uint16)),
    ("faces", SQUARE_FACES.astype(float)),
    ("faces", SQUARE_FACES.tolist()),
    ("points", np.hstack([POINTS, POINTS])[:, :3]),  # a view with a row stride of 6
    ("labels", LABELS.astype(np.uint8)),
    ("labels", LABELS.astype(np.float32)),
    ("labels", LABELS.tolist()),
])
def test_lossless_conversions_are_accepted(name, value):
    args = dict(vertices=SQUARE, faces=SQUARE_FACES, points=POINTS, labels=LABELS)
    expected = sc.label_faces(**args)
    args[name] = value
    np.testing.assert_array_equal(sc.label_faces(**args), expected)
    assert expected.tolist() == [5, 7]


def test_simplify_accepts_the_same_conversions():
    scene = make_plane(8, 32)
    expected = sc.simplify(scene.vertices, scene.faces, scene.points, scene.labels, target_edges=40, params=FAST)
    result = sc.simplify(scene.vertices.astype(np.float32), scene.faces.astype(np.int64),
                         scene.points.tolist(), scene.labels.astype(np.uint8), target_edges=40, params=FAST)
    for name in ("vertices", "faces", "face_labels"):
        np.testing.assert_array_equal(getattr(result, name), getattr(expected, name))


def test_check_overlap_is_the_rule_simplify_applies():
    scene = make_plane()
    sc.check_overlap(scene.vertices, scene.faces, scene.points)  # the scene's own cloud overlaps
    with pytest.raises(ValueError, match="does not overlap the mesh"):
        sc.check_overlap(scene.vertices, scene.faces, scene.points + 1000)
    with pytest.raises(ValueError, match="does not overlap the mesh"):
        sc.simplify(scene.vertices, scene.faces, scene.points + 1000, scene.labels, target_edges=100, params=FAST)


def test_property_names_are_what_the_reader_detects(tmp_path):
    labels = sc.label_property_names()
    assert labels[0] == "label" and "classification" in labels
    assert sc.instance_property_names()[0] == "instance"
    # A cloud whose only candidate is the last name of the list is read by it.
    path = tmp_path / "points.ply"
    header = f"ply\nformat ascii 1.0\nelement vertex 1\nproperty double x\nproperty double y\nproperty double z\n" \
             f"property int {labels[-1]}\nend_header\n0 0 0 7\n"
    path.write_text(header)
    assert sc.read_points(path).labels.tolist() == [7]
