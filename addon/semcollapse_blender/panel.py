"""The 3D Viewport sidebar tab "Semantic"."""

import bpy

from . import operators, settings


class _SemanticTab:
    bl_space_type = 'VIEW_3D'
    bl_region_type = 'UI'
    bl_category = "Semantic"


def _object_field(layout, scene, prop, test):
    layout.prop(scene.semcollapse, prop)
    default = settings.chosen(scene, prop, test) if getattr(scene.semcollapse, prop) is None else None
    if default is not None:
        layout.label(text=f"Using '{default.name}'", icon='INFO')


class VIEW3D_PT_semcollapse(_SemanticTab, bpy.types.Panel):
    bl_label = "Semantic Edge Collapse"

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        layout.use_property_decorate = False
        scene = context.scene
        config = scene.semcollapse

        col = layout.column()
        _object_field(col, scene, "mesh_object", settings.is_surface)
        _object_field(col, scene, "points_object", settings.is_cloud)
        cloud = settings.chosen(scene, "points_object", settings.is_cloud)
        if cloud is not None and not settings.point_attributes(cloud):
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

        job = operators.running_job
        if job is None:
            layout.operator("semcollapse.simplify", icon='MOD_DECIM')
        else:
            layout.label(text=f"Simplifying: {job.phase} {job.fraction:.0%}", icon='TIME')
            layout.operator("semcollapse.cancel", icon='CANCEL')


class VIEW3D_PT_semcollapse_advanced(_SemanticTab, bpy.types.Panel):
    bl_label = "Advanced"
    bl_parent_id = "VIEW3D_PT_semcollapse"
    bl_options = {'DEFAULT_CLOSED'}

    def draw(self, context):
        layout = self.layout
        row = layout.row(align=True)
        row.operator_menu_enum("semcollapse.load_preset", "preset", text="Table 1 Preset", icon='PRESET')
        row.operator("semcollapse.reset_params", icon='LOOP_BACK')
        layout.use_property_split = True
        layout.use_property_decorate = False
        config = context.scene.semcollapse
        for group, fields in settings.PARAM_GROUPS:
            box = layout.box()
            box.label(text=group)
            col = box.column()
            for name, _, _ in fields:
                col.prop(config, name)


CLASSES = (VIEW3D_PT_semcollapse, VIEW3D_PT_semcollapse_advanced)
