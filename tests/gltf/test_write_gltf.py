"""sc.write_gltf: the faces' classes and instances in EXT_mesh_features / EXT_structural_metadata,
coordinates around a local origin, and a 3D Tiles tileset that puts the mesh where pyproj says."""

import numpy as np
import pyproj
import pytest

import semcollapse as sc
from gltf_files import (accessor, check_tileset, georeference, property_table, read_glb, read_semantic_glb,
                        tile_to_ecef)
from scene import ORIGIN, grid

ASPRS = sc.ClassTable.asprs()


def gltf_to_source(corners, origin):
    """glTF y-up positions back to source coordinates (x, y, z) = (x, -z, y) + origin."""
    return np.stack([corners[..., 0], -corners[..., 2], corners[..., 1]], axis=-1) + origin


def test_faces_keep_their_class_instance_and_position(tmp_path, validator):
    vertices, faces, labels, instances = grid()
    path = tmp_path / "scene.glb"
    sc.write_gltf(path, vertices, faces, labels, instances, classes=ASPRS)
    validator(path)
    read = read_semantic_glb(path)
    origin = np.array(georeference(read.document)["origin"])
    assert np.array_equal(origin, np.round((vertices.min(0) + vertices.max(0)) / 2))
    assert "crs" not in georeference(read.document)
    # Faces come out grouped by class; match them to the input by their corners.
    source = gltf_to_source(read.corners.astype(np.float64), origin)
    order = np.lexsort(np.round(source, 3).reshape(len(source), -1).T)
    expected = vertices[faces]
    expected_order = np.lexsort(np.round(expected, 3).reshape(len(expected), -1).T)
    assert len(source) == len(faces)
    assert np.abs(source[order] - expected[expected_order]).max() < 1e-5  # float32 around the origin
    assert np.array_equal(read.codes[order], labels[expected_order])
    assert np.array_equal(read.instances[order], instances[expected_order])
    assert [read.names[i] for i in order] == [ASPRS.lookup(int(c))[0] for c in labels[expected_order]]
    assert read.materials == read.names  # one material per class, named after it
    document, _ = read_glb(path)
    assert [m["name"] for m in document["materials"]] == ["ground", "building"]
    building = document["materials"][1]["pbrMetallicRoughness"]["baseColorFactor"]
    assert np.allclose(building[:3], [((c / 255 + 0.055) / 1.055) ** 2.4 for c in ASPRS.lookup(6)[1]], atol=1e-6)
    table = document["extensions"]["EXT_structural_metadata"]["propertyTables"][0]
    assert table["count"] == 3  # (2, 0), (6, 1), (6, 2)


def _file_order(read, vertices, faces):
    """For each face of the file, its index in the input, matched by its corners."""
    source = gltf_to_source(read.corners.astype(np.float64), np.array(georeference(read.document)["origin"]))
    key = lambda c: np.lexsort(np.round(c, 3).reshape(len(c), -1).T)  # noqa: E731
    order = np.empty(len(faces), np.int64)
    order[key(source)] = key(vertices[faces])
    assert np.abs(source - vertices[faces][order]).max() < 1e-5
    return order


