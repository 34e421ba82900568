"""The 3D Viewport sidebar tab "Semantic"."""

import bpy
import numpy as np
from mathutils import Vector

from . import operators, scene_io
from .attribute_choice import attributes, point_attributes
from .class_tables import class_table
from .object_choice import chosen, is_cloud, is_surface
from .param_mapping import PARAM_GROUPS
from .write_back import RUN_PROPERTY, SOURCE_PROPERTY


class _SemanticTab:
    bl_space_type = 'VIEW_3D'
    bl_region_type = 'UI'
    bl_category = "Semantic"


def _object_field(layout, context, prop, test):
    layout.prop(context.scene.semcollapse, prop)
    default = chosen(context, prop, test) if getattr(context.scene.semcollapse, prop) is None else None
    if default is not None:
        layout.label(text=f"Using '{default.name}'", icon='INFO')


def _legend(layout, cloud, label_attribute, classes):
    """The cloud's classes with their point counts and colours (those the import gave the points)."""
    counts = dict(zip(*np.unique(scene_io.int_values(cloud.data, label_attribute), return_counts=True)))
    box = layout.box()
    for label, count in sorted(counts.items()):
        name, rgb = classes.lookup(int(label))
        row = box.row()
        row.label(text=f"{name}: {count}")
        row.template_node_socket(color=(*(c / 255 for c in rgb), 1.0))


def _result_lines(layout, context, mesh):
    """Face counts of the chosen mesh and of its last result, with the time the run took."""
    if mesh is None:
        return
    layout.label(text=f"'{mesh.name}': {len(mesh.data.polygons)} faces", icon='MESH_DATA')
    result = next((o for o in context.scene.objects if o.get(SOURCE_PROPERTY) == mesh.name), None)
    if result is not None and RUN_PROPERTY in result:
        run = result[RUN_PROPERTY]
        layout.label(text=f"Result: {len(result.data.polygons)} faces, {run['seconds']:.1f} s", icon='CHECKMARK')
    # Large Blender coordinates (not the importer's small ones around an offset) lose precision.
    if max(abs(v) for corner in mesh.bound_box for v in mesh.matrix_world @ Vector(corner)) >= scene_io.LARGE:
        layout.label(text="Far from the origin: import with File > Import > Semantic Mesh", icon='ERROR')


class VIEW3D_PT_semcollapse(_SemanticTab, bpy.types.Panel):
    bl_label = "Semantic Edge Collapse"

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        layout.use_property_decorate = False
        scene = context.scene
        config = scene.semcollapse

        col = layout.column()
        _object_field(col, context, "mesh_object", is_surface)
        col.column(heading="Apply").prop(config, "apply_modifiers", text="Modifiers")
        _object_field(col, context, "points_object", is_cloud)
        cloud = chosen(context, "points_object", is_cloud)
        if cloud is not None and not point_attributes(cloud):
            col.label(text="The cloud has no INT/FLOAT point attribute", icon='ERROR')
        elif cloud is not None:
            col.prop(config, "label_attribute")
            col.prop(config, "instance_attribute")

        col = layout.column(heading="Stop at")
        col.prop(config, "target_edges")
        col.prop(config, "target_ratio")
        col.prop(config, "max_cost")

        col = layout.column()
        col.prop(config, "classes")
        if config.classes == "file":
            col.prop(config, "classes_file")
        label, _ = attributes(context)
        if cloud is not None and label is not None:
            try:
                _legend(col, cloud, label, class_table(config))
            except ValueError as error:
                col.label(text=str(error), icon='ERROR')
        col.column(heading="Keep").prop(config, "keep_previous", text="Old Results")

        job = operators.running_job
        if job is None:
            layout.operator("semcollapse.simplify", text="Simplify", icon='MOD_DECIM')
        else:
            layout.label(text=f"Simplifying: {operators.progress_text(job)}", icon='TIME')
            layout.operator("semcollapse.cancel", icon='CANCEL')
        _result_lines(layout, context, chosen(context, "mesh_object", is_surface))


class VIEW3D_PT_semcollapse_advanced(_SemanticTab, bpy.types.Panel):
    bl_label = "Advanced"
    bl_parent_id = "VIEW3D_PT_semcollapse"
    bl_options = {'DEFAULT_CLOSED'}

    def draw(self, context):
        layout = self.layout
        row = layout.row(align=True)
        row.operator_menu_enum("semcollapse.load_preset", "preset", text="Preset", icon='PRESET')
        row.operator("semcollapse.reset_params", icon='LOOP_BACK')
        layout.use_property_split = True
        layout.use_property_decorate = False
        config = context.scene.semcollapse
        for group, fields in PARAM_GROUPS:
            box = layout.box()
            box.label(text=group)
            col = box.column()
            for name, _, _ in fields:
                col.prop(config, name)


CLASSES = (VIEW3D_PT_semcollapse, VIEW3D_PT_semcollapse_advanced)
