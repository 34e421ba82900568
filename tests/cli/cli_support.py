"""Helpers of the command-line tests: checking an error report, writing small
input files, reading the PLY files the tool writes."""
import struct
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
EXAMPLE_MESH = REPO / "examples" / "data" / "city_mesh.ply"
EXAMPLE_POINTS = REPO / "examples" / "data" / "city_points.ply"


def assert_error(result, code, *fragments):
    """The run failed with `code` and said so in one `semcollapse: error:` line,
    the last one on stderr (progress lines may precede it), naming `fragments`."""
    assert result.returncode == code, f"exit {result.returncode}, stderr:\n{result.stderr}"
    lines = result.stderr.splitlines()
    errors = [line for line in lines if line.startswith("semcollapse:")]
    assert len(errors) == 1 and lines[-1] == errors[0], result.stderr
    assert errors[0].startswith("semcollapse: error: "), errors[0]
    for fragment in fragments:
        assert fragment.lower() in errors[0].lower(), errors[0]
    return errors[0]


def write_ply(path, vertices, faces=None, vertex_properties=None):
    """Binary little-endian PLY. `vertices`: N x 3 doubles (NaN allowed);
    `vertex_properties`: {name: int array} written as `int` after x, y, z;
    `faces`: M x K array of vertex indices."""
    vertices = np.asarray(vertices, float).reshape(-1, 3)
    extra = vertex_properties or {}
    vertex = np.empty(len(vertices), [("x", "<f8"), ("y", "<f8"), ("z", "<f8")] + [(n, "<i4") for n in extra])
    vertex["x"], vertex["y"], vertex["z"] = vertices.T
    for name, values in extra.items():
        vertex[name] = values
    header = ["ply", "format binary_little_endian 1.0", f"element vertex {len(vertex)}",
              "property double x", "property double y", "property double z"]
    header += [f"property int {name}" for name in extra]
    if faces is not None:
        faces = np.asarray(faces, np.int32)
        header += [f"element face {len(faces)}", "property list uchar int vertex_indices"]
    with open(path, "wb") as f:
        f.write(("\n".join(header + ["end_header"]) + "\n").encode())
        vertex.tofile(f)
        if faces is not None:
            record = np.empty(len(faces), [("n", "u1"), ("v", "<i4", faces.shape[1])])
            record["n"], record["v"] = faces.shape[1], faces
            record.tofile(f)
    return path


def read_ply(path):
    """{element: structured array} of a binary little-endian PLY whose lists all
    have the length of their first entry (true of triangle meshes)."""
    data = Path(path).read_bytes()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode("ascii").splitlines()
    assert header[1] == "format binary_little_endian 1.0", header[1]
    types = {"char": "i1", "uchar": "u1", "short": "<i2", "ushort": "<u2", "int": "<i4", "uint": "<u4",
             "float": "<f4", "double": "<f8", "int8": "i1", "uint8": "u1", "int16": "<i2", "uint16": "<u2",
             "int32": "<i4", "uint32": "<u4", "float32": "<f4", "float64": "<f8"}
    elements = []  # [name, count, [(property, dtype or (count dtype, item dtype))]]
    for line in header:
        words = line.split()
        if words[0] == "element":
            elements.append([words[1], int(words[2]), []])
        elif words[0] == "property" and words[1] == "list":
            elements[-1][2].append((words[4], (types[words[2]], types[words[3]])))
        elif words[0] == "property":
            elements[-1][2].append((words[2], types[words[1]]))
    result, offset = {}, end
    for name, count, properties in elements:
        fields = []
        for prop, kind in properties:
            if isinstance(kind, tuple):  # list: its length is read from the first record
                length = np.frombuffer(data, kind[0], 1, offset + sum(np.dtype(t).itemsize for _, t in fields))[0]
                fields += [(prop + "_count", kind[0]), (prop, kind[1], (int(length),))]
            else:
                fields.append((prop, kind))
        dtype = np.dtype(fields)
        result[name] = np.frombuffer(data, dtype, count, offset)
        offset += dtype.itemsize * count
    assert offset == len(data), f"{path}: {len(data) - offset} bytes after the last element"
    return result


def grid_mesh(n=11, size=10.0, origin=(0.0, 0.0, 0.0)):
    """A flat n x n grid of triangles over [0, size]^2: (vertices, faces)."""
    ticks = np.linspace(0, size, n)
    x, y = np.meshgrid(ticks, ticks)
    vertices = np.column_stack([x.ravel(), y.ravel(), np.zeros(n * n)]) + origin
    faces = []
    for j in range(n - 1):
        for i in range(n - 1):
            a, b, c, d = j * n + i, j * n + i + 1, (j + 1) * n + i + 1, (j + 1) * n + i
            faces += [(a, b, c), (a, c, d)]
    return vertices, np.array(faces)


def grid_points(count=2000, size=10.0, origin=(0.0, 0.0, 0.0), seed=1):
    """Points on the grid's plane: label 2 left of x = size / 2, 6 right of it."""
    rng = np.random.default_rng(seed)
    points = np.column_stack([rng.uniform(0, size, (count, 2)), np.zeros(count)]) + origin
    labels = np.where(points[:, 0] - origin[0] < size / 2, 2, 6)
    return points, labels


def las_bytes(points, classes, claimed=None):
    """A LAS 1.2 file, point format 0, holding `points` with `classes`; the header
    claims `claimed` points (default: all of them)."""
    points = np.asarray(points, float)
    scale, offset = 0.001, points.min(axis=0)
    header = b"LASF" + struct.pack("<HH16sBB32s32sHHHIIBHI5I", 0, 0, bytes(16), 1, 2, b"test", b"semcollapse tests",
                                   1, 2024, 227, 227, 0, 0, 20, len(points) if claimed is None else claimed,
                                   len(points), 0, 0, 0, 0)
    header += struct.pack("<3d3d", scale, scale, scale, *offset)
    high, low = points.max(axis=0), points.min(axis=0)
    header += struct.pack("<6d", high[0], low[0], high[1], low[1], high[2], low[2])
    assert len(header) == 227
    records = b"".join(struct.pack("<iiiHBBbBH", *np.round((p - offset) / scale).astype(int), 0, 1, int(c), 0, 0, 0)
                       for p, c in zip(points, classes))
    return header + records
