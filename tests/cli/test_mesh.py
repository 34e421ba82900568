"""`semcollapse mesh`: a first-surface TIN of a classified cloud (PLY or LAS) written as PLY."""
import re
import time
from pathlib import Path

import numpy as np
import pytest

from cli_support import REPO, assert_error, las_bytes, read_ply, write_ply

X0, Y0 = 870123.37, 6612345.81  # Lambert-93
IGN_TILE = REPO.parent / "shared" / "datasets" / "real" / "ign_myria3d_100x62m.las"


def terrain(seed=2):
    """A 20 x 15 slope, 12 points per square unit on a millimetre lattice, with a 6 x 4 roof 10
    above it, and noise: class 7 far above, class 18 further up."""
    rng = np.random.default_rng(seed)
    xy = np.round(rng.uniform(0, 1, (12 * 20 * 15, 2)) * [20, 15], 3)
    roof = (xy[:, 0] > 5) & (xy[:, 0] < 11) & (xy[:, 1] > 5) & (xy[:, 1] < 9)
    z = 50 + 0.1 * xy[:, 0] + 10 * roof
    noise = np.column_stack([np.round(rng.uniform(0, 1, (20, 2)) * [20, 15], 3), 300 + np.arange(20.0)])
    points = np.concatenate([np.column_stack([xy, z]), noise]) + [X0, Y0, 0]
    labels = np.concatenate([np.where(roof, 6, 2), np.where(np.arange(20) % 2, 7, 18)])
    return points, labels


def las_coordinates(points):
    """The coordinates las_bytes stores: millimetre integers from the minimum, as the reader decodes them."""
    offset = points.min(axis=0)
    return np.round((points - offset) / 0.001).astype(np.int32) * 0.001 + offset


def vertices_of(path):
    vertex = read_ply(path)["vertex"]
    assert vertex.dtype["x"] == np.float64  # double precision: national-grid coordinates kept
    return np.column_stack([vertex["x"], vertex["y"], vertex["z"]])


def rows(array):
    return {tuple(row) for row in np.asarray(array).tolist()}


@pytest.fixture
def las_terrain(tmp_path):
    points, labels = terrain()
    path = tmp_path / "terrain.las"
    path.write_bytes(las_bytes(points, labels))
    return path, las_coordinates(points), labels


def test_mesh_of_a_las_cloud(semcollapse, las_terrain, tmp_path):
    path, points, labels = las_terrain
    out = tmp_path / "tin.ply"
    run = semcollapse("mesh", path, "-o", out)
    assert run.returncode == 0, run.stderr
    # LAS: the noise is left out on reading, none is left to exclude.
    assert re.search(r"; 20 of noise classes 7 \(10\), 18 \(10\), left out$", run.stdout, re.M), run.stdout
    assert re.search(r"^excluded: 0 points \(labels 7,18\)$", run.stdout, re.M), run.stdout
    faces = read_ply(out)["face"]
    assert re.search(rf"^output: +\d+ vertices, {len(faces)} faces -> ", run.stdout, re.M), run.stdout
    vertices = vertices_of(out)
    assert rows(vertices) <= rows(points[labels < 7])  # input points, bit for bit; no noise
    assert vertices[:, 2].max() < 70
    v = vertices[faces["vertex_indices"]]
    assert (np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])[:, 2] > 0).all()  # facing up
    assert len(vertices) > 0.95 * 40 * 30  # about one per 0.5 m cell


def test_cell_and_quiet(semcollapse, las_terrain, tmp_path):
    path, _, _ = las_terrain
    out = tmp_path / "coarse.ply"
    run = semcollapse("mesh", path, "-o", out, "--cell", "1", "--quiet")
    assert run.returncode == 0 and run.stdout == "", run.stderr
    assert len(vertices_of(out)) <= 20 * 15 + 36


