"""One simplification: inputs read from the scene, the native run, the result applied once.

Reading and applying touch bpy and happen on the main thread; run() touches only numpy
arrays and may go to a worker thread. Nothing in the scene changes before finish().
"""

import threading
import time
import traceback

import bpy
import numpy as np

from . import scene_io, settings
from .native import sc

SOURCE_PROPERTY = "semcollapse_source"
"""Custom property of a result: the name of the mesh it was made from (a re-run replaces it)."""
RUN_PROPERTY = "semcollapse_run"
"""Custom property of a result: input triangles and seconds taken, for the panel."""


class InputError(Exception):
    """A problem with the scene or the settings, reported to the user as is."""


def _pick(context, prop, test, what, unfit):
    """The object for settings.<prop>, or InputError; unfit tells why a picked object fails test."""
    obj = getattr(context.scene.semcollapse, prop)
    if obj is None:
        found = settings.candidates(context, test)
        if len(found) != 1:
            raise InputError(f"Pick the {what} in the Semantic panel: the scene has "
                             f"{f'{len(found)} candidates' if found else 'none'}")
        return found[0]
    if obj.type != 'MESH':
        raise InputError(f"'{obj.name}' is a {obj.type.lower()} object, not a {what}")
    if not test(obj):
        raise InputError(f"'{obj.name}' {unfit}")
    return obj


def _overlap(a, b):
    """Whether the bounding boxes of point sets a and b overlap, give or take 5 % of a's diagonal."""
    # NaN-blind: a NaN coordinate is the core's to report, naming the point.
    low, high = np.nanmin(a, axis=0), np.nanmax(a, axis=0)
    margin = 0.05 * np.linalg.norm(high - low)
    return bool(np.all(low - margin <= np.nanmax(b, axis=0)) and np.all(np.nanmin(b, axis=0) <= high + margin))


def _surface(context, obj, apply_modifiers):
    """(true vertex positions, triangles, polygon of each triangle) of a mesh object, modifiers applied
    or not."""
    if not apply_modifiers:
        return (scene_io.world_vertices(obj), *scene_io.triangles(obj.data))
    evaluated = obj.evaluated_get(context.evaluated_depsgraph_get())
    mesh = evaluated.to_mesh()
    try:
        return (scene_io.world_vertices(evaluated, mesh), *scene_io.triangles(mesh))
    finally:
        evaluated.to_mesh_clear()


