"""File > Export > glTF with default settings keeps the classes and the confidence: the add-on's
export hook writes EXT_mesh_features and EXT_structural_metadata (a property table, and property
attributes for each face's label share and point count), and the Khronos validator finds nothing
wrong. On every Blender of the suite (Debian's 3.4 and the bpy releases)."""

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "gltf"))
from gltf_files import accessor, georeference, khronos_validate, read_glb, read_semantic_glb  # noqa: E402

GEO = (650000.0, 6860000.0, 100.0)

# Ends each script once its export is written and checked: bpy 4.2.23 crashes (SIGSEGV) at
# interpreter exit after any glTF export, with or without this add-on.
_EXIT = """
        import os
        sys.stdout.flush()
        os._exit(0)
"""


def true_faces(glb, name):
    """The corners of mesh `name` in the source coordinates (node translation, y-up to z-up and the
    georeference origin undone), and its decoded features."""
    read = read_semantic_glb(glb, alignment=4, mesh_name=name)  # Blender pads to 4 bytes (docs/blender.md)
    document = read.document
    mesh = [m["name"] for m in document["meshes"]].index(name)
    node = next(n for n in document["nodes"] if n.get("mesh") == mesh)
    assert set(node) <= {"mesh", "name", "translation"}  # no rotation or scale to undo
    corners = read.corners.astype(np.float64) + node.get("translation", [0, 0, 0])
    origin = np.array(georeference(document)["origin"])
    return np.stack([corners[..., 0], -corners[..., 2], corners[..., 1]], axis=-1) + origin, read


def same_faces(corners, expected, tolerance):
    """Orders matching corners (F, 3, 3) and expected faces; asserts they coincide."""
    key = lambda c: np.lexsort(np.round(c, 2).reshape(len(c), -1).T)  # noqa: E731
    got, want = key(corners), key(expected)
    assert len(corners) == len(expected)
    assert np.abs(corners[got] - expected[want]).max() < tolerance
    return got, want


def test_simplify_result_exports_its_classes(blender, tmp_path):
    glb, saved = tmp_path / "structured.glb", tmp_path / "expected.npz"
    blender.script(f"""
        import numpy as np
        from bpy_scene import attribute, empty_scene, labeled_grid, loop_triangles, true_world
        empty_scene()
        labeled_grid(cells=12, points=2000, offset={GEO})
        bpy.context.scene.semcollapse.target_ratio = 0.3
        assert bpy.ops.semcollapse.simplify() == {{'FINISHED'}}
        result = bpy.context.active_object
        bpy.context.scene["semcollapse_crs"] = "EPSG:2154"
        assert bpy.ops.export_scene.gltf(filepath={str(glb)!r}, export_format='GLB') == {{'FINISHED'}}
        mesh = result.data
        polygon = np.empty(len(mesh.loop_triangles), np.int32)
        mesh.loop_triangles.foreach_get("polygon_index", polygon)
        scene_io = addon("scene_io")
        np.savez({str(saved)!r}, corners=true_world(result)[loop_triangles(mesh)],
                 labels=attribute(mesh, "semantic_label")[polygon], instances=attribute(mesh, "instance_id")[polygon],
                 shares=scene_io.float_values(mesh, "label_share")[polygon],
                 counts=scene_io.int_values(mesh, "point_count")[polygon])
    """ + _EXIT)
    khronos_validate(glb)
    corners, read = true_faces(glb, "grid structured")
    expected = np.load(saved)
    got, want = same_faces(corners, expected["corners"], 1e-3)
    assert np.array_equal(read.codes[got], expected["labels"][want])
    assert np.array_equal(read.instances[got], expected["instances"][want])
    assert expected["counts"].max() > 0
    assert np.array_equal(read.point_counts[got], expected["counts"][want])
    shares = np.where(expected["counts"] == 0, np.nan, expected["shares"])  # no points: noData in the file
    assert np.array_equal(read.label_share[got], shares[want], equal_nan=True)
    names = {2: "ground", 6: "building"}
    assert [read.names[i] for i in got] == [names[c] for c in expected["labels"][want]]
    assert read.materials == read.names  # one material per class, named after it
    document = read.document
    assert georeference(document)["crs"] == "EPSG:2154"
    assert all(np.abs(n.get("translation", [0])).max() < 10 for n in document["nodes"])  # recentred
    assert "extensionsRequired" not in document


