"""Face labeling and the paper's evaluation metrics on arrays."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from . import _arrays, _core
from ._arrays import IntArray
from ._records import Record


@dataclass(frozen=True, repr=False)
class Metrics(Record):
    """The paper's evaluation (section 7, Table 1) plus mesh sanity counts.

    Distances are in the unit of the coordinates.
    """

    mean_distance: float
    """Mean of the two means (Table 1 "mean distance")."""
    max_distance: float
    """Larger of the two maxima (Table 1 "max distance")."""
    mean_original_to_result: float
    """Mean distance of every original vertex to the result surface."""
    max_original_to_result: float
    mean_result_to_original: float
    """Mean distance of area-uniform result samples to the original surface."""
    max_result_to_original: float
    wrong_point_percent: float
    """Share (%) of points whose nearest result face has another label."""
    floor_wrong_point_percent: float
    """Wrong points of the original mesh labeled by its points' majority: what no simplification avoids."""
    on_surface_wrong_point_percent: float
    """Wrong points among those within on_surface of the original surface."""
    off_surface_wrong_point_percent: float
    """Wrong points among those farther from it."""
    floor_on_surface_wrong_point_percent: float
    """The floor's wrong points among those within on_surface of the original surface."""
    floor_off_surface_wrong_point_percent: float
    """The floor's wrong points among those farther from it."""
    off_surface_points: int
    contour_length: float
    """Total length of interior edges between faces of different labels."""
    vertices: int
    edges: int
    faces: int
    unknown_faces: int
    non_manifold_edges: int
    """Edges shared by more than two faces."""
    border_edges: int
    """Edges of one face: the borders of the surface."""
    degenerate_faces: int
    """Faces of (near) zero area."""


def label_faces(vertices: Any, faces: Any, points: Any, labels: Any, *, occupancy: str = "auto",
                min_occupancy: float = 0.1, unknown: int = -1) -> IntArray:
    """(M,) int32 label of each face by majority vote of the points nearest to it.

    A face holding fewer than min_occupancy times the points it is expected to hold
    is ``unknown`` where that means something; an empty face expecting (next to) no
    point takes the label of the labeled neighbour sharing most edge length with it
    (paper, section 7). Ties go to the smallest label. occupancy (as Params.occupancy):
    "paper", one density for the mesh, a face expecting at least one point is judged;
    "auto", densities by face orientation fitted on these faces and points, a face
    judged only where so few points would rarely come by chance (on a uniform cloud,
    which fits one density, the paper's rule); "poisson", as auto, and the chance test
    on uniform clouds too.
    """
    vertices = _arrays.coordinates("vertices", vertices)
    faces = _arrays.faces("faces", faces, len(vertices))
    points = _arrays.coordinates("points", points)
    labels = _arrays.per_item("labels", labels, len(points), "point")
    min_occupancy = _arrays.real("min_occupancy", min_occupancy)
    if min_occupancy < 0:
        raise ValueError(f"min_occupancy: expected a value >= 0, got {min_occupancy}")
    unknown = _arrays.integer("unknown", unknown, -2**31)
    return _core.label_faces(vertices, faces, points, labels, occupancy, min_occupancy, unknown)


def evaluate(original_vertices: Any, original_faces: Any, points: Any, labels: Any, result_vertices: Any,
             result_faces: Any, result_face_labels: Any, *, samples: int = 0, seed: int = 1,
             unknown: int = -1, on_surface: float = 0.3) -> Metrics:
    """Compares a simplified labeled mesh with the original mesh and the labeled points.

    All coordinates share one frame. samples is the number of area-uniform samples
    of the result surface (0: as many as original vertices), drawn with seed; faces
    labeled ``unknown`` count as wrong for their points. The floor is the original mesh
    labeled by its points' majority (label_faces); points within on_surface of the
    original surface are on it, the others off it (each group's wrong points apart).
    """
    original_vertices = _arrays.coordinates("original_vertices", original_vertices)
    original_faces = _arrays.faces("original_faces", original_faces, len(original_vertices))
    points = _arrays.coordinates("points", points)
    labels = _arrays.per_item("labels", labels, len(points), "point")
    result_vertices = _arrays.coordinates("result_vertices", result_vertices)
    result_faces = _arrays.faces("result_faces", result_faces, len(result_vertices))
    result_face_labels = _arrays.per_item("result_face_labels", result_face_labels, len(result_faces), "face")
    samples = _arrays.integer("samples", samples, 0)
    seed = _arrays.integer("seed", seed, 0, 2**32 - 1)
    unknown = _arrays.integer("unknown", unknown, -2**31)
    on_surface = _arrays.real("on_surface", on_surface)
    return Metrics(**_core.evaluate(original_vertices, original_faces, points, labels, result_vertices,
                                    result_faces, result_face_labels, samples, seed, unknown, on_surface))


def check_overlap(vertices: Any, faces: Any, points: Any) -> None:
    """Raises ValueError unless at least half the points lie within the bounding box of the
    mesh's faces grown by 5 % of its diagonal: the rule simplify() applies, for callers that
    check their inputs first (a cloud in another coordinate system than the mesh)."""
    vertices = _arrays.coordinates("vertices", vertices)
    faces = _arrays.faces("faces", faces, len(vertices))
    _core.check_overlap(vertices, faces, _arrays.coordinates("points", points))
