"""Simplify (modal in the UI, synchronous in background and scripts), Cancel, presets."""

import bpy

from . import scene_inputs, write_back
from .native import sc
from .param_mapping import store_params
from .worker import Worker

running_job = None
"""The modal run in progress (one at a time), shown by the panel and stopped by Cancel."""


def cancel_running():
    if running_job is not None:
        running_job.cancel()


class SEMCOLLAPSE_OT_simplify(bpy.types.Operator):
    """Simplify the mesh into a structured mesh whose faces carry the point cloud's labels"""

    bl_idname = "semcollapse.simplify"
    bl_label = "Semantic Simplify"
    bl_options = {'REGISTER', 'UNDO'}

    @classmethod
    def poll(cls, context):
        return running_job is None

    def _new_job(self, context):
        try:
            return Worker(scene_inputs.read(context))
        except scene_inputs.InputError as error:
            self.report({'ERROR'}, str(error))
            return None

    def execute(self, context):
        # Background runs and scripts: blocking, with progress lines on stdout.
        job = self._new_job(context)
        if job is None:
            return {'CANCELLED'}
        job.run(echo=True)
        return write_back.finish(context, job, self.report)

    def invoke(self, context, event):
        global running_job
        if bpy.app.background:  # timers and modal handlers never run there
            return self.execute(context)
        self.job = self._new_job(context)
        if self.job is None:
            return {'CANCELLED'}
        running_job = self.job
        self.job.start()
        wm = context.window_manager
        self.timer = wm.event_timer_add(0.1, window=context.window)
        wm.progress_begin(0, 100)
        wm.modal_handler_add(self)
        return {'RUNNING_MODAL'}

    def modal(self, context, event):
        if event.type == 'ESC' and event.value == 'PRESS':
            self.job.cancel()
            return {'RUNNING_MODAL'}
        if event.type != 'TIMER':
            return {'PASS_THROUGH'}  # the UI stays usable while the worker runs
        if self.job.running:
            self._show_progress(context)
            return {'PASS_THROUGH'}
        self._end(context)
        return write_back.finish(context, self.job, self.report)

    def cancel(self, context):
        # Blender ends the operator (a file is loaded, the window closes): apply nothing.
        self.job.cancel()
        self._end(context)

    def _show_progress(self, context):
        job = self.job
        hint = "cancelling" if job.cancelled else "Esc to cancel"
        context.workspace.status_text_set(f"Semantic simplify: {progress_text(job)} ({hint})")
        context.window_manager.progress_update(100 * job.fraction)
        _redraw_panels(context)

    def _end(self, context):
        global running_job
        running_job = None
        wm = context.window_manager
        wm.event_timer_remove(self.timer)
        wm.progress_end()
        context.workspace.status_text_set(None)
        _redraw_panels(context)


def progress_text(job):
    """Phase, percentage, elapsed time and, once it can be told, the time left."""
    eta = job.eta
    left = f", about {eta:.0f} s left" if eta is not None else ""
    return f"{job.phase} {job.fraction:.0%}, {job.elapsed:.0f} s{left}"


def _redraw_panels(context):
    for area in context.screen.areas:
        if area.type == 'VIEW_3D':
            area.tag_redraw()


class SEMCOLLAPSE_OT_cancel(bpy.types.Operator):
    """Stop the running simplification; the scene stays as it was"""

    bl_idname = "semcollapse.cancel"
    bl_label = "Cancel"

    @classmethod
    def poll(cls, context):
        return running_job is not None

    def execute(self, context):
        running_job.cancel()
        return {'FINISHED'}


class SEMCOLLAPSE_OT_load_preset(bpy.types.Operator):
    """Set the method's parameters to a row of the paper's Table 1, or to the urban or the lidar preset"""

    bl_idname = "semcollapse.load_preset"
    bl_label = "Load Preset"
    bl_options = {'UNDO'}

    preset: bpy.props.EnumProperty(
        name="Preset",
        items=[(name, name.replace("_", " ").capitalize(), sc.preset_description(name)) for name in sc.preset_names()])

    def execute(self, context):
        store_params(context.scene.semcollapse, sc.Params.preset(self.preset))
        return {'FINISHED'}


class SEMCOLLAPSE_OT_reset_params(bpy.types.Operator):
    """Set the method's parameters to the paper's defaults"""

    bl_idname = "semcollapse.reset_params"
    bl_label = "Reset to Defaults"
    bl_options = {'UNDO'}

    def execute(self, context):
        store_params(context.scene.semcollapse, sc.Params())
        return {'FINISHED'}


CLASSES = (SEMCOLLAPSE_OT_simplify, SEMCOLLAPSE_OT_cancel, SEMCOLLAPSE_OT_load_preset, SEMCOLLAPSE_OT_reset_params)
