"""Writes the fuzz targets' seed corpus (corpus/ply, las, laz, obj, off, stl, gltf): small valid files
covering the readers' paths. The LAZ seeds (the LAS seeds' points, compressed by lazrs, in
chunks of 2 points or of 1 and 3) need lazrs: run .venv/bin/python fuzz/make_corpus.py.
Without it the others are written."""
import base64
import io
import json
import struct
from pathlib import Path

HERE = Path(__file__).resolve().parent
TRIANGLES = [(0, 1, 2), (0, 2, 3)]
VERTICES = [(0, 0, 0), (1, 0, 0), (1, 1, 0.5), (0, 1, 0)]


def ply(fmt, header, body):
    return f"ply\nformat {fmt} 1.0\ncomment seed\n{header}end_header\n".encode() + body


def mesh(fmt, scalar, endian):
    header = (f"element vertex 4\nproperty {scalar} x\nproperty {scalar} y\nproperty {scalar} z\n"
              "element face 2\nproperty list uchar int vertex_indices\nproperty int label\nproperty int instance\n")
    if fmt == "ascii":
        body = "".join(f"{x} {y} {z}\n" for x, y, z in VERTICES)
        body += "".join(f"3 {a} {b} {c} {f + 1} {f}\n" for f, (a, b, c) in enumerate(TRIANGLES))
        return ply(fmt, header, body.encode())
    code = "f" if scalar == "float" else "d"
    body = b"".join(struct.pack(endian + 3 * code, *v) for v in VERTICES)
    body += b"".join(struct.pack(endian + "B3iii", 3, *t, f + 1, f) for f, t in enumerate(TRIANGLES))
    return ply(fmt, header, body)


def points(fmt):
    header = ("element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
              "property uchar label\nproperty short instance\n")
    if fmt == "ascii":
        return ply(fmt, header, "".join(f"{x} {y} {z} {i % 2} {i}\n" for i, (x, y, z) in enumerate(VERTICES)).encode())
    return ply(fmt, header, b"".join(struct.pack(">fffBh", *v, i % 2, i) for i, v in enumerate(VERTICES)))


def las(minor, fmt):
    lengths = [20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67]
    size = 375 if minor >= 4 else 227
    header = bytearray(size)
    header[0:4] = b"LASF"
    header[24:26] = bytes([1, minor])
    struct.pack_into("<HIIBHI", header, 94, size, size, 0, fmt, lengths[fmt], len(VERTICES))
    struct.pack_into("<6d", header, 131, 0.01, 0.01, 0.01, 1000.0, 2000.0, 0.0)
    if minor >= 4:
        struct.pack_into("<Q", header, 247, len(VERTICES))
    records = b""
    for i, v in enumerate(VERTICES):
        record = bytearray(lengths[fmt])
        struct.pack_into("<3i", record, 0, *(int(c * 100) for c in v))
        record[15 if fmt <= 5 else 16] = 2 + i % 2
        records += bytes(record)
    return bytes(header) + records


def laz(minor, fmt, chunks):
    """las(minor, fmt) compressed: `chunks` points a chunk, or a list of chunk sizes (variable, as COPC has)."""
    import lazrs
    data = las(minor, fmt)
    size = 375 if minor >= 4 else 227
    header, records = bytearray(data[:size]), data[size:]
    variable = isinstance(chunks, list)
    vlr = lazrs.LazVlr.new_for_compression(fmt, 0, variable)
    payload = bytearray(vlr.record_data())
    if not variable:
        struct.pack_into("<I", payload, 12, chunks)  # the LASzip record's chunk size
        vlr = lazrs.LazVlr(bytes(payload))
    header[104] |= 0x80  # compressed
    struct.pack_into("<I", header, 96, size + 54 + len(payload))  # point data offset
    struct.pack_into("<I", header, 100, 1)  # one VLR: LASzip's
    out = io.BytesIO()
    out.write(bytes(header) + struct.pack("<H16sHH32s", 0, b"laszip encoded", 22204, len(payload), b"") + payload)
    compressor = lazrs.LasZipCompressor(out, vlr)
    length = len(records) // len(VERTICES)
    sizes = chunks if variable else [len(VERTICES)]
    start = 0
    for i, count in enumerate(sizes):
        if i:
            compressor.finish_current_chunk()
        compressor.compress_many(records[start * length:(start + count) * length])
        start += count
    compressor.done()
    return out.getvalue()


