"""Mesh and PointCloud records and the PLY / LAS readers and writer."""

from __future__ import annotations

import errno
import os
from dataclasses import dataclass
from typing import Any, Union

import numpy as np

from . import _arrays, _core
from ._arrays import FloatArray, IntArray, ShareArray
from ._classes import ClassTable
from ._records import Record

PathLike = Union[str, "os.PathLike[str]"]


@dataclass(frozen=True, eq=False, repr=False)
class Mesh(Record):
    """A triangle mesh as read from a file."""

    vertices: FloatArray
    """(N, 3) float64 coordinates."""
    faces: IntArray
    """(M, 3) int32 vertex indices."""
    face_labels: IntArray | None
    """(M,) int32 semantic labels, or None when the file has none."""
    face_instances: IntArray | None
    """(M,) int32 instance ids, or None when the file has none."""
    face_label_share: ShareArray | None
    """(M,) float32 face property ``label_share`` (share of a face's points that carry its
    label, NaN for a face without points), or None when the file has none."""
    face_point_counts: IntArray | None
    """(M,) int32 face property ``point_count`` (points associated with each face), or None."""
    double_precision: bool
    """The file stored doubles (write_mesh can keep that precision)."""


@dataclass(frozen=True, eq=False, repr=False)
class PointCloud(Record):
    """A labeled point cloud as read from a file."""

    points: FloatArray
    """(K, 3) float64 coordinates."""
    labels: IntArray
    """(K,) int32 semantic labels."""
    instances: IntArray | None
    """(K,) int32 instance ids, or None when the file has none."""
    label_property: str
    """The file's property the labels were read from."""
    instance_property: str | None
    """The file's property the instances were read from, or None."""


def _existing(path: PathLike) -> str:
    path = os.fspath(path)
    if not os.path.exists(path):
        raise FileNotFoundError(errno.ENOENT, os.strerror(errno.ENOENT), path)
    return path


def label_property_names() -> tuple[str, ...]:
    """The point properties read as labels when none is named, by priority (case-insensitive)."""
    return tuple(_core.label_property_names())


def instance_property_names() -> tuple[str, ...]:
    """The point properties read as instances when none is named, by priority (case-insensitive)."""
    return tuple(_core.instance_property_names())


def read_mesh(path: PathLike) -> Mesh:
    """Reads a PLY triangle mesh (ascii or binary; polygons are fan-triangulated).

    Face properties ``label``, ``instance``, ``label_share`` and ``point_count``, when
    present, become face_labels, face_instances, face_label_share and face_point_counts.
    FileNotFoundError for a missing file, ValueError for a bad one.
    """
    return Mesh(**_core.read_mesh(_existing(path)))


def read_points(path: PathLike, label_property: str | None = None,
                instance_property: str | None = None) -> PointCloud:
    """Reads a labeled point cloud from PLY, LAS 1.0-1.4 or LAZ (COPC too), recognised by content.

    LAZ goes through laspy and its lazrs backend (optional packages: ``pip install
    laspy lazrs``); PLY and LAS through the native readers the command line uses.
    LAS and LAZ hold labels in ``classification`` and no instances.
    label_property / instance_property name the properties to use; None picks a
    common name (instances are then optional). FileNotFoundError for a missing
    file, ValueError for a bad one.
    """
    path = _existing(path)
    if _is_laz(path):
        return _read_laz(path, label_property, instance_property)
    cloud = _core.read_points(path, label_property or "", instance_property or "")
    cloud["instance_property"] = cloud["instance_property"] or None
    return PointCloud(**cloud)


# LAS public header: signature at 0, point data format at byte 104, whose top two
# bits flag compression (LAZ); the native reader also takes a .laz name as LAZ.
_LAS_SIGNATURE, _POINT_FORMAT_AT = b"LASF", 104