def test_faces_carry_their_confidence(tmp_path, validator):
    """label_share and point_count as property attributes, per corner; NaN (no points) as noData -1."""
    vertices, faces, labels, instances = grid()
    rng = np.random.default_rng(3)
    counts = rng.integers(0, 40, len(faces)).astype(np.int32)
    shares = rng.uniform(0.3, 1, len(faces)).astype(np.float32)
    shares[counts == 0] = np.nan
    shares[:5], counts[:5] = 0, 7  # unknown faces with points
    assert np.isnan(shares).sum() > 5
    path = tmp_path / "confidence.glb"
    sc.write_gltf(path, vertices, faces, labels, instances, classes=ASPRS, face_label_share=shares,
                  face_point_counts=counts)
    validator(path)
    read = read_semantic_glb(path)
    order = _file_order(read, vertices, faces)
    assert np.array_equal(read.codes, labels[order])
    assert np.array_equal(read.label_share, shares[order], equal_nan=True)
    assert np.array_equal(read.point_counts, counts[order])
    document, binary = read_glb(path)
    raw = np.concatenate([accessor(document, binary, p["attributes"]["_LABEL_SHARE"])
                          for p in document["meshes"][0]["primitives"]])
    assert np.array_equal(raw == -1, np.repeat(np.isnan(shares[order]), 3))  # noData on all three corners
    # The feature ids and the property table are those of a file without confidence.
    sc.write_gltf(tmp_path / "plain.glb", vertices, faces, labels, instances, classes=ASPRS)
    plain = read_semantic_glb(tmp_path / "plain.glb")
    assert plain.label_share is None and plain.point_counts is None
    assert np.array_equal(plain.corners, read.corners) and np.array_equal(plain.instances, read.instances)
    assert property_table(document, binary) == property_table(*read_glb(tmp_path / "plain.glb"))
    schema = document["extensions"]["EXT_structural_metadata"]["schema"]
    assert schema["classes"]["semantic_feature"] == plain.document["extensions"]["EXT_structural_metadata"][
        "schema"]["classes"]["semantic_feature"]


def test_either_confidence_property_alone(tmp_path, validator):
    """A mesh read from a file with only one of them: the property attribute gives that one."""
    vertices, faces, labels, _ = grid(4)
    counts = np.arange(len(faces), dtype=np.int32)
    sc.write_gltf(tmp_path / "counts.glb", vertices, faces, labels, face_point_counts=counts)
    sc.write_gltf(tmp_path / "shares.glb", vertices, faces, labels, face_label_share=np.full(len(faces), np.nan))
    for name in ("counts.glb", "shares.glb"):
        validator(tmp_path / name)
    only_counts, only_shares = read_semantic_glb(tmp_path / "counts.glb"), read_semantic_glb(tmp_path / "shares.glb")
    assert only_counts.label_share is None and only_shares.point_counts is None
    assert np.array_equal(only_counts.point_counts, counts[_file_order(only_counts, vertices, faces)])
    assert np.isnan(only_shares.label_share).all()
    with pytest.raises(ValueError, match="face_point_counts"):
        sc.write_gltf(tmp_path / "bad.glb", vertices, faces, labels, face_point_counts=counts[:-1])
    with pytest.raises(ValueError, match="point count -1"):
        sc.write_gltf(tmp_path / "bad.glb", vertices, faces, labels, face_point_counts=counts - 1)
    with pytest.raises(ValueError, match="face_label_share"):
        sc.write_gltf(tmp_path / "bad.glb", vertices, faces, labels, face_label_share=np.full(len(faces), 2.0))
    assert not (tmp_path / "bad.glb").exists()


def test_without_instances_or_labels(tmp_path, validator):
    vertices, faces, labels, _ = grid(4)
    sc.write_gltf(tmp_path / "labels.glb", vertices, faces, labels)
    sc.write_gltf(tmp_path / "bare.glb", vertices, faces, None)
    for name in ("labels.glb", "bare.glb"):
        validator(tmp_path / name)
    with_labels, bare = read_semantic_glb(tmp_path / "labels.glb"), read_semantic_glb(tmp_path / "bare.glb")
    assert set(with_labels.instances) == {-1} and set(with_labels.codes) == {2, 6}
    assert set(bare.codes) == {-1} and len(bare.document["materials"]) == 1
    schema = with_labels.document["extensions"]["EXT_structural_metadata"]["schema"]
    assert schema["classes"]["semantic_feature"]["properties"]["instance"]["noData"] == -1


