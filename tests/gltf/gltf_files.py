"""Reading semantic glb files and tilesets back, and the validators the tests run on each.

The Khronos glTF-Validator checks the glTF core but reports EXT_mesh_features and
EXT_structural_metadata as unsupported (an info), so read_semantic_glb checks those two
extensions' rules itself and decodes every face's class and instance from the file.
"""

from __future__ import annotations

import json
import shutil
import struct
import subprocess
from dataclasses import dataclass
from pathlib import Path
from urllib.parse import unquote

import numpy as np

REPO = Path(__file__).resolve().parents[2]
VIEWER = REPO / "docs" / "viewer"
_COMPONENTS = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}
_WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}


def node_tools_missing() -> str | None:
    """Why the validator cannot run here, or None."""
    if shutil.which("node") is None:
        return "node is not installed"
    if not (VIEWER / "node_modules" / "gltf-validator").is_dir():
        return f"run `npm ci` in {VIEWER} (scripts/setup.sh does)"
    return None


def khronos_validate(path: Path) -> dict:
    """The glTF-Validator's report on the file; fails the test on any error or warning."""
    run = subprocess.run(["node", str(VIEWER / "validate.mjs"), str(path)], capture_output=True, text=True,
                         timeout=120)
    assert run.stdout, run.stderr
    report = json.loads(run.stdout)
    problems = [m for m in report["messages"] if m["severity"] <= 1]  # 0 error, 1 warning
    assert (report["numErrors"], report["numWarnings"]) == (0, 0), problems
    assert run.returncode == 0
    return report


def read_glb(path: Path, alignment: int = 8) -> tuple[dict, bytes]:
    """The JSON and binary chunks, checking the container, the chunks' padding to `alignment`
    (8: what EXT_structural_metadata asks; the glTF core asks 4) and each bufferView's start."""
    data = Path(path).read_bytes()
    magic, version, length = struct.unpack_from("<4sII", data)
    assert (magic, version, length) == (b"glTF", 2, len(data))
    json_length, json_type = struct.unpack_from("<I4s", data, 12)
    assert json_type == b"JSON" and json_length % alignment == 0
    document = json.loads(data[20:20 + json_length])
    bin_length, bin_type = struct.unpack_from("<I4s", data, 20 + json_length)
    assert bin_type == b"BIN\0" and bin_length % alignment == 0
    binary = data[28 + json_length:28 + json_length + bin_length]
    assert len(binary) == bin_length >= document["buffers"][0]["byteLength"]
    for index, view in enumerate(document.get("bufferViews", [])):
        assert view.get("byteOffset", 0) % alignment == 0, f"bufferView {index} is not {alignment}-byte aligned"
    return document, binary


def _view(document: dict, binary: bytes, index: int) -> bytes:
    view = document["bufferViews"][index]
    offset = view.get("byteOffset", 0)
    return binary[offset:offset + view["byteLength"]]


def accessor(document: dict, binary: bytes, index: int) -> np.ndarray:
    a = document["accessors"][index]
    assert "byteStride" not in document["bufferViews"][a["bufferView"]]
    values = np.frombuffer(_view(document, binary, a["bufferView"]), _COMPONENTS[a["componentType"]],
                           a["count"] * _WIDTH[a["type"]], a.get("byteOffset", 0))
    return values.reshape(a["count"], -1) if a["type"] != "SCALAR" else values


@dataclass
class SemanticFaces:
    """Per face of the file, in file order: its corners' positions (glTF frame), class code,
    class name, instance, and the material name of its primitive."""

    corners: np.ndarray  # (F, 3, 3)
    codes: np.ndarray
    names: list[str]
    instances: np.ndarray
    materials: list[str]
    document: dict
    label_share: np.ndarray | None = None  # NaN where the file has noData (a face without points)
    point_counts: np.ndarray | None = None


def property_table(document: dict, binary: bytes, index: int = 0) -> dict[str, list]:
    """The columns of a property table, decoded; checks them against the schema."""
    metadata = document["extensions"]["EXT_structural_metadata"]
    table = metadata["propertyTables"][index]
    schema_class = metadata["schema"]["classes"][table["class"]]
    assert set(table["properties"]) == set(schema_class["properties"]) == {"class_code", "class_name", "instance"}
    count = table["count"]
    columns = {}
    for name in ("class_code", "instance"):
        assert schema_class["properties"][name]["componentType"] == "INT32"
        values = np.frombuffer(_view(document, binary, table["properties"][name]["values"]), "<i4")
        assert len(values) == count
        columns[name] = values.tolist()
    names = table["properties"]["class_name"]
    offsets = np.frombuffer(_view(document, binary, names["stringOffsets"]), "<u4")
    text = _view(document, binary, names["values"])
    assert len(offsets) == count + 1 and offsets[0] == 0 and offsets[-1] == len(text)
    assert np.all(np.diff(offsets.astype(np.int64)) >= 0)
    columns["class_name"] = [text[a:b].decode("utf-8") for a, b in zip(offsets[:-1], offsets[1:])]
    return columns