@pytest.mark.parametrize("confidence", [False, True], ids=["classes", "classes and confidence"])
def test_imported_mesh_keeps_its_true_position(blender, tmp_path, sc, confidence):
    """A labeled PLY through the add-on's importer (recentred, semcollapse_offset) and out as glTF; its
    label shares and point counts, when it has them, too: a face without points (NaN in the PLY,
    0 in Blender) has the noData -1 in the glb."""
    u = np.linspace(-4, 4, 9)
    x, y = (c.ravel() for c in np.meshgrid(u, u))
    vertices = np.column_stack([x, y, 0.2 * np.sin(x)]) + GEO + [0.37, 0.61, 0.05]
    a = (np.arange(8)[None, :] + 9 * np.arange(8)[:, None]).ravel()
    faces = np.concatenate([np.column_stack([a, a + 1, a + 10]), np.column_stack([a, a + 10, a + 9])])
    labels = np.where(vertices[faces].mean(axis=1)[:, 0] > GEO[0], 6, 2).astype(np.int32)
    instances = np.where(labels == 6, 4, 0).astype(np.int32)
    counts = (np.arange(len(faces)) % 7).astype(np.int32)  # every seventh face without points
    shares = np.where(counts == 0, np.nan, np.linspace(0.25, 1, len(faces))).astype(np.float32)
    ply, glb = tmp_path / "labeled.ply", tmp_path / "labeled.glb"
    sc.write_mesh(ply, vertices, faces, labels, instances, double_precision=True,
                  **(dict(face_label_share=shares, face_point_counts=counts) if confidence else {}))
    blender.script(f"""
        from bpy_scene import empty_scene
        empty_scene()
        bpy.ops.semcollapse.import_mesh(filepath={str(ply)!r})
        assert "semcollapse_offset" in bpy.context.scene
        assert bpy.ops.export_scene.gltf(filepath={str(glb)!r}, export_format='GLB') == {{'FINISHED'}}
    """ + _EXIT)
    khronos_validate(glb)
    corners, read = true_faces(glb, "labeled")
    got, want = same_faces(corners, vertices[faces], 1e-4)  # float32 near the local origin
    assert np.array_equal(read.codes[got], labels[want])
    assert np.array_equal(read.instances[got], instances[want])
    assert "crs" not in georeference(read.document)
    if not confidence:
        assert read.label_share is None and read.point_counts is None  # no property attribute
        return
    assert np.array_equal(read.point_counts[got], counts[want])
    assert np.array_equal(read.label_share[got], shares[want], equal_nan=True)
    document, binary = read_glb(glb, alignment=4)
    shares_stored = np.concatenate([accessor(document, binary, p["attributes"]["_LABEL_SHARE"])
                                    for m in document["meshes"] if m["name"] == "labeled" for p in m["primitives"]])
    assert np.count_nonzero(shares_stored == -1) == 3 * np.count_nonzero(counts == 0)  # the noData itself


def test_meshes_without_classes_export_unchanged(blender, tmp_path):
    glb = tmp_path / "plain.glb"
    blender.script(f"""
        from bpy_scene import empty_scene
        empty_scene()
        bpy.ops.mesh.primitive_monkey_add()
        assert bpy.ops.export_scene.gltf(filepath={str(glb)!r}, export_format='GLB') == {{'FINISHED'}}
    """ + _EXIT)
    khronos_validate(glb)
    document, _ = read_glb(glb, alignment=4)
    assert "extensionsUsed" not in document
    assert "indices" in document["meshes"][0]["primitives"][0]
