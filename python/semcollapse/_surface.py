"""Real inputs with half of what simplify() takes: a mesh of a classified cloud, a cloud of a labeled mesh."""

from __future__ import annotations

import math
from typing import Any, Iterable

from . import _arrays, _core
from ._io import Mesh, PointCloud

_ASPRS_NOISE = tuple(_core.ClassTable.asprs().noise_labels())


def _positive(name: str, value: Any, *, infinite: bool = False) -> float:
    number = _arrays.real(name, value)
    if not number > 0 or (math.isinf(number) and not infinite):
        raise ValueError(f"{name}: expected a {'' if infinite else 'finite '}value > 0, got {number}")
    return number


def mesh_from_points(points: Any, labels: Any, *, cell: float = 0.5, max_edge_cells: float = 4.0,
                     excluded_labels: Iterable[int] = _ASPRS_NOISE) -> Mesh:
    """A 2.5D first-surface TIN of a classified cloud (LiDAR comes without a mesh).

    The highest point of each cell x cell grid cell in x/y (ties: the first) is a vertex,
    bit for bit (the vertices are input points; computation runs around a local origin);
    the Delaunay triangulation of these in x/y (Qhull) makes the faces, turning
    counter-clockwise seen from above (normals +z). A triangle with a horizontal edge
    longer than max_edge_cells x cell is dropped: the hull's slivers and bridges over gaps
    (water, occlusion) go, triangles between neighbouring cells (at most 2.83 cells long)
    and over a missing cell stay; ``math.inf`` keeps all. Points whose label is in
    excluded_labels (ASPRS noise, 7 and 18, by default) never build the surface; a
    vertex where kept triangles meet in separate fans gets one copy per fan (the mesh
    is manifold). The mesh has no face labels and double_precision set.
    """
    points = _arrays.coordinates("points", points)
    labels = _arrays.per_item("labels", labels, len(points), "point")
    cell = _positive("cell", cell)
    max_edge_cells = _positive("max_edge_cells", max_edge_cells, infinite=True)
    excluded = _arrays.labels("excluded_labels", excluded_labels)
    return Mesh(**_core.mesh_from_points(points, labels, cell, max_edge_cells, excluded))


def sample_faces(vertices: Any, faces: Any, face_labels: Any, *, density: float | None = None, seed: int = 1,
                 face_instances: Any = None) -> PointCloud:
    """A labeled point cloud sampled on a labeled mesh (the paper's SUM setting: no cloud).

    Poisson-disk sampling, as the paper did with MeshLab: uniform random candidates by
    area (ten per point to keep), thinned greedily in a random order so that no two
    points are closer than the Poisson radius sqrt(0.57 / density), which leaves about
    density points per square unit. density defaults to 40 points per face on average
    (40 / the mean face area), twice the density the SUM case is scored with: the run's
    points place the label boundaries. Each point
    carries its face's label (label_property "label"), and its instance when
    face_instances is given. The same seed gives the same points. A face repeating an earlier
    face's three vertices is the same surface (the repair merges it): it is not sampled again.
    """
    vertices = _arrays.coordinates("vertices", vertices)
    faces = _arrays.faces("faces", faces, len(vertices))
    face_labels = _arrays.per_item("face_labels", face_labels, len(faces), "face")
    face_instances = _arrays.optional_per_item("face_instances", face_instances, len(faces), "face")
    density = 0.0 if density is None else _positive("density", density)
    seed = _arrays.integer("seed", seed, 0, 2**32 - 1)
    cloud = _core.sample_faces(vertices, faces, face_labels, face_instances, density, seed)
    cloud["instance_property"] = cloud["instance_property"] or None
    return PointCloud(**cloud)
