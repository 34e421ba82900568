"""Which point attributes of the cloud hold the labels and the instance ids: the panel's choices,
ordered so that the names the core's PLY reader detects come first."""

import zlib

import bpy

from .native import sc
from .object_choice import chosen, is_cloud

# The property names the core's readers detect (it matches them case-insensitively).
_LABEL_NAMES = frozenset(name.lower() for name in sc.label_property_names())
_INSTANCE_NAMES = frozenset(name.lower() for name in sc.instance_property_names())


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


def _cloud_attributes():
    cloud = chosen(bpy.context, "points_object", is_cloud)
    return point_attributes(cloud) if cloud else []


def label_items(settings, context):
    """Items of the Labels enum (scene.semcollapse.label_attribute)."""
    names = _cloud_attributes()
    return _items("label", sorted(names, key=lambda n: n.lower() not in _LABEL_NAMES))


def instance_items(settings, context):
    """Items of the Instances enum (scene.semcollapse.instance_attribute)."""
    names = _cloud_attributes()
    # An instance-like attribute comes before None so that it is the default.
    instance_like = [n for n in names if n.lower() in _INSTANCE_NAMES]
    return _items("instance", instance_like + ["NONE"] + [n for n in names if n not in instance_like])


def attributes(context):
    """(label, instance) point attribute names in use; either is None when there is none.

    An enum naming an attribute the cloud no longer has reads as "": its first item (the
    likeliest name) applies then.
    """
    settings = context.scene.semcollapse
    label = settings.label_attribute or next((i[0] for i in label_items(settings, None)), None)
    instance = settings.instance_attribute or instance_items(settings, None)[0][0]
    return label, None if instance == "NONE" else instance
