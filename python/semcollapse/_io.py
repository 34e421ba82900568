"""Mesh and PointCloud records; the mesh readers (PLY, OBJ, OFF, STL, glTF), the PLY / LAS / LAZ point
readers and the writers."""

from __future__ import annotations

import errno
import os
from dataclasses import dataclass, field
from typing import Any, Iterable, Mapping, Union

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
    """The file stored doubles, or coordinates a float cannot hold (write_mesh can keep that precision)."""
    format: str | None = None
    """The file's format: "PLY", "OBJ", "OFF", "STL" or "glTF"."""
    welded_corners: int = 0
    """STL and glTF: corners merged into an identical earlier position while reading."""
    classes: ClassTable | None = None
    """The class table the labels refer to: the one read_mesh was given (ASPRS by default) with
    the classes it lacked added (added_classes); pass it to write_mesh to keep their names."""
    added_classes: dict[str, int] = field(default_factory=dict)
    """Class names of the file (OBJ materials, glTF classes) the table lacked, and the id each got."""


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
    withheld: int = 0
    """Points the file flags withheld (LAS, LAZ), left out: the LAS specification's deleted points."""
    noise: dict[int, int] = field(default_factory=dict)
    """Points of noise classes (LAS, LAZ) left out: class -> count."""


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


def read_mesh(path: PathLike, classes: ClassTable | None = None) -> Mesh:
    """Reads a triangle mesh: PLY, OBJ, OFF, STL or glTF (.glb, .gltf), told by content, else by extension.

    Polygons are fan-triangulated; faces are kept as the file has them (duplicates too).
    PLY: face properties ``label``, ``instance``, ``label_share`` and ``point_count`` fill the
    face arrays. OBJ: coordinates exact as doubles; a face's material (``usemtl``) is its class,
    the ``o`` objects (else the ``g`` groups) its instances. OFF, STL: geometry only; STL's
    identical corners are welded. glTF: every mesh the scene places, node transforms applied,
    y-up turned to z-up and moved by write_gltf's georeference origin; classes and instances from
    EXT_mesh_features and its property table, else the class from the material's name.
    Class names are looked up in ``classes`` (default ClassTable.asprs(); also by a class's
    ``materials`` names, ignoring case, '_', '-' and spaces); a name it lacks gets a new id,
    listed in Mesh.added_classes, and Mesh.classes is the table with them.
    FileNotFoundError for a missing file, ValueError for a bad one.
    """
    if classes is None:
        classes = ClassTable.asprs()
    elif not isinstance(classes, ClassTable):
        raise TypeError(f"classes: expected a ClassTable, got {type(classes).__name__}")
    mesh = _core.read_mesh(_existing(path), classes._native)
    mesh["classes"] = ClassTable._wrap(mesh["classes"])
    return Mesh(**mesh)


def _class_map_text(merges: Mapping[int, int]) -> str:
    """{label: class} as the text parse_class_map reads ("3=4;5=4"); ValueError for a non-integer."""
    def label(value: Any) -> int:
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
            raise ValueError(f"class_map: {value!r} is not an integer label")
        return int(value)
    return ";".join(f"{label(key)}={label(into)}" for key, into in merges.items())


def read_points(path: PathLike, label_property: str | None = None,
                instance_property: str | None = None, class_map: str | Mapping[int, int] | None = None,
                noise_labels: Iterable[int] | None = None) -> PointCloud:
    """Reads a labeled point cloud from PLY, LAS 1.0-1.4 or LAZ (COPC too), recognised by content.

    All through the native readers the command line uses (LAZ decompressed by the
    LASzip code built into them). LAS and LAZ hold labels in ``classification`` and
    no instances; their points flagged withheld, and those of the classes in
    noise_labels (default: the noise of ClassTable.asprs(), 7 and 18; a table's
    noise_labels() for another), are left out and counted (PointCloud.withheld,
    PointCloud.noise). A PLY cloud keeps every point.
    label_property / instance_property name the properties to use; None picks a
    common name (instances are then optional). class_map merges classes as the labels
    are read, after the noise is left out: "A,B,...=C", several joined by ';' ("3,4,5=4":
    ASPRS low, medium and high vegetation as one), or {label: class} as ClassTable.class_map()
    gives it. FileNotFoundError for a missing file,
    ValueError for a bad one (a LAS file that leaves no point too).
    """
    noise = ClassTable.asprs().noise_labels() if noise_labels is None else _arrays.labels("noise_labels", noise_labels)
    if isinstance(class_map, Mapping):
        class_map = _class_map_text(class_map)
    cloud = _core.read_points(_existing(path), label_property or "", instance_property or "", class_map or "",
                              list(noise))
    cloud["instance_property"] = cloud["instance_property"] or None
    return PointCloud(**cloud)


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