def mesh_seeds():
    """Seeds of the mesh readers beside PLY (corpus/obj, off, stl, gltf)."""
    v = "".join(f"v {x} {y} {z}\n" for x, y, z in VERTICES)
    obj = ("mtllib city.mtl\n" + v + "vt 0 0\nvn 0 0 1\no roof\nusemtl building\nf 1/1/1 2/1/1 3/1/1\n"
           "o lawn\ng a b\nusemtl ground\nf -4//1 -2//1 -1//1\ns off\nf 1 2 3 4\n")
    off = "OFF\n# seed\n4 2 0\n" + "".join(f"{x} {y} {z}\n" for x, y, z in VERTICES) + "3 0 1 2\n4 0 1 2 3\n"
    coff = "COFF 4 1 0\n" + "".join(f"{x} {y} {z} 255 0 0 255\n" for x, y, z in VERTICES) + "3 0 2 3 0 0 255\n"
    corners = [[VERTICES[i] for i in t] for t in TRIANGLES]
    ascii_stl = "solid seed\n" + "".join(
        "facet normal 0 0 1\nouter loop\n" + "".join(f"vertex {x} {y} {z}\n" for x, y, z in c) + "endloop\nendfacet\n"
        for c in corners) + "endsolid seed\n"
    binary_stl = b"solid binary".ljust(80) + struct.pack("<I", len(corners)) + b"".join(
        struct.pack("<12fH", 0, 0, 1, *[value for p in c for value in p], 0) for c in corners)
    return {"obj/city.obj": obj.encode(), "off/quad.off": off.encode(), "off/coloured.off": coff.encode(),
            "stl/ascii.stl": ascii_stl.encode(), "stl/binary.stl": binary_stl,
            "gltf/features.glb": glb(), "gltf/nodes.gltf": gltf_text()}


def gltf_body():
    """A glTF document of the seed quad (one primitive, feature ids, a property table) and its buffer."""
    def view(data, start):
        return {"buffer": 0, "byteOffset": start, "byteLength": len(data)}
    parts = [b"".join(struct.pack("<3f", *p) for p in VERTICES), struct.pack("<6H", *[i for t in TRIANGLES for i in t]),
             struct.pack("<4f", 0, 0, 1, 1), struct.pack("<2i", 6, 2), b"buildingground", struct.pack("<3I", 0, 8, 14),
             struct.pack("<2i", 0, -1)]
    buffer, views = b"", []
    for data in parts:
        buffer += b"\0" * (-len(buffer) % 8)
        views.append(view(data, len(buffer)))
        buffer += data
    document = {
        "asset": {"version": "2.0"}, "extensionsUsed": ["EXT_mesh_features", "EXT_structural_metadata"],
        "extensions": {"EXT_structural_metadata": {
            "schema": {"id": "seed", "classes": {"feature": {"properties": {
                "class_code": {"type": "SCALAR", "componentType": "INT32"}, "class_name": {"type": "STRING"},
                "instance": {"type": "SCALAR", "componentType": "INT32", "noData": -1}}}}},
            "propertyTables": [{"class": "feature", "count": 2, "properties": {
                "class_code": {"values": 3}, "class_name": {"values": 4, "stringOffsets": 5},
                "instance": {"values": 6}}}]}},
        "scene": 0, "scenes": [{"nodes": [0], "extras": {"georeference": {"origin": [651234, 6617114, 35]}}}],
        "nodes": [{"mesh": 0, "translation": [1, 2, 3]}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "_FEATURE_ID_0": 2}, "indices": 1, "material": 0,
                                    "extensions": {"EXT_mesh_features": {"featureIds": [
                                        {"featureCount": 2, "attribute": 0, "propertyTable": 0}]}}}]}],
        "materials": [{"name": "building"}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
                      {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"},
                      {"bufferView": 2, "componentType": 5126, "count": 4, "type": "SCALAR"}],
        "bufferViews": views, "buffers": [{"byteLength": len(buffer)}]}
    return document, buffer


def glb():
    document, buffer = gltf_body()
    text = json.dumps(document).encode()
    text += b" " * (-len(text) % 4)
    buffer += b"\0" * (-len(buffer) % 4)
    chunks = struct.pack("<I4s", len(text), b"JSON") + text + struct.pack("<I4s", len(buffer), b"BIN\0") + buffer
    return b"glTF" + struct.pack("<II", 2, 12 + len(chunks)) + chunks


def gltf_text():
    document, buffer = gltf_body()
    document["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(buffer).decode()
    document["nodes"] = [{"children": [1], "matrix": [2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 1, 1, 1]},
                         {"mesh": 0, "rotation": [0, 0.7071068, 0, 0.7071068], "scale": [1, 2, 1]}]
    document["scenes"][0]["nodes"] = [0]
    return json.dumps(document).encode()


if __name__ == "__main__":
    seeds = {
        "ply/mesh_ascii.ply": mesh("ascii", "float", ""),
        "ply/mesh_le_double.ply": mesh("binary_little_endian", "double", "<"),
        "ply/mesh_be_float.ply": mesh("binary_big_endian", "float", ">"),
        "ply/points_ascii.ply": points("ascii"),
        "ply/points_be.ply": points("binary_big_endian"),
        "las/las12_format0.las": las(2, 0),
        "las/las12_format3.las": las(2, 3),
        "las/las14_format6.las": las(4, 6),
    }
    seeds.update(mesh_seeds())
    try:
        seeds.update({
            "laz/las12_format3.laz": laz(2, 3, 2),
            "laz/las14_format6.laz": laz(4, 6, 2),
            "laz/las14_format8_variable.laz": laz(4, 8, [1, 3]),
        })
    except ImportError:
        print("make_corpus: no lazrs here, LAZ seeds left as they are")
    for name, data in seeds.items():
        (HERE / "corpus" / name).parent.mkdir(exist_ok=True)
        (HERE / "corpus" / name).write_bytes(data)
