"""File > Import of labeled point clouds (PLY, LAS, LAZ) and labeled meshes (PLY), File > Export of
structured meshes (PLY); all through the semcollapse readers and writer."""

import os

import bpy
import numpy as np
from bpy_extras.io_utils import ExportHelper, ImportHelper

from . import scene_io
from .class_tables import class_table
from .native import sc
from .object_choice import is_surface


class _Importer(ImportHelper):
    """What the importers share: one undo step, PLY by default, an object named after the file."""

    bl_options = {'REGISTER', 'UNDO'}
    filename_ext = ".ply"

    def _new_object(self, context, vertices, faces=None):
        """A new object of the file's name in the active collection, in the scene's frame."""
        name = os.path.splitext(os.path.basename(self.filepath))[0]
        return scene_io.new_object(context.collection, name, vertices, faces,
                                   scene_io.import_offset(context.scene, vertices))


class SEMCOLLAPSE_OT_import_points(bpy.types.Operator, _Importer):
    """Import a labeled point cloud as a vertex-only mesh with INT point attributes label (and instance)"""

    bl_idname = "semcollapse.import_points"
    bl_label = "Import Labeled Point Cloud"

    filter_glob: bpy.props.StringProperty(default="*.ply;*.las;*.laz", options={'HIDDEN'})
    label_property: bpy.props.StringProperty(
        name="Label property", description="Property (PLY) or field (LAS) with the labels; empty: a common name")
    instance_property: bpy.props.StringProperty(
        name="Instance property", description="Property with instance ids; empty: a common name, if any")

    def execute(self, context):
        try:
            cloud = sc.read_points(self.filepath, self.label_property or None, self.instance_property or None)
            classes = class_table(context.scene.semcollapse)
        except (OSError, ValueError) as error:
            self.report({'ERROR'}, f"Cannot read point cloud: {error}")
            return {'CANCELLED'}
        obj = self._new_object(context, cloud.points)
        scene_io.set_int_attribute(obj.data, "label", 'POINT', cloud.labels)
        if cloud.instances is not None:
            scene_io.set_int_attribute(obj.data, "instance", 'POINT', cloud.instances)
        scene_io.color_points(obj.data, cloud.labels, classes)  # the panel's legend names the colours
        scene_io.select_only(context, obj)
        instances = f", instances from '{cloud.instance_property}'" if cloud.instances is not None else ""
        self.report({'INFO'}, f"'{obj.name}': {len(cloud.points)} points, labels from "
                              f"'{cloud.label_property}'{instances}")
        return {'FINISHED'}


class SEMCOLLAPSE_OT_import_mesh(bpy.types.Operator, _Importer):
    """Import a PLY mesh; face labels, when present, become semantic_label with class materials"""

    bl_idname = "semcollapse.import_mesh"
    bl_label = "Import Semantic Mesh"

    filter_glob: bpy.props.StringProperty(default="*.ply", options={'HIDDEN'})

    def execute(self, context):
        try:
            mesh = sc.read_mesh(self.filepath)
            classes = class_table(context.scene.semcollapse) if mesh.face_labels is not None else None
        except (OSError, ValueError) as error:
            self.report({'ERROR'}, f"Cannot read mesh: {error}")
            return {'CANCELLED'}
        obj = self._new_object(context, mesh.vertices, mesh.faces)
        if classes is not None:
            scene_io.label_faces(obj.data, mesh.face_labels, mesh.face_instances, classes,
                                 mesh.face_label_share, mesh.face_point_counts)
        # Files may hold degenerate faces; validate() drops them (with their attributes).
        repaired = " (invalid faces removed)" if obj.data.validate() else ""
        scene_io.select_only(context, obj)
        labels = ", with face labels" if classes is not None else ""
        self.report({'INFO'}, f"'{obj.name}': {len(obj.data.polygons)} faces{labels}{repaired}")
        return {'FINISHED'}


class SEMCOLLAPSE_OT_export_mesh(bpy.types.Operator, ExportHelper):
    """Export the active structured mesh as PLY with per-face label, instance and class colours"""

    bl_idname = "semcollapse.export_mesh"
    bl_label = "Export Structured Mesh"

    filename_ext = ".ply"
    filter_glob: bpy.props.StringProperty(default="*.ply", options={'HIDDEN'})
    double_precision: bpy.props.BoolProperty(
        name="Double precision", default=True,
        description="Store coordinates as doubles (keeps georeferenced coordinates exact)")

    @classmethod
    def poll(cls, context):
        obj = context.active_object
        return is_surface(obj) and scene_io.LABEL_ATTRIBUTE in obj.data.attributes

    def execute(self, context):
        obj = context.active_object
        faces, polygons = scene_io.triangles(obj.data)
        attributes = obj.data.attributes
        labels = scene_io.int_values(obj.data, scene_io.LABEL_ATTRIBUTE)[polygons]
        instances = (scene_io.int_values(obj.data, scene_io.INSTANCE_ATTRIBUTE)[polygons]
                     if scene_io.INSTANCE_ATTRIBUTE in attributes else None)
        support = (scene_io.float_values(obj.data, scene_io.SHARE_ATTRIBUTE)[polygons]
                   if scene_io.SHARE_ATTRIBUTE in attributes else None)
        counts = (scene_io.int_values(obj.data, scene_io.POINT_COUNT_ATTRIBUTE)[polygons]
                  if scene_io.POINT_COUNT_ATTRIBUTE in attributes else None)
        if support is not None and counts is not None:
            support[counts == 0] = np.nan  # no point: no share (0 in Blender, see scene_io)
        try:
            sc.write_mesh(self.filepath, scene_io.world_vertices(obj), faces, labels, instances,
                          classes=class_table(context.scene.semcollapse),
                          double_precision=self.double_precision, face_label_share=support,
                          face_point_counts=counts)
        except (OSError, ValueError) as error:
            self.report({'ERROR'}, f"Cannot write {self.filepath}: {error}")
            return {'CANCELLED'}
        self.report({'INFO'}, f"Wrote {len(faces)} faces to {self.filepath}")
        return {'FINISHED'}


def _import_menu(self, context):
    self.layout.operator(SEMCOLLAPSE_OT_import_points.bl_idname, text="Labeled Point Cloud (.ply, .las)")
    self.layout.operator(SEMCOLLAPSE_OT_import_mesh.bl_idname, text="Semantic Mesh (.ply)")
    self.layout.operator("semcollapse.simplify", text="Semantic Simplify (imported mesh and cloud)")


def _object_menu(self, context):
    self.layout.separator()
    self.layout.operator("semcollapse.simplify")


def _export_menu(self, context):
    self.layout.operator(SEMCOLLAPSE_OT_export_mesh.bl_idname, text="Structured Mesh (.ply)")


def register_menus():
    bpy.types.TOPBAR_MT_file_import.append(_import_menu)
    bpy.types.TOPBAR_MT_file_export.append(_export_menu)
    bpy.types.VIEW3D_MT_object.append(_object_menu)


def unregister_menus():
    bpy.types.TOPBAR_MT_file_import.remove(_import_menu)
    bpy.types.TOPBAR_MT_file_export.remove(_export_menu)
    bpy.types.VIEW3D_MT_object.remove(_object_menu)


CLASSES = (SEMCOLLAPSE_OT_import_points, SEMCOLLAPSE_OT_import_mesh, SEMCOLLAPSE_OT_export_mesh)