CONFIDENCE = {"label_share": "_LABEL_SHARE", "point_count": "_POINT_COUNT"}


def confidence_attribute(document: dict) -> dict[str, str] | None:
    """The attribute of each confidence property the file's property attribute gives (None without one),
    checked against the class face_confidence: float32 scalars, label_share's noData -1."""
    metadata = document["extensions"]["EXT_structural_metadata"]
    classes = metadata["schema"]["classes"]
    if "propertyAttributes" not in metadata:
        assert "face_confidence" not in classes
        return None
    (attribute,) = metadata["propertyAttributes"]
    assert attribute["class"] == "face_confidence"
    properties = classes["face_confidence"]["properties"]
    assert set(properties) == set(CONFIDENCE) and set(attribute["properties"]) <= set(CONFIDENCE)
    for name, declared in properties.items():
        assert (declared["type"], declared["componentType"]) == ("SCALAR", "FLOAT32")
        assert not declared.get("required", False)  # either may be missing
    assert properties["label_share"]["noData"] == -1 and "noData" not in properties["point_count"]
    return {name: given["attribute"] for name, given in attribute["properties"].items()}


def _confidence_of_faces(document: dict, binary: bytes, primitive: dict, attributes: dict[str, str] | None,
                         faces: int) -> dict[str, np.ndarray]:
    """A primitive's confidence per face: its property attributes' corners, checked to agree over each face."""
    if attributes is None:
        assert "EXT_structural_metadata" not in primitive.get("extensions", {})
        assert not set(primitive["attributes"]) & set(CONFIDENCE.values())
        return {}
    assert primitive["extensions"]["EXT_structural_metadata"] == {"propertyAttributes": [0]}
    out = {}
    for name, semantic in attributes.items():
        a = document["accessors"][primitive["attributes"][semantic]]
        assert (a["componentType"], a["type"], a["count"]) == (5126, "SCALAR", 3 * faces)
        corners = accessor(document, binary, primitive["attributes"][semantic]).reshape(-1, 3)
        assert np.all(np.isfinite(corners)), "glTF allows no NaN or infinity"
        assert np.all(corners == corners[:, :1]), f"a face's corners differ in {name}"
        out[name] = corners[:, 0]
    return out


def read_semantic_glb(path: Path, alignment: int = 8, mesh_name: str | None = None) -> SemanticFaces:
    """Decodes each face's feature in the file's mesh (or the one named mesh_name), checking
    EXT_mesh_features and EXT_structural_metadata: both declared, a _FEATURE_ID_0 attribute
    constant over each face (unshared vertices), featureCount equal to the ids present, every
    id a row of the mesh's property table; and its confidence, when the file has the property
    attribute of face_confidence, checked by confidence_attribute and _confidence_of_faces."""
    document, binary = read_glb(path, alignment)
    assert {"EXT_mesh_features", "EXT_structural_metadata"} <= set(document["extensionsUsed"])
    assert "extensionsRequired" not in document  # both are optional extensions
    meshes = document["meshes"] if mesh_name is None else [m for m in document["meshes"] if m["name"] == mesh_name]
    assert len(meshes) == 1
    table_index = meshes[0]["primitives"][0]["extensions"]["EXT_mesh_features"]["featureIds"][0]["propertyTable"]
    table = property_table(document, binary, table_index)
    attributes = confidence_attribute(document)
    corners, ids, materials, confidence = [], [], [], {name: [] for name in attributes or {}}
    for mesh in meshes:
        for primitive in mesh["primitives"]:
            assert primitive.get("mode", 4) == 4 and "indices" not in primitive
            feature_ids = primitive["extensions"]["EXT_mesh_features"]["featureIds"]
            assert len(feature_ids) == 1 and feature_ids[0]["attribute"] == 0
            assert feature_ids[0]["propertyTable"] == table_index
            position = accessor(document, binary, primitive["attributes"]["POSITION"])
            feature = accessor(document, binary, primitive["attributes"]["_FEATURE_ID_0"])
            assert np.all(feature == np.round(feature)) and feature.min() >= 0
            per_face = feature.reshape(-1, 3)
            assert np.all(per_face == per_face[:, :1]), "a face's corners differ in feature id"
            assert feature_ids[0]["featureCount"] == len(np.unique(feature))
            corners.append(position.reshape(-1, 3, 3))
            ids.append(per_face[:, 0].astype(np.int64))
            materials += [document["materials"][primitive["material"]]["name"]] * len(per_face)
            for name, values in _confidence_of_faces(document, binary, primitive, attributes, len(per_face)).items():
                confidence[name].append(values)
    ids = np.concatenate(ids)
    assert ids.max() < len(table["class_code"])
    shares = np.concatenate(confidence["label_share"]) if "label_share" in confidence else None
    if shares is not None:
        assert np.all((shares == -1) | ((shares >= 0) & (shares <= 1)))
        shares = np.where(shares == -1, np.nan, shares)
    counts = np.concatenate(confidence["point_count"]) if "point_count" in confidence else None
    if counts is not None:
        assert np.all(counts == np.round(counts)) and counts.min() >= 0
        counts = counts.astype(np.int64)
    return SemanticFaces(np.concatenate(corners), np.array(table["class_code"])[ids],
                         [table["class_name"][i] for i in ids], np.array(table["instance"])[ids], materials,
                         document, shares, counts)


