"""`semcollapse simplify ... -o out.glb --crs EPSG:2154`: the same structured mesh as the PLY
output, with its classes and confidence in the glb, and a tileset that places it on the globe."""

import os
import subprocess

import numpy as np
import pyproj
import pytest

import semcollapse as sc
from gltf_files import REPO, check_tileset, georeference, read_semantic_glb, tile_to_ecef

EXAMPLE = REPO / "examples" / "data"


@pytest.fixture(scope="module")
def cli(build_dir):
    exe = build_dir / "bin" / "semcollapse"
    if not exe.is_file():
        pytest.fail(f"{exe} is not built")
    return lambda *args: subprocess.run([str(exe), *map(str, args)], capture_output=True, text=True, timeout=600)


@pytest.fixture(scope="module")
def crop(tmp_path_factory):
    """A 30 m x 30 m piece of the bundled example (Lambert-93 coordinates): mesh and points files."""
    mesh, cloud = sc.read_mesh(EXAMPLE / "city_mesh.ply"), sc.read_points(EXAMPLE / "city_points.ply")
    lo = mesh.vertices.min(axis=0)[:2] + [10, 55]
    inside = lambda xy: np.all((xy >= lo) & (xy <= lo + 30), axis=1)  # noqa: E731
    used, faces = np.unique(mesh.faces[inside(mesh.vertices[mesh.faces].mean(axis=1)[:, :2])], return_inverse=True)
    folder = tmp_path_factory.mktemp("crop")
    sc.write_mesh(folder / "mesh.ply", mesh.vertices[used], faces.reshape(-1, 3), None, double_precision=True)
    keep = inside(cloud.points[:, :2])
    sc.write_points(folder / "points.ply", cloud.points[keep], cloud.labels[keep], cloud.instances[keep])
    return folder / "mesh.ply", folder / "points.ply"


def test_glb_holds_the_ply_result_and_its_classes(cli, crop, tmp_path, validator):
    glb, ply = tmp_path / "result.glb", tmp_path / "result.ply"
    for out, extra in ((glb, ["--crs", "EPSG:2154"]), (ply, [])):
        run = cli("simplify", *crop, "-o", out, "--ratio", "0.15", "--no-metrics", "--quiet", *extra)
        assert run.returncode == 0, run.stderr
    validator(glb)
    read = read_semantic_glb(glb)
    expected = sc.read_mesh(ply)
    origin = np.array(georeference(read.document)["origin"])
    assert georeference(read.document)["crs"] == "EPSG:2154"
    corners = read.corners.astype(np.float64)
    source = np.stack([corners[..., 0], -corners[..., 2], corners[..., 1]], axis=-1) + origin
    want = expected.vertices[expected.faces]  # the PLY stores float32 coordinates: compare at a millimetre
    key = lambda c: np.lexsort(np.round(c, 2).reshape(len(c), -1).T)  # noqa: E731
    a, b = key(source), key(want)
    assert len(source) == len(want) and np.abs(source[a] - want[b]).max() < 0.02
    assert np.array_equal(read.codes[a], expected.face_labels[b])
    assert np.array_equal(read.instances[a], expected.face_instances[b])
    assert len(set(read.codes)) >= 3  # ground, buildings, trees at least
    # Each face's confidence, as the PLY holds it; faces without points have noData.
    assert np.array_equal(read.label_share[a], expected.face_label_share[b], equal_nan=True)
    assert np.array_equal(read.point_counts[a], expected.face_point_counts[b])
    assert np.isnan(read.label_share).sum() == (read.point_counts == 0).sum() > 0

    tileset = check_tileset(tmp_path / "result.tileset.json")
    placed = tile_to_ecef(tileset, corners.reshape(-1, 3))
    exact = np.column_stack(pyproj.Transformer.from_crs("EPSG:2154", "EPSG:4978", always_xy=True)
                            .transform(*source.reshape(-1, 3).T))
    assert np.abs(placed - exact).max() < 0.005  # PROJ in the CLI, pyproj here: the same place


@pytest.mark.parametrize("args, message", [
    (["-o", "{tmp}/out.ply", "--crs", "EPSG:2154"], "--crs needs a .glb output"),
    (["-o", "{tmp}/out.glb", "--crs", "EPSG:999999"], "--crs: PROJ does not know the CRS 'EPSG:999999'"),
])
def test_bad_crs_is_a_usage_error(cli, crop, tmp_path, args, message):
    run = cli("simplify", *crop, "--ratio", "0.5", *[a.format(tmp=tmp_path) for a in args])
    assert run.returncode == 2
    assert run.stderr.strip().splitlines()[-1] == f"semcollapse: error: {message} (see --help)"
    assert list(tmp_path.iterdir()) == []


def test_without_proj_crs_says_what_it_needs(cli, crop, tmp_path, build_dir):
    """PROJ is loaded only for --crs: without it the rest runs, and --crs says what to install."""
    library = os.path.realpath("/usr/lib/x86_64-linux-gnu/libproj.so.25")
    hide = ["unshare", "--map-root-user", "--mount", "sh", "-c", f'mount --bind /dev/null {library} && exec "$@"',
            "sh", str(build_dir / "bin" / "semcollapse")]
    if subprocess.run(["unshare", "--map-root-user", "--mount", "true"], capture_output=True).returncode:
        pytest.skip("unshare --map-root-user --mount is not permitted here")
    base = ["simplify", *map(str, crop), "--ratio", "0.5", "--quiet", "--no-metrics"]
    run = subprocess.run([*hide, *base, "-o", str(tmp_path / "a.glb"), "--crs", "EPSG:2154"],
                         capture_output=True, text=True, timeout=300)
    assert run.returncode == 2, run.stderr
    assert "--crs needs the PROJ library libproj.so.25" in run.stderr.splitlines()[-1]
    run = subprocess.run([*hide, *base, "-o", str(tmp_path / "b.glb")], capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["b.glb"]