def test_given_origin_and_crs_and_the_tileset(tmp_path, validator):
    vertices, faces, labels, instances = grid()
    path = tmp_path / "georef.glb"
    sc.write_gltf(path, vertices, faces, labels, instances, classes=ASPRS, origin=ORIGIN, crs="EPSG:2154")
    validator(path)
    read = read_semantic_glb(path)
    assert georeference(read.document) == {"origin": ORIGIN.tolist(), "crs": "EPSG:2154"}
    tileset_path = tmp_path / "georef.tileset.json"
    assert sc.tileset_path(path) == str(tileset_path)
    tileset = check_tileset(tileset_path)
    assert tileset["root"]["content"]["uri"] == "georef.glb" and "children" not in tileset["root"]
    # Where a 3D Tiles viewer puts each corner, against pyproj's own projection of the input.
    placed = tile_to_ecef(tileset, read.corners.reshape(-1, 3).astype(np.float64))
    source = gltf_to_source(read.corners.reshape(-1, 3).astype(np.float64), ORIGIN)
    to_ecef = pyproj.Transformer.from_crs("EPSG:2154", "EPSG:4978", always_xy=True)
    exact = np.column_stack(to_ecef.transform(*source.T))
    assert np.abs(placed - exact).max() < 0.002  # metres: the tile is 20 m wide
    lon, lat = pyproj.Transformer.from_crs("EPSG:4978", "EPSG:4326", always_xy=True).transform(*placed[0][:2], placed[0][2])[:2]
    assert 2.2 < lon < 2.5 and 48.7 < lat < 49.0  # near Paris


def test_tileset_transform_at_a_kilometre(tmp_path):
    """The linear root transform drifts from the globe's curvature, as gltf.hpp states."""
    vertices = ORIGIN + np.array([[0, 0, 0], [1000, 0, 0], [0, 1000, 0]], float)
    path = tmp_path / "wide.glb"
    sc.write_gltf(path, vertices, [[0, 1, 2]], [2], origin=ORIGIN, crs="EPSG:2154")
    read = read_semantic_glb(path)
    corners = read.corners.reshape(-1, 3).astype(np.float64)
    placed = tile_to_ecef(check_tileset(tmp_path / "wide.tileset.json"), corners)
    to_ecef = pyproj.Transformer.from_crs("EPSG:2154", "EPSG:4978", always_xy=True)
    exact = np.column_stack(to_ecef.transform(*gltf_to_source(corners, ORIGIN).T))
    error = np.linalg.norm(placed - exact, axis=1)
    assert error[0] < 1e-3 and 0.02 < error[1:].max() < 0.2  # ~ d^2 / 2R = 8 cm at 1 km


def test_one_tileset_for_several_tiles(tmp_path, validator):
    """Tiles of one area, each glb around its own origin, in one tileset (as tiled city runs need)."""
    vertices, faces, labels, instances = grid()
    centres = vertices[faces].mean(axis=1)
    to_ecef = pyproj.Transformer.from_crs("EPSG:2154", "EPSG:4978", always_xy=True)
    paths = []
    for name, part in (("west", centres[:, 0] < ORIGIN[0]), ("east", centres[:, 0] >= ORIGIN[0])):
        paths.append(tmp_path / "tiles" / f"{name}.glb")
        paths[-1].parent.mkdir(exist_ok=True)
        sc.write_gltf(paths[-1], vertices, faces[part], labels[part], instances[part], classes=ASPRS)
        validator(paths[-1])
    origins = [georeference(read_semantic_glb(p).document)["origin"] for p in paths]
    assert origins[0] != origins[1]
    sc.write_tileset(tmp_path / "tileset.json", paths, "EPSG:2154")
    tileset = check_tileset(tmp_path / "tileset.json")
    tiles = tileset["root"]["children"]
    assert [t["content"]["uri"] for t in tiles] == ["tiles/west.glb", "tiles/east.glb"]
    for path, tile, origin in zip(paths, tiles, origins):
        corners = read_semantic_glb(path).corners.reshape(-1, 3).astype(np.float64)
        exact = np.column_stack(to_ecef.transform(*gltf_to_source(corners, origin).T))
        assert np.abs(tile_to_ecef(tileset, corners, tile) - exact).max() < 0.002
    with pytest.raises(ValueError, match="not a binary glTF"):
        sc.write_tileset(tmp_path / "bad.json", [tmp_path / "tileset.json"], "EPSG:2154")
    with pytest.raises(ValueError, match="at least one glb"):
        sc.write_tileset(tmp_path / "bad.json", [], "EPSG:2154")
    assert not (tmp_path / "bad.json").exists()


