"""The method's parameters in the panel: one scene property per field of sc.Params, from the
library's parameter table, and the sc.Params they stand for."""

import math

import bpy
import numpy as np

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


def param_properties():
    """{field of sc.Params: its scene property} for every parameter of PARAM_GROUPS."""
    defaults = sc.Params()
    choices = {row.name: row.choices for row in sc.Params.table()}
    return {name: _param_property(label, description, getattr(defaults, name), choices[name])
            for _, fields in PARAM_GROUPS for name, label, description in fields}


def _exact(value):
    """Blender stores floats in single precision: give back the shortest decimal that rounds to the
    stored value, i.e. what was typed or the library default, not its float32 approximation. It
    clamps infinity (Params.surface_band's "off") to float32's largest value, which stands for it."""
    if not isinstance(value, float):
        return value
    return math.inf if value >= np.finfo(np.float32).max else float(str(np.float32(value)))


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
