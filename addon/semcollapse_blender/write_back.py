"""Writing a run's result back into the scene, once, on the main thread: the structured mesh as
a new object, and the report of the run (or of why nothing changed)."""

import bpy

from . import scene_io

SOURCE_PROPERTY = "semcollapse_source"
"""Custom property of a result: the name of the mesh it was made from (a re-run replaces it)."""
RUN_PROPERTY = "semcollapse_run"
"""Custom property of a result: input triangles and seconds taken, for the panel."""


def finish(context, worker, report):
    """The end of every run (modal, synchronous, batch): applies worker's result or reports why not.

    report is an operator's self.report; returns the operator's result set."""
    inputs = worker.inputs
    mesh_obj = context.blend_data.objects.get(inputs.mesh_name)
    if worker.cancelled:
        report({'WARNING'}, "Simplification cancelled: the scene is unchanged")
        return {'CANCELLED'}
    if worker.error or mesh_obj is None:
        report({'ERROR'}, worker.error or f"Mesh '{inputs.mesh_name}' was removed during the simplification")
        return {'CANCELLED'}
    obj = _apply(context, worker, mesh_obj)
    split = f", {inputs.split_polygons} quads/n-gons triangulated" if inputs.split_polygons else ""
    ignored = (f", {inputs.ignored_modifiers} modifier(s) not applied (Apply modifiers is off)"
               if inputs.ignored_modifiers else "")
    report({'INFO'}, f"'{obj.name}': {len(worker.result.faces)} faces from {len(inputs.faces)}{split}{ignored} "
                     f"(stop: {worker.result.stats.stop_reason}), "
                     f"{worker.metrics.wrong_point_percent:.3f} % wrong points, {worker.seconds:.1f} s")
    return {'FINISHED'}


def _remove_results_of(context, mesh_obj):
    """Removes the earlier results of mesh_obj (and their meshes, unless used elsewhere)."""
    for old in [o for o in context.blend_data.objects if o.get(SOURCE_PROPERTY) == mesh_obj.name]:
        mesh = old.data
        context.blend_data.objects.remove(old)
        if mesh.users == 0:
            context.blend_data.meshes.remove(mesh)


def _apply(context, worker, mesh_obj):
    """The structured mesh as a new object beside the original, which is kept but hidden; earlier
    results of the same mesh go unless keep_previous."""
    r, inputs = worker.result, worker.inputs
    if context.mode != 'OBJECT':  # the source is hidden and the result made active: in Object Mode
        bpy.ops.object.mode_set(mode='OBJECT')
    if not inputs.keep_previous:
        _remove_results_of(context, mesh_obj)
    collection = (mesh_obj.users_collection or (context.scene.collection,))[0]
    obj = scene_io.new_object(collection, f"{mesh_obj.name} structured", r.vertices, r.faces,
                              scene_io.offset(mesh_obj))
    obj[SOURCE_PROPERTY] = mesh_obj.name
    obj[RUN_PROPERTY] = {"input_faces": len(inputs.faces), "seconds": worker.seconds}
    scene_io.label_faces(obj.data, r.face_labels, r.face_instances, inputs.classes,
                         r.face_label_share, r.face_point_counts)
    mesh_obj.hide_render = True
    if context.view_layer.objects.get(mesh_obj.name):
        mesh_obj.hide_set(True)
    scene_io.select_only(context, obj)
    return obj
