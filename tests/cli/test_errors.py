"""Every failure ends with one `semcollapse: error:` line, exit code 1 (bad input)
or 2 (command-line mistake), and no output file."""
import numpy as np
import pytest

from cli_support import EXAMPLE_MESH, assert_error, grid_mesh, grid_points, las_bytes, write_ply


@pytest.fixture
def out_dir(tmp_path):
    path = tmp_path / "out"
    path.mkdir()
    return path


@pytest.fixture
def simplify_fails(semcollapse, small_inputs, out_dir):
    """simplify_fails(code, *fragments, mesh=, points=, options=): runs simplify
    with the small valid inputs unless told otherwise, checks the error report
    and that the output directory stayed empty (no result, no temporary)."""
    def check(code, *fragments, mesh=small_inputs[0], points=small_inputs[1], options=("--edges", "50")):
        result = semcollapse("simplify", mesh, points, "-o", out_dir / "result.ply", *options)
        assert_error(result, code, *fragments)
        assert list(out_dir.iterdir()) == []
    return check


# ------------------------------------------------------------------ bad inputs

def test_missing_mesh(simplify_fails, tmp_path):
    simplify_fails(1, "absent.ply", mesh=tmp_path / "absent.ply")


def test_missing_points(simplify_fails, tmp_path):
    simplify_fails(1, "absent.ply", points=tmp_path / "absent.ply")


def test_truncated_ply(simplify_fails, tmp_path):
    data = EXAMPLE_MESH.read_bytes()
    truncated = tmp_path / "truncated.ply"
    truncated.write_bytes(data[: len(data) * 3 // 5])
    simplify_fails(1, "truncated.ply", mesh=truncated)


def test_malformed_ply_header(simplify_fails, tmp_path):
    bad = tmp_path / "bad_header.ply"
    bad.write_text("ply\nformat ascii 1.0\nelement vertex three\nproperty float x\nend_header\n")
    simplify_fails(1, "bad_header.ply", mesh=bad)


def test_truncated_las(simplify_fails, tmp_path):
    points, labels = grid_points(count=200)
    las = tmp_path / "truncated.las"
    las.write_bytes(las_bytes(points, labels, claimed=400))  # the header promises twice the records
    simplify_fails(1, "truncated.las", points=las)


def test_points_without_labels(simplify_fails, tmp_path):
    points, _ = grid_points()
    simplify_fails(1, "label", points=write_ply(tmp_path / "unlabeled.ply", points))


def test_nan_mesh_coordinates(simplify_fails, tmp_path):
    vertices, faces = grid_mesh()
    vertices[7, 2] = np.nan
    simplify_fails(1, "nan", mesh=write_ply(tmp_path / "nan_mesh.ply", vertices, faces))


def test_nan_point_coordinates(simplify_fails, tmp_path):
    points, labels = grid_points()
    points[3, 0] = np.nan
    simplify_fails(1, "nan", points=write_ply(tmp_path / "nan_points.ply", points, vertex_properties={"label": labels}))


def test_empty_mesh(simplify_fails, tmp_path):
    simplify_fails(1, "empty.ply", mesh=write_ply(tmp_path / "empty.ply", np.zeros((0, 3)), np.zeros((0, 3))))


def test_non_manifold_mesh(simplify_fails, tmp_path):
    vertices, faces = grid_mesh()
    fin = len(vertices)  # a third face on an interior edge: three faces around one edge
    vertices = np.vstack([vertices, [[5.0, 5.0, 3.0]]])
    a, b = faces[40][:2]
    mesh = write_ply(tmp_path / "fin.ply", vertices, np.vstack([faces, [[a, b, fin]]]))
    simplify_fails(1, "manifold", mesh=mesh, options=("--edges", "50", "--no-repair"))  # repaired by default


def test_points_not_overlapping_the_mesh(simplify_fails, tmp_path):
    points, labels = grid_points(origin=(5000.0, 0.0, 0.0))  # another frame: 5 km east
    simplify_fails(1, "overlap", points=write_ply(tmp_path / "far.ply", points, vertex_properties={"label": labels}))


def test_output_directory_missing(semcollapse, small_inputs, tmp_path):
    output = tmp_path / "no_such_dir" / "result.ply"
    result = semcollapse("simplify", *small_inputs, "-o", output, "--edges", "50")
    assert_error(result, 1, "no_such_dir", "does not exist")
    assert not output.parent.exists()


# ------------------------------------------------------- command-line mistakes

@pytest.mark.parametrize("options, fragment", [
    (["--edges", "-5"], "--edges"),
    (["--edges", "many"], "--edges"),
    (["--edges"], "--edges"),                                   # value missing
    (["--ratio", "1.5"], "ratio"),
    (["--ratio", "nan"], "--ratio"),
    (["--edges", "50", "--alpha", "-1"], "alpha"),
    (["--edges", "50", "--lambda1", "inf"], "lambda1"),
    (["--edges", "50", "--weld-distance", "inf"], "weld_distance"),
    (["--edges", "50", "--preset", "fastest"], "fastest"),
    (["--edges", "50", "--boundaries", "colour"], "--boundaries"),
    (["--edges", "50", "--occupancy", "local"], "--occupancy"),
    (["--edges", "50", "--classes", "rainbow"], "rainbow"),
    (["--edges", "50", "--frobnicate"], "--frobnicate"),
    (["--edges", "50", "--no-metrics=yes"], "--no-metrics"),
    ([], "stopping criterion"),
], ids=lambda v: " ".join(v) if isinstance(v, list) else None)
def test_bad_option(simplify_fails, options, fragment):
    simplify_fails(2, fragment, options=options)


def test_infinity_where_an_option_documents_it(semcollapse, small_inputs, tmp_path):
    run = semcollapse("simplify", *small_inputs, "-o", tmp_path / "r.ply", "--edges", "50", "--surface-band", "inf",
                      "--max-cost", "inf")
    assert run.returncode == 0, run.stderr


def test_output_option_missing(semcollapse, small_inputs):
    assert_error(semcollapse("simplify", *small_inputs, "--edges", "50"), 2, "-o")


def test_points_argument_missing(semcollapse, small_inputs, tmp_path):
    # A mesh alone is an input when its faces carry labels (they are sampled); this one carries none.
    assert_error(semcollapse("simplify", small_inputs[0], "-o", tmp_path / "r.ply", "--edges", "50"), 1,
                 "no labels or instances", "give POINTS")
    assert_error(semcollapse("simplify", "-o", tmp_path / "r.ply", "--edges", "50"), 2, "POINTS")


@pytest.mark.parametrize("args", [[], ["compress"]], ids=["no command", "unknown command"])
def test_bad_command(semcollapse, args):
    assert_error(semcollapse(*args), 2, "command")


# ----------------------------------------------------------------- evaluate

def test_evaluate_needs_a_labeled_result(semcollapse, small_inputs):
    mesh, points = small_inputs
    assert_error(semcollapse("evaluate", mesh, points, mesh), 1, "mesh.ply", "label")


def test_evaluate_missing_file(semcollapse, small_inputs, tmp_path):
    mesh, points = small_inputs
    assert_error(semcollapse("evaluate", mesh, points, tmp_path / "absent.ply"), 1, "absent.ply")


def test_evaluate_needs_three_files(semcollapse, small_inputs):
    assert_error(semcollapse("evaluate", *small_inputs), 2, "RESULT")


def test_evaluate_bad_samples(semcollapse, small_inputs):
    assert_error(semcollapse("evaluate", *small_inputs, small_inputs[0], "--samples", "-1"), 2, "--samples")
