"""Helpers for the test scripts that run inside Blender (the runner puts this folder on sys.path)."""

from pathlib import Path

import bpy
import numpy as np

from inputs import height, labeled_points

REPO = Path(__file__).resolve().parents[2]
EXAMPLE_MESH = REPO / "examples" / "data" / "city_mesh.ply"
EXAMPLE_POINTS = REPO / "examples" / "data" / "city_points.ply"


def empty_scene():
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)


def labeled_grid(cells=20, points=4000, offset=(0.0, 0.0, 0.0)):
    """inputs.grid as Blender makes it: a quad grid mesh and a cloud object with label and instance."""
    bpy.ops.mesh.primitive_grid_add(x_subdivisions=cells, y_subdivisions=cells, size=10)
    mesh_obj = bpy.context.active_object
    mesh_obj.name = "grid"
    co = np.empty(len(mesh_obj.data.vertices) * 3, np.float32)
    mesh_obj.data.vertices.foreach_get("co", co)
    co = co.reshape(-1, 3)
    co[:, 2] = height(co[:, 0], co[:, 1])
    mesh_obj.data.vertices.foreach_set("co", co.ravel())
    mesh_obj.data.update()  # so that the evaluated mesh (modifiers applied) sees the new positions
    mesh_obj.location = offset

    xyz, labels, instances = labeled_points(points)
    mesh = bpy.data.meshes.new("cloud")
    mesh.vertices.add(points)
    mesh.vertices.foreach_set("co", xyz.astype(np.float32).ravel())
    mesh.attributes.new("label", 'INT', 'POINT').data.foreach_set("value", labels)
    mesh.attributes.new("instance", 'INT', 'POINT').data.foreach_set("value", instances)
    cloud = bpy.data.objects.new("cloud", mesh)
    cloud.location = offset
    bpy.context.scene.collection.objects.link(cloud)
    return mesh_obj, cloud


def import_example():
    """The bundled city example through the add-on's importers: (mesh object, cloud object)."""
    bpy.ops.semcollapse.import_mesh(filepath=str(EXAMPLE_MESH))
    mesh_obj = bpy.context.active_object
    bpy.ops.semcollapse.import_points(filepath=str(EXAMPLE_POINTS))
    return mesh_obj, bpy.context.active_object


def world(obj):
    """World-space vertices in double, computed independently of the add-on."""
    co = np.empty(len(obj.data.vertices) * 3, np.float32)
    obj.data.vertices.foreach_get("co", co)
    m = np.array(obj.matrix_world, dtype=np.float64)
    return co.reshape(-1, 3) @ m[:3, :3].T + m[:3, 3]


def true_world(obj):
    """World-space vertices plus the object's semcollapse_offset: the coordinates of the files."""
    return world(obj) + np.array(obj.get("semcollapse_offset", (0.0, 0.0, 0.0)))


def loop_triangles(mesh):
    mesh.calc_loop_triangles()
    tris = np.empty(len(mesh.loop_triangles) * 3, np.int32)
    mesh.loop_triangles.foreach_get("vertices", tris)
    return tris.reshape(-1, 3)


def attribute(mesh, name):
    data = mesh.attributes[name].data
    values = np.empty(len(data), np.int32)
    data.foreach_get("value", values)
    return values


def snapshot():
    """Everything a simplification may change: compare before and after a cancel."""
    bpy.context.view_layer.update()  # matrix_world of objects moved by a script
    return {
        "objects": {o.name: (o.type, o.hide_get(), o.hide_render, o.select_get(), tuple(map(tuple, o.matrix_world)))
                    for o in bpy.context.scene.objects},
        "active": getattr(bpy.context.view_layer.objects.active, "name", None),
        "meshes": sorted(m.name for m in bpy.data.meshes),
        "materials": sorted(m.name for m in bpy.data.materials),
    }


class Reports:
    """Collects operator-style reports: pass as report to write_back.finish."""

    def __init__(self):
        self.lines = []

    def __call__(self, kind, message):
        self.lines.append((set(kind).pop(), message))


def expect_error(fragment):
    """Simplify fails with a report containing fragment (not a traceback) and changes nothing."""
    before = snapshot()
    try:
        bpy.ops.semcollapse.simplify()
    except RuntimeError as error:
        assert fragment in str(error) and "Traceback" not in str(error), (fragment, str(error))
    else:
        raise AssertionError("no error for: " + fragment)
    assert snapshot() == before, fragment
