"""numpy arrays <-> Blender meshes: true coordinates, triangles, attributes and class materials.

Blender stores coordinates in single precision, which at georeferenced positions (x ~ 650000)
is worse than a metre, and draws them worse still. Objects made here therefore sit in a scene
frame whose origin, for such coordinates, is a whole-unit offset kept as the custom property
semcollapse_offset (on the scene and on each object), and hold small local coordinates around a
whole-unit location. True coordinates (what files hold) add the three in double precision.
"""

import bpy
import numpy as np

LABEL_ATTRIBUTE = "semantic_label"
INSTANCE_ATTRIBUTE = "instance_id"
# A label's confidence, named as the PLY face properties: the share of the face's points that
# carry its label and their number. Blender's mesh validation turns NaN into 0, so a face without
# points has support 0 here (its point_count 0 tells it apart); the PLY export writes NaN again.
SHARE_ATTRIBUTE = "label_share"
POINT_COUNT_ATTRIBUTE = "point_count"
CLASS_COLOR_ATTRIBUTE = "class_color"
OFFSET_PROPERTY = "semcollapse_offset"
LARGE = 1e4
"""Coordinates beyond this get an offset: single precision then spaces values a millimetre apart."""


def offset(obj):
    """The true position of an object's scene origin (zero for objects without the property)."""
    return np.array(obj.get(OFFSET_PROPERTY, (0.0, 0.0, 0.0)), np.float64)


def import_offset(scene, vertices):
    """The offset for new data in scene: the scene's, else (for large coordinates) their rounded
    centre, which then becomes the scene's so that every later import lines up."""
    if OFFSET_PROPERTY in scene:
        return np.array(scene[OFFSET_PROPERTY], np.float64)
    if not len(vertices) or np.abs(vertices).max() < LARGE:
        return np.zeros(3)
    origin = np.round((vertices.min(axis=0) + vertices.max(axis=0)) / 2)
    scene[OFFSET_PROPERTY] = origin.tolist()
    return origin


def world_vertices(obj, mesh=None):
    """(N, 3) float64 true vertex positions of a mesh object (of mesh, e.g. its evaluated mesh)."""
    mesh = mesh or obj.data
    co = np.empty(len(mesh.vertices) * 3, np.float32)
    mesh.vertices.foreach_get("co", co)
    matrix = np.array(obj.matrix_world, dtype=np.float64)
    return co.reshape(-1, 3) @ matrix[:3, :3].T + matrix[:3, 3] + offset(obj)


def triangles(mesh):
    """(T, 3) int32 triangles of the mesh (quads and n-gons split) and (T,) the polygon of each."""
    mesh.calc_loop_triangles()
    tris = np.empty(len(mesh.loop_triangles) * 3, np.int32)
    mesh.loop_triangles.foreach_get("vertices", tris)
    polygons = np.empty(len(mesh.loop_triangles), np.int32)
    mesh.loop_triangles.foreach_get("polygon_index", polygons)
    return tris.reshape(-1, 3), polygons


def int_values(mesh, name):
    """An INT or FLOAT attribute as int32 (floats rounded to the nearest integer)."""
    attribute = mesh.attributes[name]
    values = np.empty(len(attribute.data), np.int32 if attribute.data_type == 'INT' else np.float32)
    attribute.data.foreach_get("value", values)
    values = np.rint(values)
    bad = np.count_nonzero(~(np.abs(values) <= np.iinfo(np.int32).max))  # NaN too: astype would make it INT_MIN
    if bad:
        raise ValueError(f"attribute '{name}' has {bad} value{'s' if bad > 1 else ''} that "
                         f"{'are' if bad > 1 else 'is'} no integer label (NaN, infinite or beyond 32 bits)")
    return values.astype(np.int32)


def float_values(mesh, name):
    """A FLOAT attribute as float32."""
    attribute = mesh.attributes[name]
    values = np.empty(len(attribute.data), np.float32)
    attribute.data.foreach_get("value", values)
    return values


def set_int_attribute(mesh, name, domain, values):
    mesh.attributes.new(name, 'INT', domain).data.foreach_set("value", np.asarray(values, np.int32))


def new_object(collection, name, vertices, faces=None, origin=None):
    """A new mesh object with true vertex positions (float64) and optional triangles, linked to
    collection, in the scene frame whose true position is origin (default: zero; see import_offset)."""
    origin = np.zeros(3) if origin is None else origin
    vertices = vertices - origin
    location = np.round((vertices.min(axis=0) + vertices.max(axis=0)) / 2) if len(vertices) else np.zeros(3)
    mesh = bpy.data.meshes.new(name)
    mesh.from_pydata((vertices - location).tolist(), [], [] if faces is None else faces.tolist())
    obj = bpy.data.objects.new(name, mesh)
    obj.location = location
    if origin.any():
        obj[OFFSET_PROPERTY] = origin.tolist()
    collection.objects.link(obj)
    return obj


def _linear(channel):
    """An sRGB 0-255 channel in Blender's scene-linear colour space."""
    c = channel / 255
    return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4


def class_material(name, rgb):
    """The material named after a class, made with the class colour when missing.

    An existing material of that name is reused untouched, so classes keep one material each
    (and glTF material names stay class names) across runs and user edits.
    """
    material = bpy.data.materials.get(name)
    if material is None:
        material = bpy.data.materials.new(name)
        material.diffuse_color = (*map(_linear, rgb), 1.0)
    return material


def color_points(mesh, labels, classes):
    """The POINT colour attribute class_color: each point in its class colour (the active colours)."""
    present, index = np.unique(labels, return_inverse=True)
    rgb = np.array([[_linear(c) for c in classes.lookup(int(label))[1]] for label in present], np.float32)
    rgba = np.column_stack([rgb[index], np.ones(len(labels), np.float32)])
    attribute = mesh.attributes.new(CLASS_COLOR_ATTRIBUTE, 'FLOAT_COLOR', 'POINT')
    attribute.data.foreach_set("color", rgba.ravel())
    mesh.attributes.active_color = attribute


def label_faces(mesh, labels, instances, classes, support=None, point_counts=None):
    """Face attributes semantic_label (and instance_id, label_share, point_count when given),
    one material per class present and each polygon's material_index. Every array has one value
    per polygon."""
    set_int_attribute(mesh, LABEL_ATTRIBUTE, 'FACE', labels)
    if instances is not None:
        set_int_attribute(mesh, INSTANCE_ATTRIBUTE, 'FACE', instances)
    if support is not None:
        attribute = mesh.attributes.new(SHARE_ATTRIBUTE, 'FLOAT', 'FACE')
        attribute.data.foreach_set("value", np.nan_to_num(np.asarray(support, np.float32), nan=0.0))
    if point_counts is not None:
        set_int_attribute(mesh, POINT_COUNT_ATTRIBUTE, 'FACE', point_counts)
    present, slots = np.unique(labels, return_inverse=True)
    for label in present:
        mesh.materials.append(class_material(*classes.lookup(int(label))))
    mesh.polygons.foreach_set("material_index", slots.astype(np.int32))


def select_only(context, obj):
    for other in context.selected_objects:
        other.select_set(False)
    obj.select_set(True)
    context.view_layer.objects.active = obj