def edge_count(faces):
    """Edges of a triangle mesh."""
    edges = np.sort(faces[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1)
    return len(np.unique(edges, axis=0))


class Job:
    """Create with the context (raises InputError), run() or start(), then finish()."""

    def __init__(self, context):
        config = context.scene.semcollapse
        mesh_obj = _pick(context, "mesh_object", settings.is_surface, "mesh", "has no faces to simplify")
        cloud_obj = _pick(context, "points_object", settings.is_cloud, "point cloud",
                          "is not a point cloud: that is a mesh with vertices only, and at least one")
        if context.mode == 'EDIT_MESH':
            # Edit Mode changes reach the meshes (and their attributes become readable) only on
            # leaving it: leave, read, and go back.
            bpy.ops.object.mode_set(mode='OBJECT')
            try:
                self._read(context, config, mesh_obj, cloud_obj)
            finally:
                bpy.ops.object.mode_set(mode='EDIT')
        else:
            self._read(context, config, mesh_obj, cloud_obj)

        self.token = sc.CancelToken()
        self.cancelled = False
        self.thread = None
        self.phase, self.fraction = "starting", 0.0
        self.result = self.metrics = self.error = None
        self.started = self.seconds = None
        self._echo, self._printed = False, None

    def _read(self, context, config, mesh_obj, cloud_obj):
        """The inputs as numpy arrays, or InputError."""
        label, instance = settings.attributes(context)
        if label is None:
            raise InputError(f"Point cloud '{cloud_obj.name}' has no INT or FLOAT point attribute to read labels "
                             "from (File > Import > Labeled Point Cloud creates one)")
        if not (config.target_edges or config.target_ratio or config.max_cost):
            raise InputError("Set a target: edges, ratio or max cost")
        try:
            self.params = settings.params_from(config)
            self.params.validate()
            self.classes = settings.class_table(config)
        except (ValueError, OSError) as error:
            raise InputError(str(error)) from None

        self.mesh_name = mesh_obj.name
        self.keep_previous = config.keep_previous
        self.ignored_modifiers = 0 if config.apply_modifiers else len(mesh_obj.modifiers)
        self.vertices, self.faces, polygons = _surface(context, mesh_obj, config.apply_modifiers)
        if not len(self.faces):
            raise InputError(f"'{mesh_obj.name}' has no faces once its modifiers are applied")
        edges = edge_count(self.faces)
        if config.target_edges >= edges or config.target_ratio >= 1:
            raise InputError(f"The target keeps the whole mesh ('{mesh_obj.name}' has {edges} edges and "
                             f"{len(self.faces)} triangles): set Edges below {edges} or Ratio below 1")
        self.split_polygons = int(np.count_nonzero(np.bincount(polygons) > 1))
        self.points = scene_io.world_vertices(cloud_obj)
        try:
            self.labels = scene_io.int_values(cloud_obj.data, label)
            self.instances = scene_io.int_values(cloud_obj.data, instance) if instance else None
        except ValueError as error:
            raise InputError(f"Point cloud '{cloud_obj.name}': {error}") from None
        if not _overlap(self.vertices, self.points):
            raise InputError(f"Point cloud '{cloud_obj.name}' does not overlap mesh '{mesh_obj.name}' (their "
                             "bounding boxes are apart): check the objects' locations and scales")

    def run(self, echo=False):
        """The native work, on any thread: sets result and metrics, or error, or nothing once cancelled.

        echo prints progress lines (for background runs, where nothing else shows progress)."""
        self._echo = echo
        self.started = time.monotonic()
        try:
            self.result = sc.simplify(self.vertices, self.faces, self.points, self.labels,
                                      instances=self.instances, params=self.params, progress=self._progress,
                                      cancel=self.token)
            if self.cancelled:
                return
            self._progress(1.0, "evaluating")
            r = self.result
            self.metrics = sc.evaluate(self.vertices, self.faces, self.points, self.labels,
                                       r.vertices, r.faces, r.face_labels,
                                       seed=self.params.seed, unknown=self.params.unknown_label)
        except sc.Cancelled:
            pass
        except (ValueError, TypeError) as error:
            self.error = str(error)
        except Exception as error:  # a worker must hand every failure to finish(), not just die
            traceback.print_exc()
            self.error = f"semcollapse failed: {type(error).__name__}: {error}"
        self.seconds = time.monotonic() - self.started

    def _progress(self, fraction, phase):
        self.fraction, self.phase = fraction, phase
        step = (phase, int(fraction * 10))
        if self._echo and step != self._printed:
            self._printed = step
            print(f"semcollapse: {phase} {fraction:.0%}", flush=True)

    @property
    def elapsed(self):
        """Seconds since run() started (0 before)."""
        return time.monotonic() - self.started if self.started else 0.0

    @property
    def eta(self):
        """Estimated seconds left, from the progress so far (None while too early to tell)."""
        return self.elapsed * (1 - self.fraction) / self.fraction if self.fraction >= 0.02 else None

    def start(self):
        self.thread = threading.Thread(target=self.run, name="semcollapse job", daemon=True)
        self.thread.start()

    @property
    def running(self):
        return self.thread is not None and self.thread.is_alive()

    def cancel(self):
        """Stops the run (within about 100 ms) and makes sure finish() applies nothing."""
        self.cancelled = True
        self.token.cancel()

    def finish(self, context, report):
        """The end of every run (modal, synchronous, batch): applies the result or reports why not.

        report is an operator's self.report; returns the operator's result set."""
        mesh_obj = context.blend_data.objects.get(self.mesh_name)
        if self.cancelled:
            report({'WARNING'}, "Simplification cancelled: the scene is unchanged")
            return {'CANCELLED'}
        if self.error or mesh_obj is None:
            report({'ERROR'}, self.error or f"Mesh '{self.mesh_name}' was removed during the simplification")
            return {'CANCELLED'}
        obj = self._apply(context, mesh_obj)
        split = f", {self.split_polygons} quads/n-gons triangulated" if self.split_polygons else ""
        ignored = (f", {self.ignored_modifiers} modifier(s) not applied (Apply modifiers is off)"
                   if self.ignored_modifiers else "")
        report({'INFO'}, f"'{obj.name}': {len(self.result.faces)} faces from {len(self.faces)}{split}{ignored} "
                         f"(stop: {self.result.stats.stop_reason}), "
                         f"{self.metrics.wrong_point_percent:.3f} % wrong points, {self.seconds:.1f} s")
        return {'FINISHED'}

    def _apply(self, context, mesh_obj):
        """The structured mesh as a new object beside the original, which is kept but hidden; earlier
        results of the same mesh go unless keep_previous."""
        r = self.result
        if context.mode != 'OBJECT':  # the source is hidden and the result made active: in Object Mode
            bpy.ops.object.mode_set(mode='OBJECT')
        if not self.keep_previous:
            for old in [o for o in context.blend_data.objects if o.get(SOURCE_PROPERTY) == mesh_obj.name]:
                mesh = old.data
                context.blend_data.objects.remove(old)
                if mesh.users == 0:
                    context.blend_data.meshes.remove(mesh)
        collection = (mesh_obj.users_collection or (context.scene.collection,))[0]
        obj = scene_io.new_object(collection, f"{mesh_obj.name} structured", r.vertices, r.faces,
                                  scene_io.offset(mesh_obj))
        obj[SOURCE_PROPERTY] = mesh_obj.name
        obj[RUN_PROPERTY] = {"input_faces": len(self.faces), "seconds": self.seconds}
        scene_io.label_faces(obj.data, r.face_labels, r.face_instances, self.classes,
                             r.face_label_share, r.face_point_counts)
        mesh_obj.hide_render = True
        if context.view_layer.objects.get(mesh_obj.name):
            mesh_obj.hide_set(True)
        scene_io.select_only(context, obj)
        return obj