def _is_laz(path: str) -> bool:
    with open(path, "rb") as f:
        header = f.read(_POINT_FORMAT_AT + 1)
    if not header.startswith(_LAS_SIGNATURE):
        return False
    compressed = len(header) > _POINT_FORMAT_AT and header[_POINT_FORMAT_AT] & 0xC0
    return bool(compressed) or path.lower().endswith(".laz")


def _read_laz(path: str, label_property: str | None, instance_property: str | None) -> PointCloud:
    # The same rules as the native LAS reader: labels in classification, no instances.
    if label_property and label_property.lower() != "classification":
        raise ValueError(f"{path}: LAS holds labels only in 'classification', not '{label_property}'")
    if instance_property:
        raise ValueError(f"{path}: LAS has no instance property '{instance_property}'")
    try:
        import laspy
    except ImportError:
        raise ValueError(f"{path}: reading LAZ needs the Python packages laspy and lazrs "
                         "(pip install laspy lazrs)") from None
    try:
        las = laspy.read(path, laz_backend=laspy.LazBackend.Lazrs)
    except Exception as error:  # laspy and lazrs raise their own types, and ValueError, for a bad file
        message = " ".join(str(error).split()) or type(error).__name__
        raise ValueError(f"{path}: cannot read LAZ: {message}") from None
    if len(las.points) == 0:
        raise ValueError(f"{path}: no points")
    points = np.column_stack([np.asarray(las.x), np.asarray(las.y), np.asarray(las.z)]).astype(np.float64)
    labels = np.asarray(las.classification, dtype=np.int32)
    return PointCloud(points=points, labels=labels, instances=None, label_property="classification",
                      instance_property=None)


def labeled_mesh_arguments(vertices: Any, faces: Any, face_labels: Any, face_instances: Any,
                           classes: ClassTable | None) -> tuple:
    """The checked arrays and class table (default: generated per label) of a mesh to write."""
    vertices = _arrays.coordinates("vertices", vertices)
    faces = _arrays.faces("faces", faces, len(vertices))
    face_labels = _arrays.optional_per_item("face_labels", face_labels, len(faces), "face")
    face_instances = _arrays.optional_per_item("face_instances", face_instances, len(faces), "face")
    if classes is None:
        classes = ClassTable.generic()
    elif not isinstance(classes, ClassTable):
        raise TypeError(f"classes: expected a ClassTable, got {type(classes).__name__}")
    return vertices, faces, face_labels, face_instances, classes


def write_mesh(path: PathLike, vertices: Any, faces: Any, face_labels: Any, face_instances: Any = None,
               classes: ClassTable | None = None, double_precision: bool = False, *,
               face_label_share: Any = None, face_point_counts: Any = None) -> None:
    """Writes a binary PLY mesh with per-face ``label`` (and ``instance``) and class colours.

    face_labels may be None (every face is then written with label -1). classes
    gives the face colours (default: generated per label). Vertices are stored as
    float32 unless double_precision. face_label_share and face_point_counts (as a
    Result has them) become the float face property ``label_share`` and the int
    ``point_count``. The file appears complete or not at all.
    """
    vertices, faces, face_labels, face_instances, classes = labeled_mesh_arguments(
        vertices, faces, face_labels, face_instances, classes)
    support = _arrays.optional_shares("face_label_share", face_label_share, len(faces))
    counts = _arrays.optional_per_item("face_point_counts", face_point_counts, len(faces), "face")
    _core.write_mesh(os.fspath(path), vertices, faces, face_labels, face_instances, support, counts,
                     classes._native, bool(double_precision))


def write_points(path: PathLike, points: Any, labels: Any, instances: Any = None) -> None:
    """Writes a labeled point cloud as a binary PLY: double x, y, z, int label (and int instance).

    read_points() reads it back unchanged. The file appears complete or not at all.
    """
    points = _arrays.coordinates("points", points)
    labels = _arrays.per_item("labels", labels, len(points), "point")
    instances = _arrays.optional_per_item("instances", instances, len(points), "point")
    _core.write_points(os.fspath(path), points, labels, instances)
