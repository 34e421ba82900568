"""Small input files for the add-on tests, written without the library, and a GLB reader."""

import json
import struct
from pathlib import Path

import numpy as np


def height(x, y):
    """The bumpy ground of the test scenes, over [-5, 5] x [-5, 5]."""
    return 0.3 * np.sin(x) * np.cos(0.7 * y)


def labeled_points(count=4000):
    """(count, 3) points on the ground; labels 6 (building) east of a wavy line, 2 (ground) west of
    it; instance 1 for the building, 0 elsewhere."""
    xy = np.random.default_rng(7).uniform(-5, 5, (count, 2))
    labels = np.where(xy[:, 0] > 0.8 * np.sin(xy[:, 1]), 6, 2).astype(np.int32)
    return np.column_stack([xy, height(xy[:, 0], xy[:, 1])]), labels, (labels == 6).astype(np.int32)


def grid(cells=20, points=4000, offset=(0.0, 0.0, 0.0)):
    """A triangulated cells x cells grid of the ground and labeled_points(points), moved by offset."""
    u = np.linspace(-5, 5, cells + 1)
    x, y = (c.ravel() for c in np.meshgrid(u, u))
    i, j = np.meshgrid(np.arange(cells), np.arange(cells))
    a = (j * (cells + 1) + i).ravel()
    faces = np.concatenate([np.column_stack([a, a + 1, a + cells + 2]),
                            np.column_stack([a, a + cells + 2, a + cells + 1])])
    xyz, labels, instances = labeled_points(points)
    return np.column_stack([x, y, height(x, y)]) + offset, faces, xyz + offset, labels, instances


def write_ply_mesh(path, vertices, faces):
    header = (f"ply\nformat ascii 1.0\nelement vertex {len(vertices)}\nproperty double x\nproperty double y\n"
              f"property double z\nelement face {len(faces)}\nproperty list uchar int vertex_indices\nend_header\n")
    rows = [" ".join(map(repr, v)) for v in vertices.tolist()] + [f"3 {a} {b} {c}" for a, b, c in faces.tolist()]
    path.write_text(header + "\n".join(rows) + "\n")


def write_ply_points(path, points, labels, instances):
    header = (f"ply\nformat ascii 1.0\nelement vertex {len(points)}\nproperty double x\nproperty double y\n"
              "property double z\nproperty int label\nproperty int instance\nend_header\n")
    rows = [f"{x!r} {y!r} {z!r} {l} {i}" for (x, y, z), l, i in zip(points.tolist(), labels, instances)]
    path.write_text(header + "\n".join(rows) + "\n")


def write_las(path, points, classification, scale=0.001):
    """LAS 1.2, point format 0 (classification in the low 5 bits of byte 15)."""
    offset = np.floor(points.min(axis=0))
    xyz = np.rint((points - offset) / scale).astype(np.int32)
    low, high = points.min(axis=0), points.max(axis=0)
    header = struct.pack(
        "<4sHHIHH8sBB32s32sHHHIIBHI5I12d", b"LASF", 0, 0, 0, 0, 0, b"\0" * 8, 1, 2, b"semcollapse test",
        b"conftest.py", 1, 2024, 227, 227, 0, 0, 20, len(points), len(points), 0, 0, 0, 0,
        scale, scale, scale, *offset, high[0], low[0], high[1], low[1], high[2], low[2])
    records = b"".join(struct.pack("<iiiHBBbBH", *p, 0, 0x09, c & 0x1F, 0, 0, 0)
                       for p, c in zip(xyz.tolist(), classification.tolist()))
    path.write_bytes(header + records)


def read_glb(path):
    """(JSON chunk, accessor index -> numpy array) of a binary glTF file."""
    data = Path(path).read_bytes()
    magic, version, length = struct.unpack_from("<4sII", data)
    assert magic == b"glTF" and version == 2 and length == len(data)
    json_length, json_type = struct.unpack_from("<I4s", data, 12)
    bin_length, bin_type = struct.unpack_from("<I4s", data, 20 + json_length)
    assert (json_type, bin_type) == (b"JSON", b"BIN\0")
    gltf = json.loads(data[20:20 + json_length])
    binary = data[28 + json_length:28 + json_length + bin_length]
    types = {5126: np.float32, 5125: np.uint32, 5123: np.uint16, 5121: np.uint8}
    sizes = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}

    def accessor(index):
        a = gltf["accessors"][index]
        view = gltf["bufferViews"][a["bufferView"]]
        dtype = types[a["componentType"]]
        values = np.frombuffer(binary, dtype, a["count"] * sizes[a["type"]],
                               view.get("byteOffset", 0) + a.get("byteOffset", 0))
        return values.reshape(a["count"], -1)

    return gltf, accessor
