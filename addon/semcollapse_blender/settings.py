"""The scene's simplification settings (bpy.types.Scene.semcollapse) and the defaults they take
from the add-on's preferences."""

import bpy
from bpy.app.handlers import persistent

from . import preferences
from .attribute_choice import instance_items, label_items
from .class_tables import CLASS_TABLES
from .object_choice import is_cloud, is_surface
from .param_mapping import param_properties


def _settings_class():
    annotations = {
        "mesh_object": bpy.props.PointerProperty(
            type=bpy.types.Object, name="Mesh",
            description="Dense mesh to simplify (empty: the scene's only mesh with faces)",
            poll=lambda self, obj: is_surface(obj)),
        "points_object": bpy.props.PointerProperty(
            type=bpy.types.Object, name="Point cloud",
            description="Vertex-only mesh with a label point attribute (empty: the scene's only one)",
            poll=lambda self, obj: is_cloud(obj)),
        "label_attribute": bpy.props.EnumProperty(
            name="Labels", description="Point attribute holding the semantic labels", items=label_items),
        "instance_attribute": bpy.props.EnumProperty(
            name="Instances", description="Point attribute holding instance ids (optional)", items=instance_items),
        "target_edges": bpy.props.IntProperty(
            name="Edges", description="Stop at this many edges (0: off)", default=0, min=0),
        "target_ratio": bpy.props.FloatProperty(
            name="Ratio", description="Stop when this share of the faces is left (0: off)",
            default=0.1, min=0, max=1, precision=3),
        "max_cost": bpy.props.FloatProperty(
            name="Max cost", description="Stop before a collapse costs more than this (0: off)", default=0, min=0),
        "classes": bpy.props.EnumProperty(
            name="Classes", description="Names and colours of the labels", items=CLASS_TABLES, default="asprs"),
        "classes_file": bpy.props.StringProperty(
            name="Class file", description="JSON class table", subtype='FILE_PATH'),
        "apply_modifiers": bpy.props.BoolProperty(
            name="Apply modifiers", default=True,
            description="Simplify the mesh as its modifiers make it (off: its own vertices and faces)"),
        "keep_previous": bpy.props.BoolProperty(
            name="Keep previous results", default=False,
            description="Keep earlier results of this mesh (off: the new result replaces them)"),
        **param_properties(),
    }
    return type("SemanticSettings", (bpy.types.PropertyGroup,), {"__annotations__": annotations})


SemanticSettings = _settings_class()
CLASSES = (SemanticSettings,)


@persistent
def apply_defaults(*_):
    """Gives every scene the preferences' defaults for the settings it has never had set."""
    prefs = preferences.get(bpy.context)
    if prefs is None:
        return
    for scene in bpy.data.scenes:
        config = scene.semcollapse
        for name in preferences.DEFAULTS:
            if not config.is_property_set(name):
                setattr(config, name, getattr(prefs, name))


def register_defaults():
    bpy.app.handlers.load_post.append(apply_defaults)
    try:
        apply_defaults()
    except AttributeError:  # bpy.data is restricted while Blender starts: load_post will come
        pass


def unregister_defaults():
    bpy.app.handlers.load_post.remove(apply_defaults)
