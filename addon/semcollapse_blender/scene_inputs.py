"""Reading the scene: the inputs of one simplification as a plain value, or InputError.

Runs on the main thread (it touches bpy); what it returns holds only numpy arrays and library
values, so a worker thread can run on it while the scene changes.
"""

from dataclasses import dataclass

import bpy
import numpy as np

from . import scene_io
from .attribute_choice import attributes
from .class_tables import class_table
from .native import sc
from .object_choice import candidates, is_cloud, is_surface
from .param_mapping import params_from


class InputError(Exception):
    """A problem with the scene or the settings, reported to the user as is."""


@dataclass(frozen=True)
class Inputs:
    """What a run reads from the scene: the core's arrays and parameters, and what writing the
    result back and its report need."""

    mesh_name: str
    vertices: np.ndarray
    faces: np.ndarray
    points: np.ndarray
    labels: np.ndarray
    instances: np.ndarray | None
    params: sc.Params
    classes: sc.ClassTable
    keep_previous: bool
    ignored_modifiers: int
    """Modifiers of the mesh left out (Apply modifiers off)."""
    split_polygons: int
    """Quads and n-gons triangulated."""


def _pick(context, prop, test, what, unfit):
    """The object for scene.semcollapse.<prop>, or InputError; unfit tells why a picked object fails test."""
    obj = getattr(context.scene.semcollapse, prop)
    if obj is None:
        found = candidates(context, test)
        if len(found) != 1:
            raise InputError(f"Pick the {what} in the Semantic panel: the scene has "
                             f"{f'{len(found)} candidates' if found else 'none'}")
        return found[0]
    if obj.type != 'MESH':
        raise InputError(f"'{obj.name}' is a {obj.type.lower()} object, not a {what}")
    if not test(obj):
        raise InputError(f"'{obj.name}' {unfit}")
    return obj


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


def read(context):
    """The Inputs of a run on the picked (or only) mesh and cloud, with the scene's settings."""
    mesh_obj = _pick(context, "mesh_object", is_surface, "mesh", "has no faces to simplify")
    cloud_obj = _pick(context, "points_object", is_cloud, "point cloud",
                      "is not a point cloud: that is a mesh with vertices only, and at least one")
    if context.mode != 'EDIT_MESH':
        return _read(context, mesh_obj, cloud_obj)
    # Edit Mode changes reach the meshes (and their attributes become readable) only on
    # leaving it: leave, read, and go back.
    bpy.ops.object.mode_set(mode='OBJECT')
    try:
        return _read(context, mesh_obj, cloud_obj)
    finally:
        bpy.ops.object.mode_set(mode='EDIT')


def _settings(context, cloud_obj):
    """(label attribute, instance attribute or None, sc.Params, sc.ClassTable), or InputError."""
    config = context.scene.semcollapse
    label, instance = attributes(context)
    if label is None:
        raise InputError(f"Point cloud '{cloud_obj.name}' has no INT or FLOAT point attribute to read labels "
                         "from (File > Import > Labeled Point Cloud creates one)")
    if not (config.target_edges or config.target_ratio or config.max_cost):
        raise InputError("Set a target: edges, ratio or max cost")
    try:
        params = params_from(config)
        params.validate()
        return label, instance, params, class_table(config)
    except (ValueError, OSError) as error:
        raise InputError(str(error)) from None


def _check_overlap(vertices, faces, points, mesh_obj, cloud_obj):
    """InputError when the core's overlap rule refuses the cloud, naming both objects; or with the
    core's message when it refuses the values themselves (as simplify would, naming the row)."""
    try:
        sc.check_overlap(vertices, faces, points)
    except ValueError as error:
        # The core raises ValueError for both: only its overlap message says "does not overlap".
        if "does not overlap" not in str(error):
            raise InputError(str(error)) from None
        raise InputError(f"Point cloud '{cloud_obj.name}' does not overlap mesh '{mesh_obj.name}' (most of its "
                         "points lie outside the mesh's bounding box): check the objects' locations and scales"
                         ) from None


def _read(context, mesh_obj, cloud_obj):
    """The Inputs, in Object Mode."""
    config = context.scene.semcollapse
    label, instance, params, classes = _settings(context, cloud_obj)
    vertices, faces, polygons = _surface(context, mesh_obj, config.apply_modifiers)
    if not len(faces):
        raise InputError(f"'{mesh_obj.name}' has no faces once its modifiers are applied")
    edges = edge_count(faces)
    if config.target_edges >= edges or config.target_ratio >= 1:
        raise InputError(f"The target keeps the whole mesh ('{mesh_obj.name}' has {edges} edges and "
                         f"{len(faces)} triangles): set Edges below {edges} or Ratio below 1")
    points = scene_io.world_vertices(cloud_obj)
    try:
        labels = scene_io.int_values(cloud_obj.data, label)
        instances = scene_io.int_values(cloud_obj.data, instance) if instance else None
    except ValueError as error:
        raise InputError(f"Point cloud '{cloud_obj.name}': {error}") from None
    _check_overlap(vertices, faces, points, mesh_obj, cloud_obj)
    return Inputs(mesh_name=mesh_obj.name, vertices=vertices, faces=faces, points=points, labels=labels,
                  instances=instances, params=params, classes=classes, keep_previous=config.keep_previous,
                  ignored_modifiers=0 if config.apply_modifiers else len(mesh_obj.modifiers),
                  split_polygons=int(np.count_nonzero(np.bincount(polygons) > 1)))