def test_bad_input_writes_nothing(tmp_path):
    vertices, faces, labels, _ = grid(2)
    path = tmp_path / "out.glb"
    with pytest.raises(ValueError, match="pyproj does not know the CRS 'EPSG:999999'"):
        sc.write_gltf(path, vertices, faces, labels, crs="EPSG:999999")
    with pytest.raises(ValueError, match="face_labels"):
        sc.write_gltf(path, vertices, faces, labels[:-1])
    with pytest.raises(ValueError, match="origin"):
        sc.write_gltf(path, vertices, faces, labels, origin=[0, 0])
    with pytest.raises(ValueError, match="crs"):
        sc.write_gltf(path, vertices, faces, labels, crs="")
    with pytest.raises(ValueError, match=r"missing/out\.glb: directory .* does not exist"):
        sc.write_gltf(tmp_path / "missing" / "out.glb", vertices, faces, labels, crs="EPSG:2154")
    (tmp_path / "out.tileset.json").mkdir()
    with pytest.raises(ValueError, match=r"out\.tileset\.json: is a directory"):
        sc.write_gltf(path, vertices, faces, labels, crs="EPSG:2154")
    (tmp_path / "out.tileset.json").rmdir()
    assert list(tmp_path.iterdir()) == []


def test_feature_table_matches_the_writer(tmp_path):
    """The Blender export hook builds its table with feature_table: the same bytes as write_gltf."""
    from semcollapse._gltf import feature_table

    vertices, faces, labels, instances = grid(4)
    sc.write_gltf(tmp_path / "t.glb", vertices, faces, labels, instances, classes=ASPRS)
    document, binary = read_glb(tmp_path / "t.glb")
    metadata = document["extensions"]["EXT_structural_metadata"]
    features = sorted(set(zip(labels.tolist(), instances.tolist())))
    schema, table, columns = feature_table([f[0] for f in features], [f[1] for f in features], ASPRS)
    assert schema == metadata["schema"]
    views = document["bufferViews"]
    first = metadata["propertyTables"][0]["properties"]["class_code"]["values"]
    for k, column in enumerate(columns):
        view = views[first + k]
        assert binary[view["byteOffset"]:view["byteOffset"] + view["byteLength"]] == column
    assert table["properties"]["class_name"] == {"values": 1, "stringOffsets": 2}  # views counted from 0
    assert table["count"] == metadata["propertyTables"][0]["count"] == len(features)


def test_confidence_metadata_matches_the_writer(tmp_path):
    """The Blender export hook takes the confidence's class and property attribute from confidence_metadata."""
    from semcollapse._gltf import confidence_metadata

    vertices, faces, labels, _ = grid(2)
    sc.write_gltf(tmp_path / "c.glb", vertices, faces, labels, face_label_share=np.full(len(faces), 0.5),
                  face_point_counts=np.full(len(faces), 3))
    metadata = read_glb(tmp_path / "c.glb")[0]["extensions"]["EXT_structural_metadata"]
    class_id, definition, attribute = confidence_metadata()
    assert metadata["schema"]["classes"][class_id] == definition
    assert metadata["propertyAttributes"] == [attribute]


def test_tileset_uri_is_escaped(tmp_path):
    vertices, faces, labels, _ = grid(2)
    sc.write_gltf(tmp_path / "my result #1.glb", vertices, faces, labels, crs="EPSG:2154")
    tileset = check_tileset(tmp_path / "my result #1.tileset.json")
    assert tileset["root"]["content"]["uri"] == "my%20result%20%231.glb"