def georeference(document: dict) -> dict:
    return document["scenes"][document.get("scene", 0)]["extras"]["georeference"]


def _positions(glb: Path) -> np.ndarray:
    document, binary = read_glb(glb)
    return np.concatenate([accessor(document, binary, p["attributes"]["POSITION"])
                           for m in document["meshes"] for p in m["primitives"]])


def _z_up(gltf_positions: np.ndarray) -> np.ndarray:
    """3D Tiles' turn of glTF's y-up into z-up."""
    return np.column_stack([gltf_positions[:, 0], -gltf_positions[:, 2], gltf_positions[:, 1]])


def _matrix(tile: dict) -> np.ndarray:
    matrix = np.array(tile.get("transform", np.eye(4).ravel()), dtype=float)
    assert matrix.shape == (16,)
    return matrix.reshape(4, 4).T  # column-major


def _inside(points: np.ndarray, volume: dict) -> bool:
    box = np.array(volume["box"], dtype=float)
    assert box.shape == (12,)
    half = np.abs(box[3:].reshape(3, 3)).sum(axis=0)
    return bool(np.all(np.abs(points - box[:3]) <= half + 1e-3))


def content_tiles(tileset: dict) -> list[dict]:
    """The tiles with content: the root, or its children."""
    root = tileset["root"]
    return [root] if "content" in root else root["children"]


def check_tileset(path: Path) -> dict:
    """The 3D Tiles 1.1 rules a semcollapse tileset must meet (the CesiumGS validator is not
    installable from this project's npm registry): version, geometric errors no larger than
    the parent's, an invertible root transform, boxes holding their tiles' vertices (the
    children's in the root's frame too), and contents that exist."""
    tileset = json.loads(Path(path).read_text())
    assert tileset["asset"]["version"] == "1.1"
    root = tileset["root"]
    assert 0 <= root["geometricError"] <= tileset["geometricError"]
    transform = _matrix(root)
    assert np.allclose(transform[3], [0, 0, 0, 1]) and abs(np.linalg.det(transform[:3, :3])) > 0.5
    for tile in content_tiles(tileset):
        assert tile["geometricError"] <= root["geometricError"] and "children" not in tile
        local = _z_up(_positions(Path(path).parent / unquote(tile["content"]["uri"])))
        assert _inside(local, tile["boundingVolume"]), "a vertex lies outside its tile's box"
        child = _matrix(tile) if tile is not root else np.eye(4)
        assert np.allclose(child[:3, :3], np.eye(3))  # children are only moved
        assert _inside(local + child[:3, 3], root["boundingVolume"])
    return tileset


def tile_to_ecef(tileset: dict, gltf_positions: np.ndarray, tile: dict | None = None) -> np.ndarray:
    """Where a viewer puts glTF positions of a tile's content (default: the root's): y-up to
    z-up, the tile's own transform, then the root's."""
    root = _matrix(tileset["root"])
    child = np.eye(4) if tile is None or tile is tileset["root"] else _matrix(tile)
    matrix = root @ child
    return _z_up(gltf_positions) @ matrix[:3, :3].T + matrix[:3, 3]
