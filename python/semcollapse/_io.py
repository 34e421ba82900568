"""Mesh and PointCloud records and the PLY / LAS readers and writer."""

from __future__ import annotations

import errno
import os
from dataclasses import dataclass
from typing import Any, Union

from . import _arrays, _core
from ._arrays import FloatArray, IntArray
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


def read_mesh(path: PathLike) -> Mesh:
    """Reads a PLY triangle mesh (ascii or binary; polygons are fan-triangulated).

    Face properties ``label`` and ``instance``, when present, become face_labels and
    face_instances. FileNotFoundError for a missing file, ValueError for a bad one.
    """
    return Mesh(**_core.read_mesh(_existing(path)))


def read_points(path: PathLike, label_property: str | None = None,
                instance_property: str | None = None) -> PointCloud:
    """Reads a labeled point cloud from PLY or LAS 1.2-1.4 (recognised by content).

    label_property / instance_property name the properties to use; None picks a
    common name (instances are then optional). FileNotFoundError for a missing
    file, ValueError for a bad one (LAZ: decompress it first).
    """
    cloud = _core.read_points(_existing(path), label_property or "", instance_property or "")
    cloud["instance_property"] = cloud["instance_property"] or None
    return PointCloud(**cloud)


def write_mesh(path: PathLike, vertices: Any, faces: Any, face_labels: Any, face_instances: Any = None,
               classes: ClassTable | None = None, double_precision: bool = False) -> None:
    """Writes a binary PLY mesh with per-face ``label`` (and ``instance``) and class colours.

    face_labels may be None (every face is then written with label -1). classes
    gives the face colours (default: generated per label). Vertices are stored as
    float32 unless double_precision. The file appears complete or not at all.
    """
    vertices = _arrays.coordinates("vertices", vertices)
    faces = _arrays.faces("faces", faces, len(vertices))
    face_labels = _arrays.optional_per_item("face_labels", face_labels, len(faces), "face")
    face_instances = _arrays.optional_per_item("face_instances", face_instances, len(faces), "face")
    if classes is None:
        classes = ClassTable.generic()
    elif not isinstance(classes, ClassTable):
        raise TypeError(f"classes: expected a ClassTable, got {type(classes).__name__}")
    _core.write_mesh(os.fspath(path), vertices, faces, face_labels, face_instances, classes._native,
                     bool(double_precision))


def write_points(path: PathLike, points: Any, labels: Any, instances: Any = None) -> None:
    """Writes a labeled point cloud as a binary PLY: double x, y, z, int label (and int instance).

    read_points() reads it back unchanged. The file appears complete or not at all.
    """
    points = _arrays.coordinates("points", points)
    labels = _arrays.per_item("labels", labels, len(points), "point")
    instances = _arrays.optional_per_item("instances", instances, len(points), "point")
    _core.write_points(os.fspath(path), points, labels, instances)
