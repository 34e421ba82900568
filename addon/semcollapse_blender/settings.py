"""The scene's simplification settings (bpy.types.Scene.semcollapse) and their link to sc.Params."""

import math
import zlib

import bpy
import numpy as np
from bpy.app.handlers import persistent

from . import preferences
from .native import sc


def _param_groups():
    """The method's parameters shown in the Advanced panel, from the library's parameter table:
    ((group, ((field of sc.Params, label, description), ...)), ...). The stopping criteria have
    their own properties. Defaults are read from sc.Params()."""
    groups = {}
    for row in sc.Params.table():
        if row.group != "Stopping criteria":
            label = f"{row.symbol} {row.label}" if row.symbol else row.label
            groups.setdefault(row.group, []).append((row.name, label, row.help))
    return tuple((group, tuple(fields)) for group, fields in groups.items())


PARAM_GROUPS = _param_groups()
PARAM_NAMES = tuple(name for _, fields in PARAM_GROUPS for name, _, _ in fields)

CLASS_TABLES = (
    ("asprs", "ASPRS", "ASPRS LAS 1.4 standard classes (2 ground, 6 building, ...)"),
    ("sum", "SUM", "SUM Helsinki semantic urban mesh classes"),
    ("generic", "Generic", "Generated names and colours"),
    ("file", "JSON file", "A JSON list of {\"id\", \"name\", \"color\"}"),
)

_LABEL_NAMES = ("label", "labels", "classification", "class", "semantic", "semantic_label")
_INSTANCE_NAMES = ("instance", "instances", "instance_id", "object", "object_id")


def is_surface(obj):
    """A mesh object with faces: what can be simplified."""
    return obj is not None and obj.type == 'MESH' and len(obj.data.polygons) > 0


def is_cloud(obj):
    """A vertex-only mesh object: how point clouds live in Blender 3.4."""
    me = obj.data if obj is not None and obj.type == 'MESH' else None
    return me is not None and len(me.vertices) > 0 and not me.edges and not me.polygons


def candidates(context, test):
    """The objects test accepts that an empty picker stands for: the active one, else the selected
    ones, else all of the scene's."""
    active = context.view_layer.objects.active
    if test(active):
        return [active]
    return [o for o in context.selected_objects if test(o)] or [o for o in context.scene.objects if test(o)]


def chosen(context, prop, test):
    """The object picked in scene.semcollapse.<prop>, or else the only candidate (None if 0 or several)."""
    obj = getattr(context.scene.semcollapse, prop)
    if obj is not None:
        return obj
    found = candidates(context, test)
    return found[0] if len(found) == 1 else None


def point_attributes(cloud):
    """Names of the cloud's POINT-domain INT/FLOAT attributes (the ones that can hold labels)."""
    return [a.name for a in cloud.data.attributes
            if a.domain == 'POINT' and a.data_type in {'INT', 'FLOAT'} and not a.name.startswith(".")]


# Blender does not keep the strings of dynamic enum items alive: they must outlive the callback.
_item_cache = {}


def _items(key, names):
    """Enum items: the first, the default, numbered 0 so that an unset enum shows it; the others
    numbered by name, so that a choice survives attributes being added or reordered."""
    _item_cache[key] = [
        (n, "None" if n == "NONE" else n, "No instance ids" if n == "NONE" else f"Point attribute '{n}'",
         0 if i == 0 else zlib.crc32(n.encode()) & 0x7FFFFFFF)
        for i, n in enumerate(names)]
    return _item_cache[key]


def _cloud_attributes(settings):
    cloud = chosen(bpy.context, "points_object", is_cloud)
    return point_attributes(cloud) if cloud else []


def _label_items(settings, context):
    names = _cloud_attributes(settings)
    return _items("label", sorted(names, key=lambda n: n.lower() not in _LABEL_NAMES))


def _instance_items(settings, context):
    names = _cloud_attributes(settings)
    # An instance-like attribute comes before None so that it is the default.
    instance_like = [n for n in names if n.lower() in _INSTANCE_NAMES]
    return _items("instance", instance_like + ["NONE"] + [n for n in names if n not in instance_like])


def attributes(context):
    """(label, instance) point attribute names in use; either is None when there is none.

    An enum naming an attribute the cloud no longer has reads as "": its first item (the
    likeliest name) applies then.
    """
    settings = context.scene.semcollapse
    label = settings.label_attribute or next((i[0] for i in _label_items(settings, None)), None)
    instance = settings.instance_attribute or _instance_items(settings, None)[0][0]
    return label, None if instance == "NONE" else instance


def _param_property(label, description, default, choices):
    """The panel's property of one parameter; choices: the values of an enum one (else ())."""
    if choices:
        return bpy.props.EnumProperty(
            name=label, description=description, default=default,
            items=[(v, v.capitalize(), "") for v in choices])
    if isinstance(default, bool):
        return bpy.props.BoolProperty(name=label, description=description, default=default)
    if isinstance(default, int):
        return bpy.props.IntProperty(name=label, description=description, default=default)
    digits = int(np.clip(1 - np.floor(np.log10(abs(default))), 2, 6)) if default else 3
    return bpy.props.FloatProperty(name=label, description=description, default=default, precision=digits)


def _exact(value):
    """Blender stores floats in single precision: give back the shortest decimal that rounds to the
    stored value, i.e. what was typed or the library default, not its float32 approximation."""
    return float(str(np.float32(value))) if isinstance(value, float) else value


def store_params(settings, params):
    """Shows params (an sc.Params) in the panel."""
    for name in PARAM_NAMES:
        setattr(settings, name, getattr(params, name))


def params_from(settings):
    """The sc.Params the panel shows, stopping criteria included (0 turns one off)."""
    params = sc.Params(**{name: _exact(getattr(settings, name)) for name in PARAM_NAMES})
    params.target_edges = settings.target_edges
    params.target_ratio = _exact(settings.target_ratio)
    params.max_cost = _exact(settings.max_cost) or math.inf
    return params


def class_table(settings):
    """The chosen sc.ClassTable; ValueError or OSError explain a bad JSON file."""
    if settings.classes != "file":
        return sc.ClassTable.named(settings.classes)
    if not settings.classes_file:
        raise ValueError("Classes: choose the class table's JSON file")
    path = bpy.path.abspath(settings.classes_file)
    try:
        return sc.ClassTable.from_json(path)
    except (OSError, ValueError) as error:
        raise ValueError(f"Classes: cannot read the class table JSON file {path}: {error}") from None


def _settings_class():
    defaults = sc.Params()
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
            name="Labels", description="Point attribute holding the semantic labels", items=_label_items),
        "instance_attribute": bpy.props.EnumProperty(
            name="Instances", description="Point attribute holding instance ids (optional)", items=_instance_items),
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
    }
    choices = {row.name: row.choices for row in sc.Params.table()}
    for _, fields in PARAM_GROUPS:
        for name, label, description in fields:
            annotations[name] = _param_property(label, description, getattr(defaults, name), choices[name])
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
