"""Memory-mapped views of binary PLY meshes, binary PLY point clouds and LAS files.

A tiled run reads a city that may not fit in memory several times over: these
readers map the file and hand out numpy views, so that only the pages a tile
touches are read, and the operating system may drop them again.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from . import _core

_PLY_SCALARS = {
    "char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "i2", "int16": "i2",
    "ushort": "u2", "uint16": "u2", "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
    "float": "f4", "float32": "f4", "double": "f8", "float64": "f8",
}
# Point label and instance properties by priority: the core reader's own list.
_LABEL_NAMES = tuple(_core.label_property_names())
_INSTANCE_NAMES = tuple(_core.instance_property_names())
_MAX_HEADER = 1 << 16


@dataclass(frozen=True)
class MappedMesh:
    """A triangle mesh whose arrays are views of the file."""

    vertices: npt.NDArray[np.floating]
    """(N, 3) x, y, z (the file's float type)."""
    faces: npt.NDArray[np.integer]
    """(M, 3) vertex indices (the file's integer type)."""


@dataclass(frozen=True)
class MappedPoints:
    """A labeled point cloud; xyz(i) converts only the points asked for."""

    count: int
    _labels: npt.NDArray[np.integer]
    _instances: npt.NDArray[np.integer] | None
    _x: npt.NDArray[np.number]
    _y: npt.NDArray[np.number]
    _z: npt.NDArray[np.number]
    _scale: tuple[float, float, float] = (1.0, 1.0, 1.0)
    _offset: tuple[float, float, float] = (0.0, 0.0, 0.0)
    _label_mask: int = -1
    """LAS formats 0-5 keep flags in the top 3 bits of the classification byte."""
    _flags: npt.NDArray[np.integer] | None = None
    _withheld_bit: int = 0
    """LAS: the byte holding the withheld flag, and its bit."""
    _noise: tuple[int, ...] = ()
    """LAS: the classes left out as noise."""

    def left_out(self, start: int, stop: int) -> npt.NDArray[np.bool_]:
        """Of points [start, stop): flagged withheld or of a noise class (LAS), which the core's reader
        leaves out."""
        if self._flags is None:
            return np.zeros(stop - start, bool)
        withheld = (self._flags[start:stop] & self._withheld_bit) != 0
        return withheld | np.isin(self._labels[start:stop] & self._label_mask, self._noise)

    def kept(self) -> npt.NDArray[np.int64]:
        """The indices of the points not left out: the cloud read_points() gives."""
        return np.flatnonzero(~self.left_out(0, self.count))

    def labels(self, index: npt.NDArray[np.integer]) -> npt.NDArray[np.int32]:
        return (self._labels[index].astype(np.int64) & self._label_mask).astype(np.int32)

    def instances(self, index: npt.NDArray[np.integer]) -> npt.NDArray[np.int32] | None:
        return None if self._instances is None else self._instances[index].astype(np.int32)

    def xy(self, start: int, stop: int) -> npt.NDArray[np.float64]:
        """(n, 2) float64 x, y of points [start, stop)."""
        return np.column_stack([self._x[start:stop] * self._scale[0] + self._offset[0],
                                self._y[start:stop] * self._scale[1] + self._offset[1]])

    def xyz(self, index: npt.NDArray[np.integer]) -> npt.NDArray[np.float64]:
        """(n, 3) float64 coordinates of the points at `index`."""
        return np.column_stack([axis[index] * scale + offset
                                for axis, scale, offset in zip((self._x, self._y, self._z), self._scale, self._offset)])


def _fail(path: str, message: str) -> ValueError:
    return ValueError(f"{path}: {message}")


def _ply_header(path: str) -> tuple[str, int, list[tuple[str, int, list[list[str]]]]]:
    """Format, data offset and elements (name, count, property lines split) of a PLY file."""
    with open(path, "rb") as f:
        head = f.read(_MAX_HEADER)
    if not head.startswith(b"ply"):
        raise _fail(path, "not a PLY file")
    end = head.find(b"end_header")
    if end < 0:
        raise _fail(path, "PLY header has no end_header")
    offset = head.index(b"\n", end) + 1
    fmt = ""
    elements: list[tuple[str, int, list[list[str]]]] = []
    for line in head[:end].decode("ascii", "replace").splitlines()[1:]:
        words = line.split()
        if not words or words[0] in ("comment", "obj_info"):
            continue
        if words[0] == "format":
            fmt = words[1]
        elif words[0] == "element" and len(words) == 3:
            elements.append((words[1], int(words[2]), []))
        elif words[0] == "property" and elements:
            elements[-1][2].append(words[1:])
    if fmt not in ("binary_little_endian", "binary_big_endian"):
        raise _fail(path, f"a tiled run memory-maps binary PLY, this file is {fmt or 'of no known format'} "
                          "(convert it to binary PLY first)")
    return fmt, offset, elements


def _scalar(path: str, name: str, endian: str) -> str:
    if name not in _PLY_SCALARS:
        raise _fail(path, f"unknown PLY property type {name!r}")
    return endian + _PLY_SCALARS[name]


def _element_dtype(path: str, properties: list[list[str]], endian: str) -> np.dtype:
    """Record type of an element: scalars, and lists read as 3 items (the caller checks each count)."""
    fields = []
    for words in properties:
        if words[0] == "list":
            fields += [(f"{words[3]}_count", _scalar(path, words[1], endian)),
                       (words[3], _scalar(path, words[2], endian), 3)]
        else:
            fields.append((words[1], _scalar(path, words[0], endian)))
    return np.dtype(fields)


def _ply_elements(path: str) -> dict[str, np.memmap]:
    """Every element of a binary PLY whose lists are all triangles, as memory-mapped records."""
    fmt, offset, elements = _ply_header(path)
    endian = "<" if fmt == "binary_little_endian" else ">"
    size = os.path.getsize(path)
    mapped: dict[str, np.memmap] = {}
    for name, count, properties in elements:
        dtype = _element_dtype(path, properties, endian)
        if offset + count * dtype.itemsize > size:
            raise _fail(path, f"truncated: the {name} element ends past the end of the file")
        if count:
            mapped[name] = np.memmap(path, dtype, "r", offset, (count,))
            for words in properties:
                if words[0] == "list" and (mapped[name][f"{words[3]}_count"] != 3).any():
                    raise _fail(path, f"{name} lists of other than 3 items: a tiled run needs a triangle "
                                      "mesh (triangulate it first)")
        offset += count * dtype.itemsize
    return mapped


def _field(records: np.memmap, names: tuple[str, ...]) -> str | None:
    """The first of `names` (lower case) that the records have, in the file's spelling."""
    present = {name.lower(): name for name in records.dtype.names}
    for name in names:
        if name in present:
            return present[name]
    return None


def map_mesh(path: str) -> MappedMesh:
    """A binary PLY triangle mesh: vertex x, y, z and face vertex_indices (or vertex_index)."""
    elements = _ply_elements(path)
    vertex, face = elements.get("vertex"), elements.get("face")
    if vertex is None or face is None:
        raise _fail(path, "a mesh needs vertex and face elements")
    if not {"x", "y", "z"} <= set(vertex.dtype.names):
        raise _fail(path, "vertices have no x, y, z")
    index = _field(face, ("vertex_indices", "vertex_index"))
    if index is None or face.dtype[index].base.kind not in "iu" or face.dtype[index].shape != (3,):
        raise _fail(path, "faces have no integer vertex_indices list")
    return MappedMesh(vertices=_xyz_view(vertex), faces=face[index])


def _xyz_view(vertex: np.memmap) -> npt.NDArray[np.floating]:
    """(N, 3) view of x, y, z when they are consecutive and of one type, else a copy."""
    types = {vertex.dtype[name] for name in ("x", "y", "z")}
    fields = vertex.dtype.fields
    one_type = len(types) == 1
    item = next(iter(types)).itemsize
    consecutive = fields["y"][1] == fields["x"][1] + item and fields["z"][1] == fields["x"][1] + 2 * item
    if one_type and consecutive:
        return np.ndarray((len(vertex), 3), next(iter(types)), vertex, fields["x"][1], (vertex.dtype.itemsize, item))
    return np.column_stack([vertex["x"], vertex["y"], vertex["z"]]).astype(np.float64)


def map_points(path: str, noise_labels: tuple[int, ...] = tuple(_core.ClassTable.asprs().noise_labels())
               ) -> MappedPoints:
    """A labeled point cloud: binary PLY (label and instance as the core's reader names them) or LAS 1.0-1.4,
    whose points of the noise_labels classes are left out as read_points() leaves them out."""
    with open(path, "rb") as f:
        magic = f.read(4)
    if magic == b"LASF":
        return _map_las(path, noise_labels)
    vertex = _ply_elements(path).get("vertex")
    if vertex is None or not {"x", "y", "z"} <= set(vertex.dtype.names):
        raise _fail(path, "points need a vertex element with x, y, z")
    label = _field(vertex, _LABEL_NAMES)
    if label is None:
        raise _fail(path, "points have no label property (one of " + ", ".join(_LABEL_NAMES) + ")")
    instance = _field(vertex, _INSTANCE_NAMES)
    return MappedPoints(count=len(vertex), _labels=vertex[label],
                        _instances=None if instance is None else vertex[instance],
                        _x=vertex["x"], _y=vertex["y"], _z=vertex["z"])


_LAS_RECORD_LENGTHS = (20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67)


def _map_las(path: str, noise_labels: tuple[int, ...]) -> MappedPoints:
    """Uncompressed LAS: coordinates as the file's scaled int32, classification as its byte."""
    size = os.path.getsize(path)
    header = np.fromfile(path, np.uint8, min(size, 375))
    if len(header) < 227:
        raise _fail(path, "truncated LAS header")

    def at(offset: int, dtype: str) -> int | float:
        return header[offset:offset + np.dtype(dtype).itemsize].view(dtype)[0].item()

    fmt, minor = int(at(104, "u1")), int(at(25, "u1"))
    if fmt & 0xC0 or path.lower().endswith(".laz"):
        raise _fail(path, "LAZ (compressed LAS) is not supported: decompress it first")
    if fmt > 10:
        raise _fail(path, f"unsupported LAS point data format {fmt}")
    record = int(at(105, "<u2"))
    if record < _LAS_RECORD_LENGTHS[fmt]:
        raise _fail(path, f"LAS point record length {record} is shorter than format {fmt}'s")
    count = int(at(107, "<u4"))
    if minor >= 4 and len(header) >= 255 and at(247, "<u8"):
        count = int(at(247, "<u8"))
    data = int(at(96, "<u4"))
    if data + count * record > size:
        raise _fail(path, "truncated LAS point data")
    scale = tuple(float(at(131 + 8 * k, "<f8")) for k in range(3))
    offset = tuple(float(at(155 + 8 * k, "<f8")) for k in range(3))
    if not all(np.isfinite(scale + offset)) or 0 in scale:
        raise _fail(path, "invalid LAS scale or offset")
    class_at = 15 if fmt <= 5 else 16
    # The withheld flag: bit 7 of the classification byte (formats 0-5), bit 2 of the flags byte
    # before the class (6-10); byte 15 either way ("f", the class's own byte "c" in formats 0-5).
    dtype = np.dtype({"names": ["x", "y", "z", "f", "c"], "formats": ["<i4", "<i4", "<i4", "u1", "u1"],
                      "offsets": [0, 4, 8, 15, class_at], "itemsize": record})
    records = np.memmap(path, dtype, "r", data, (count,))
    return MappedPoints(count=count, _labels=records["c"], _instances=None, _x=records["x"], _y=records["y"],
                        _z=records["z"], _scale=scale, _offset=offset, _label_mask=0x1F if fmt <= 5 else 0xFF,
                        _flags=records["f"], _withheld_bit=0x80 if fmt <= 5 else 0x04,
                        _noise=tuple(noise_labels))