def test_exclude_none_lets_the_noise_of_a_ply_cloud_in(semcollapse, las_terrain, tmp_path):
    points, labels = terrain()
    cloud = write_ply(tmp_path / "points.ply", points, vertex_properties={"classification": labels})
    out = tmp_path / "noisy.ply"
    run = semcollapse("mesh", cloud, "-o", out, "--exclude", "none")
    assert run.returncode == 0 and "noise" not in run.stdout, run.stderr  # a PLY cloud keeps every point
    assert re.search(r"^excluded: 0 points \(labels none\)$", run.stdout, re.M), run.stdout
    assert vertices_of(out)[:, 2].max() > 300
    # A LAS cloud's noise is gone on reading, unless the class table has no noise classes.
    las = las_terrain[0]
    assert semcollapse("mesh", las, "-o", out, "--exclude", "none", "--quiet").returncode == 0
    assert vertices_of(out)[:, 2].max() < 70
    run = semcollapse("mesh", las, "-o", out, "--classes", "generic")
    assert run.returncode == 0 and "noise" not in run.stdout, run.stderr
    assert re.search(r"^excluded: 0 points \(labels none\)$", run.stdout, re.M), run.stdout
    assert vertices_of(out)[:, 2].max() > 300


def test_mesh_of_a_ply_cloud(semcollapse, tmp_path):
    points, labels = terrain()
    cloud = write_ply(tmp_path / "points.ply", points, vertex_properties={"classification": labels})
    out = tmp_path / "tin.ply"
    run = semcollapse("mesh", cloud, "-o", out, "--max-edge", "3")
    assert run.returncode == 0, run.stderr
    vertices = vertices_of(out)
    assert rows(vertices) <= rows(points[labels < 7])
    edges = vertices[read_ply(out)["face"]["vertex_indices"]][:, :, :2]
    assert np.linalg.norm(edges - np.roll(edges, 1, axis=1), axis=2).max() <= 1.5


@pytest.mark.parametrize("options, fragment", [
    (["--cell", "0"], "--cell"),
    (["--cell", "-1"], "--cell"),
    (["--cell", "nan"], "--cell"),
    (["--max-edge", "0"], "--max-edge"),
    (["--exclude", "7;18"], "--exclude"),
])
def test_bad_options(semcollapse, las_terrain, tmp_path, options, fragment):
    out = tmp_path / "tin.ply"
    assert_error(semcollapse("mesh", las_terrain[0], "-o", out, *options), 2, fragment)
    assert not out.exists()


def test_usage_mistakes(semcollapse, las_terrain, tmp_path):
    path = las_terrain[0]
    assert_error(semcollapse("mesh", path), 2, "-o")
    assert_error(semcollapse("mesh", path, path, "-o", tmp_path / "t.ply"), 2, "POINTS")
    assert_error(semcollapse("mesh", path, "-o", path), 2, "output")


def test_bad_inputs_leave_no_output(semcollapse, tmp_path):
    out = tmp_path / "out" / "tin.ply"
    out.parent.mkdir()
    assert_error(semcollapse("mesh", tmp_path / "absent.las", "-o", out), 1, "absent.las")
    line = np.column_stack([X0 + np.arange(10.0), Y0 + np.arange(10.0), np.zeros(10)])
    collinear = write_ply(tmp_path / "line.ply", line, vertex_properties={"label": np.full(10, 2)})
    assert_error(semcollapse("mesh", collinear, "-o", out), 1, "collinear")
    noise = write_ply(tmp_path / "noise.ply", line, vertex_properties={"label": np.full(10, 7)})
    assert_error(semcollapse("mesh", noise, "-o", out), 1, "excluded")
    assert list(out.parent.iterdir()) == []


def test_help_lists_the_command(semcollapse):
    assert "mesh POINTS -o MESH.ply" in semcollapse("--help").stdout
    run = semcollapse("mesh", "--help")
    assert run.returncode == 0 and run.stdout.startswith("usage: semcollapse mesh POINTS -o MESH.ply")
    assert "--cell" in run.stdout and "--max-edge" in run.stdout and "--exclude" in run.stdout


def test_ign_tile(semcollapse, tmp_path):
    if not IGN_TILE.is_file():
        pytest.skip(f"{IGN_TILE} is absent")
    out = tmp_path / "ign.ply"
    start = time.perf_counter()
    run = semcollapse("mesh", IGN_TILE, "-o", out, "--cell", "0.5")
    seconds = time.perf_counter() - start
    assert run.returncode == 0, run.stderr
    print(f"IGN tile (70,840 points) meshed at 0.5 m in {seconds:.2f} s: {run.stdout}")
    vertices = vertices_of(out)
    assert 6.6e6 < vertices[:, 1].min() and vertices[:, 0].min() > 8e5
    assert len(read_ply(out)["face"]) > 30000
