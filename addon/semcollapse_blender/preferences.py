"""Add-on preferences: the defaults new and loaded scenes start from, and where to read and report.

Kept free of the native package, so that they still show why it failed to load."""

import textwrap

import bpy

DOC_URL = "https://github.com/semcollapse/semcollapse/blob/main/docs/blender.md"
TRACKER_URL = "https://github.com/semcollapse/semcollapse/issues"

native_error = None
"""The message of a native module that failed to load, shown in the preferences (None: loaded)."""

DEFAULTS = ("target_ratio", "classes", "apply_modifiers", "keep_previous")
"""Scene settings whose defaults the preferences hold (same names, same kinds)."""


class SemanticPreferences(bpy.types.AddonPreferences):
    bl_idname = __package__

    target_ratio: bpy.props.FloatProperty(
        name="Ratio", description="Default share of the faces to keep", default=0.1, min=0, max=1, precision=3)
    classes: bpy.props.EnumProperty(
        name="Classes", description="Default class table",
        # Kept here, not read from the native package's table list: the preferences load without it.
        items=[("asprs", "ASPRS", "ASPRS LAS classes"), ("sum", "SUM", "SUM Helsinki classes"),
               ("generic", "Generic", "Generated names and colours")])
    apply_modifiers: bpy.props.BoolProperty(
        name="Apply modifiers", default=True, description="Simplify the mesh as its modifiers make it by default")
    keep_previous: bpy.props.BoolProperty(
        name="Keep previous results", default=False,
        description="By default, keep earlier results of the same mesh instead of replacing them")

    def draw(self, context):
        layout = self.layout
        if native_error:
            box = layout.box()
            box.alert = True
            for i, line in enumerate(textwrap.wrap(native_error, 110)):
                box.label(text=line, icon='ERROR' if i == 0 else 'BLANK1')
            return
        layout.label(text="Defaults for new and loaded scenes:")
        col = layout.column()
        for name in DEFAULTS:
            col.prop(self, name)
        row = layout.row()
        row.operator("wm.url_open", text="Documentation", icon='HELP').url = DOC_URL
        row.operator("wm.url_open", text="Report a Bug", icon='URL').url = TRACKER_URL


def get(context):
    """The add-on's preferences (None while it is not enabled)."""
    addon = context.preferences.addons.get(__package__)
    return addon.preferences if addon else None
