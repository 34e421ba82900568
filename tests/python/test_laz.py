"""LAZ written by laspy and lazrs, read by the native reader: the same points, labels and results
as LAS; clear errors (test_laz_native.py has the formats, the command line and the real tiles)."""

import numpy as np
import pytest

import semcollapse as sc
from test_laz_native import tile_las_laz  # noqa: F401  (a fixture: the tile as LAS and as LAZ)

laspy = pytest.importorskip("laspy")
pytest.importorskip("lazrs")


def test_laz_reads_as_its_las(tile, tile_las_laz):
    las, laz = tile_las_laz
    assert laz.read_bytes()[104] & 0x80 and laz.stat().st_size < las.stat().st_size  # really compressed
    from_las, from_laz = sc.read_points(las), sc.read_points(laz)  # the native LAS and LAZ readers
    np.testing.assert_array_equal(from_laz.points, from_las.points)
    np.testing.assert_array_equal(from_laz.labels, from_las.labels)
    np.testing.assert_allclose(from_laz.points, tile.points, atol=0.0005 + 1e-9)  # the file's millimetre grid
    np.testing.assert_array_equal(from_laz.labels, tile.labels)
    assert (from_laz.label_property, from_laz.instances, from_laz.instance_property) == ("classification", None, None)


def test_laz_and_las_give_the_same_result(tile, tile_las_laz):
    las, laz = tile_las_laz
    results = []
    for path in tile_las_laz:
        cloud = sc.read_points(path)
        results.append(sc.simplify(tile.vertices, tile.faces, cloud.points, cloud.labels, target_edges=300))
    a, b = results
    np.testing.assert_array_equal(a.vertices, b.vertices)
    np.testing.assert_array_equal(a.faces, b.faces)
    np.testing.assert_array_equal(a.face_labels, b.face_labels)


def test_classification_of_point_formats_0_to_5_drops_the_flag_bits(tmp_path):
    points = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    laz = tmp_path / "flags.laz"
    header = laspy.LasHeader(point_format=3, version="1.2")
    las = laspy.LasData(header)
    las.x, las.y, las.z = points.T
    las.classification = [2, 6, 31]
    las.synthetic = [True, False, True]  # a flag in the top bits of the same byte
    las.write(str(laz), laz_backend=laspy.LazBackend.Lazrs)
    assert sc.read_points(laz).labels.tolist() == [2, 6, 31]


def test_corrupt_laz_is_a_clear_error(tile, tile_las_laz, tmp_path):
    _, laz = tile_las_laz
    data = bytearray(laz.read_bytes())
    corrupt = tmp_path / "corrupt.laz"
    corrupt.write_bytes(data[: len(data) // 2])  # the compressed points cut in the middle
    with pytest.raises(ValueError, match=r"corrupt\.laz: truncated LAZ file"):
        sc.read_points(corrupt)
    header_only = tmp_path / "header.laz"
    header_only.write_bytes(data[:120])
    with pytest.raises(ValueError, match=r"header\.laz: truncated LAS header"):
        sc.read_points(header_only)


def test_laz_label_and_instance_properties_follow_the_las_rules(tile_las_laz):
    _, laz = tile_las_laz
    assert sc.read_points(laz, label_property="Classification").labels.size > 0
    with pytest.raises(ValueError, match="LAS holds labels only in 'classification', not 'label'"):
        sc.read_points(laz, label_property="label")
    with pytest.raises(ValueError, match="LAS has no instance property 'instance'"):
        sc.read_points(laz, instance_property="instance")

