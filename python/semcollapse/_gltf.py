"""Semantic glTF (EXT_mesh_features + EXT_structural_metadata) and its 3D Tiles tileset."""

from __future__ import annotations

import json
import math
import os
from typing import Any, Sequence

import numpy as np

from . import _arrays, _core
from ._classes import ClassTable
from ._io import PathLike, labeled_mesh_arguments


def tileset_path(path: PathLike) -> str:
    """The tileset write_gltf writes beside a glb: ``<dir>/<stem>.tileset.json``."""
    return _core.tileset_path(os.fspath(path))


def _to_ecef(crs: str):
    """(x, y, z) in crs -> Earth-centred (EPSG:4978), easting/longitude first, by pyproj."""
    try:
        import pyproj
    except ImportError:
        raise ImportError("write_gltf(crs=...) needs pyproj: pip install pyproj") from None
    try:
        return pyproj.Transformer.from_crs(crs, "EPSG:4978", always_xy=True).transform
    except pyproj.exceptions.CRSError:
        raise ValueError(f"crs: pyproj does not know the CRS {crs!r}") from None


def write_gltf(path: PathLike, vertices: Any, faces: Any, face_labels: Any, face_instances: Any = None,
               classes: ClassTable | None = None, origin: Sequence[float] | None = None,
               crs: str | None = None, *, face_label_share: Any = None, face_point_counts: Any = None) -> None:
    """Writes a binary glTF (.glb) whose faces carry their class and instance.

    Each face's row in an EXT_structural_metadata property table (class code, class
    name, instance id) is its EXT_mesh_features feature id, stored as the attribute
    ``_FEATURE_ID_0`` on unshared vertices; one material per class. face_label_share and
    face_point_counts (as a Result has them) become EXT_structural_metadata property
    attributes of the class ``face_confidence``: float32 vertex attributes ``_LABEL_SHARE``
    (-1, its noData, for NaN: a face without points) and ``_POINT_COUNT``, per corner. Vertices are
    stored around ``origin`` (default: the rounded centre of the faces' bounding box), which
    the scene's extras record as ``georeference.origin``, with ``crs`` when given.
    With ``crs`` (e.g. "EPSG:2154") a 3D Tiles 1.1 tileset (tileset_path(path)) is
    written too, whose root transform places the mesh on the globe (pyproj).
    The files appear complete or not at all.
    """
    vertices, faces, face_labels, face_instances, classes = labeled_mesh_arguments(
        vertices, faces, face_labels, face_instances, classes)
    if origin is not None:
        origin = [float(c) for c in origin]
        if len(origin) != 3 or not all(map(math.isfinite, origin)):
            raise ValueError(f"origin: expected 3 finite coordinates, got {origin}")
    if crs is not None and (not isinstance(crs, str) or not crs):
        raise ValueError(f"crs: expected a CRS name such as 'EPSG:2154', got {crs!r}")
    support = _arrays.optional_shares("face_label_share", face_label_share, len(faces))
    counts = _arrays.optional_per_item("face_point_counts", face_point_counts, len(faces), "face")
    to_ecef = _to_ecef(crs) if crs else None
    _core.write_gltf(os.fspath(path), vertices, faces, face_labels, face_instances, support, counts,
                     classes._native, origin, crs or "", to_ecef)


def _georeferenced_box(path: str) -> tuple[list[float], list[float], list[float]]:
    """The origin a write_gltf file records and its vertices' box around it (x east, y north, z up)."""
    with open(path, "rb") as file:
        head = file.read(20)
        if len(head) < 20 or head[:4] != b"glTF" or head[16:20] != b"JSON":
            raise ValueError(f"{path}: not a binary glTF (.glb) file")
        document = json.loads(file.read(int.from_bytes(head[12:16], "little")))
    try:
        origin = document["scenes"][document.get("scene", 0)]["extras"]["georeference"]["origin"]
        accessors = [document["accessors"][p["attributes"]["POSITION"]]
                     for mesh in document["meshes"] for p in mesh["primitives"]]
        lo = np.min([a["min"] for a in accessors], axis=0)
        hi = np.max([a["max"] for a in accessors], axis=0)
    except (KeyError, IndexError, TypeError, ValueError):
        raise ValueError(f"{path}: no georeference origin or positions (a file write_gltf wrote?)") from None
    # glTF's y-up (x, z, -y) back to x east, y north, z up.
    return list(map(float, origin)), [lo[0], -hi[2], lo[1]], [hi[0], -lo[2], hi[1]]


def write_tileset(path: PathLike, glbs: Sequence[PathLike], crs: str) -> None:
    """Writes one 3D Tiles 1.1 tileset for several glb files of write_gltf (the tiles of a city, say).

    The root transform places the first file's origin on the globe as write_gltf's own
    tileset does (pyproj, crs of all the files' coordinates); every file is a tile of its
    own, moved by the difference of the origins, its URI relative to the tileset.
    """
    if not isinstance(crs, str) or not crs:
        raise ValueError(f"crs: expected a CRS name such as 'EPSG:2154', got {crs!r}")
    if not glbs:
        raise ValueError("glbs: a tileset needs at least one glb")
    folder = os.path.dirname(os.path.abspath(os.fspath(path)))
    tiles = [(os.path.relpath(os.path.abspath(os.fspath(glb)), folder), *_georeferenced_box(os.fspath(glb)))
             for glb in glbs]
    _core.write_tileset(os.fspath(path), tiles, _to_ecef(crs))


def feature_table(labels: Any, instances: Any, classes: ClassTable) -> tuple[dict, dict, list[bytes]]:
    """The EXT_structural_metadata schema, a property table and its column bytes for the
    given features (row i: labels[i], instances[i]), as write_gltf stores them.

    The table's bufferView k is columns[k]: class_code, class_name, class_name's string
    offsets and instance. For writers of their own glTF, such as the Blender export hook.
    """
    labels = _arrays.per_item("labels", labels, np.size(labels), "feature")
    instances = _arrays.per_item("instances", instances, len(labels), "feature")
    schema, table, columns = _core.feature_table(labels, instances, classes._native)
    return json.loads(schema), json.loads(table), list(columns)


def confidence_metadata() -> tuple[str, dict, dict]:
    """The EXT_structural_metadata description of the faces' confidence as write_gltf stores it:
    the schema class's id ("face_confidence"), its definition, and a ``propertyAttributes`` entry
    giving both its properties: label_share (noData -1: a face without points) on the float vertex
    attribute ``_LABEL_SHARE`` and point_count on ``_POINT_COUNT``, a face's value on each of its
    corners. For writers of their own glTF, such as the Blender export hook."""
    class_id, definition, attribute = _core.confidence_metadata()
    return class_id, json.loads(definition), json.loads(attribute)
