"""LAZ through the native reader (the vendored LASzip): the same points and labels as the
uncompressed file and as laspy, from read_points and the command line; clear errors; the real tiles."""

import subprocess

import numpy as np
import pytest

import semcollapse as sc

laspy = pytest.importorskip("laspy")
pytest.importorskip("lazrs")

# (point format, LAS version): LASzip's pointwise coder (formats 0-5) and its layered one (6-10).
FORMATS = [(1, "1.2"), (3, "1.2"), (1, "1.4"), (3, "1.4"), (6, "1.4"), (8, "1.4")]

# The real LAZ tiles and their class counts (../shared/datasets/real/README.md), noise included.
REAL_TILES = {
    "ign_stbarth_100m.laz": {1: 114_784, 2: 30_825, 5: 49_196, 6: 54_277, 7: 38},
    "ign_building_50m.laz": {1: 2_430, 2: 33_888, 3: 17_836, 4: 5_179, 5: 60_410, 6: 17_636},
    "ign_water_50m.laz": {1: 223, 2: 64_856, 3: 6_540, 4: 9_106, 5: 125_650, 9: 14_940, 65: 250},
}


def write_las(path, points, labels, point_format=6, version="1.4", flags=None):
    """LAS (LAZ when path ends in .laz, through lazrs) at a millimetre scale, written by laspy;
    `flags` sets the synthetic and withheld bits (formats 0-5: in the classification byte)."""
    header = laspy.LasHeader(point_format=point_format, version=version)
    header.offsets = np.floor(points.min(axis=0))
    header.scales = [0.001, 0.001, 0.001]
    las = laspy.LasData(header)
    las.x, las.y, las.z = points[:, 0], points[:, 1], points[:, 2]
    las.classification = labels
    if flags is not None:
        las.synthetic, las.withheld = flags, ~flags
    las.write(str(path), laz_backend=laspy.LazBackend.Lazrs if str(path).endswith(".laz") else None)
    return path


ASPRS_NOISE = (7, 18)


def laspy_points(path):
    """The points laspy reads, but those flagged withheld and those of the ASPRS noise classes."""
    las = laspy.read(str(path), laz_backend=laspy.LazBackend.Lazrs)
    kept = ~np.asarray(las.withheld, bool) & ~np.isin(np.asarray(las.classification), ASPRS_NOISE)
    points = np.column_stack([np.asarray(las.x), np.asarray(las.y), np.asarray(las.z)])
    return points[kept], np.asarray(las.classification)[kept]


def random_cloud(count, max_label, seed=3):
    """National-grid coordinates (Lambert-93 magnitudes), over more than one LAZ chunk (50,000 points)."""
    rng = np.random.default_rng(seed)
    points = rng.uniform([0, 0, 0], [100, 100, 30], (count, 3)) + [870_000.0, 6_620_000.0, 50.0]
    return points, rng.integers(0, max_label + 1, count), rng.random(count) < 0.3


@pytest.mark.parametrize("point_format,version", FORMATS)
def test_laz_reads_as_its_las_and_as_laspy(tmp_path, point_format, version):
    points, labels, flags = random_cloud(70_000, 31 if point_format <= 5 else 255)
    las = write_las(tmp_path / "cloud.las", points, labels, point_format, version, flags)
    laz = write_las(tmp_path / "cloud.laz", points, labels, point_format, version, flags)
    assert laz.read_bytes()[104] & 0x80 and laz.stat().st_size < las.stat().st_size / 2  # really compressed
    from_las, from_laz = sc.read_points(las), sc.read_points(laz)
    np.testing.assert_array_equal(from_laz.points, from_las.points)  # bit for bit
    np.testing.assert_array_equal(from_laz.labels, from_las.labels)
    reference_points, reference_labels = laspy_points(laz)
    np.testing.assert_array_equal(from_laz.points, reference_points)
    np.testing.assert_array_equal(from_laz.labels, reference_labels)
    noise = np.isin(labels, ASPRS_NOISE)
    np.testing.assert_array_equal(from_laz.labels, labels[flags & ~noise])  # the flags stay out of the labels
    # Withheld points (~flags) are left out, and counted; so are the kept points of noise classes.
    assert from_laz.withheld == from_las.withheld == np.count_nonzero(~flags) > 0
    assert from_laz.noise == from_las.noise == {c: np.count_nonzero(flags & (labels == c)) for c in ASPRS_NOISE}
    assert all(from_laz.noise.values())
    assert (from_laz.label_property, from_laz.instances, from_laz.instance_property) == ("classification", None, None)


@pytest.fixture
def tile_las_laz(tile, tmp_path):
    """The tile's points as LAS and as LAZ, both from laspy."""
    las, laz = tmp_path / "tile.las", tmp_path / "tile.laz"
    write_las(las, tile.points, tile.labels)
    write_las(laz, tile.points, tile.labels)
    return las, laz


def simplify(cli, mesh, points, out):
    return subprocess.run([cli, "simplify", mesh, points, "-o", out, "--edges", "300"], capture_output=True,
                          text=True)


def test_cli_simplifies_with_laz_as_with_las(cli, tile_paths, tile_las_laz, tmp_path):
    outputs = []
    for points in tile_las_laz:
        out = tmp_path / f"{points.stem}_{points.suffix[1:]}.ply"
        run = simplify(cli, tile_paths[0], points, out)
        assert run.returncode == 0, run.stderr
        outputs.append(out.read_bytes())
    assert outputs[0] == outputs[1]


def test_cli_names_a_truncated_laz(cli, tile_paths, tile_las_laz, tmp_path):
    _, laz = tile_las_laz
    data = laz.read_bytes()
    cut = tmp_path / "cut.laz"
    cut.write_bytes(data[: len(data) // 2])
    out = tmp_path / "out.ply"
    run = simplify(cli, tile_paths[0], cut, out)
    assert run.returncode == 1 and not out.exists()
    lines = run.stderr.splitlines()
    assert len([line for line in lines if line.startswith("semcollapse:")]) == 1, run.stderr
    assert lines[-1].startswith("semcollapse: error: ") and f"{cut}: truncated LAZ file" in lines[-1], run.stderr


def test_read_points_names_a_truncated_laz(tile_las_laz, tmp_path):
    _, laz = tile_las_laz
    cut = tmp_path / "cut.laz"
    cut.write_bytes(laz.read_bytes()[:-3])
    with pytest.raises(ValueError, match=r"cut\.laz: truncated LAZ file"):
        sc.read_points(cut)


def test_read_points_does_not_need_laspy_for_laz(tile_las_laz, monkeypatch):
    _, laz = tile_las_laz
    import sys
    monkeypatch.setitem(sys.modules, "laspy", None)  # import laspy now fails
    monkeypatch.setitem(sys.modules, "lazrs", None)
    assert len(sc.read_points(laz).points) > 0


@pytest.mark.parametrize("name", sorted(REAL_TILES))
def test_real_tiles_read_as_laspy_reads_them(datasets, name):
    path = datasets / "real" / name
    if not path.is_file():
        pytest.skip(f"{path} is absent")
    cloud = sc.read_points(path)
    labels, counts = np.unique(cloud.labels, return_counts=True)
    expected = REAL_TILES[name]
    assert dict(zip(labels.tolist(), counts.tolist())) == {c: n for c, n in expected.items() if c not in ASPRS_NOISE}
    assert cloud.noise == {c: n for c, n in expected.items() if c in ASPRS_NOISE}
    reference_points, reference_labels = laspy_points(path)
    np.testing.assert_array_equal(cloud.points, reference_points)  # bit-exact doubles
    np.testing.assert_array_equal(cloud.labels, reference_labels)
