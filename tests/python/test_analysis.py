"""label_faces() and evaluate() on handmade meshes whose answers are worked out by hand.

Everything lies in z = 0 unless said otherwise, so every point's nearest face is the
face containing it.
"""

import math

import numpy as np
import pytest

import semcollapse as sc
from scenes import make_plane

# The unit square as two faces: A below the diagonal (y < x), B above it.
SQUARE = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=float)
SQUARE_FACES = np.array([[0, 1, 2], [0, 2, 3]])


def points_in(x0, x1, y0, y1, count):
    """count points on a line across the box [x0, x1] x [y0, y1] in z = 0."""
    t = (np.arange(count) + 0.5) / count
    return np.column_stack([x0 + (x1 - x0) * t, y0 + (y1 - y0) * t[::-1], np.zeros(count)])


def test_majority_vote_and_smallest_label_on_ties():
    on_a, on_b = points_in(0.6, 0.9, 0.1, 0.3, 10), points_in(0.1, 0.3, 0.6, 0.9, 10)
    labels = [5] * 6 + [7] * 4 + [7] * 5 + [3] * 5
    faces = sc.label_faces(SQUARE, SQUARE_FACES, np.vstack([on_a, on_b]), labels)
    assert faces.dtype == np.int32
    assert faces.tolist() == [5, 3]


def test_too_few_points_is_unknown_below_min_occupancy():
    # 21 points over area 1: face B (area 0.5) expects 10.5 and holds 1.
    points = np.vstack([points_in(0.6, 0.9, 0.1, 0.3, 20), points_in(0.1, 0.3, 0.6, 0.9, 1)])
    labels = [5] * 20 + [7]
    assert sc.label_faces(SQUARE, SQUARE_FACES, points, labels, unknown=-9).tolist() == [5, -9]
    # 1 >= 0.05 x 10.5: enough with a lower occupancy threshold.
    assert sc.label_faces(SQUARE, SQUARE_FACES, points, labels, min_occupancy=0.05).tolist() == [5, 7]


def test_face_too_small_for_a_point_takes_the_neighbour_sharing_most_edge_length():
    vertices = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0.51, 0.51, 0], [1, 1, 0]])
    # A (area 0.5), the sliver C (area 0.01) and D (area 0.245); C shares sqrt(2) with A,
    # 0.71 with D, and expects 40 / 0.755 x 0.01 = 0.53 points.
    faces = np.array([[0, 1, 2], [1, 3, 2], [3, 1, 4]])
    points = np.vstack([points_in(0.05, 0.3, 0.05, 0.3, 20), points_in(0.85, 0.95, 0.4, 0.6, 20)])
    labels = [5] * 20 + [7] * 20
    assert sc.label_faces(vertices, faces, points, labels).tolist() == [5, 5, 7]


def test_far_from_the_origin_as_near_it():
    offset = np.array([650000.0, 6860000.0, 100.0])
    points = np.vstack([points_in(0.6, 0.9, 0.1, 0.3, 10), points_in(0.1, 0.3, 0.6, 0.9, 10)])
    labels = [2] * 10 + [6] * 10
    assert sc.label_faces(SQUARE + offset, SQUARE_FACES, points + offset, labels).tolist() == [2, 6]


def test_evaluate_distances_wrong_points_and_contour():
    lifted = SQUARE + [0, 0, 0.5]
    points = np.vstack([points_in(0.6, 0.9, 0.1, 0.3, 4), points_in(0.1, 0.3, 0.6, 0.9, 4)])
    labels = [5, 5, 5, 7, 7, 7, 7, 7]  # one point of A disagrees with A's label
    metrics = sc.evaluate(SQUARE, SQUARE_FACES, points, labels, lifted, SQUARE_FACES, [5, 7])
    assert isinstance(metrics, sc.Metrics)
    for name in ("mean_original_to_result", "max_original_to_result", "mean_result_to_original",
                 "max_result_to_original", "mean_distance", "max_distance"):
        assert getattr(metrics, name) == pytest.approx(0.5), name
    assert metrics.wrong_point_percent == pytest.approx(12.5)
    assert metrics.contour_length == pytest.approx(math.sqrt(2))
    assert (metrics.vertices, metrics.edges, metrics.faces) == (4, 5, 2)
    assert (metrics.unknown_faces, metrics.non_manifold_edges, metrics.degenerate_faces) == (0, 0, 0)
    assert metrics.as_dict()["wrong_point_percent"] == metrics.wrong_point_percent


def test_evaluate_unknown_faces_count_as_wrong():
    points = np.vstack([points_in(0.6, 0.9, 0.1, 0.3, 4), points_in(0.1, 0.3, 0.6, 0.9, 4)])
    labels = [5] * 4 + [7] * 4
    metrics = sc.evaluate(SQUARE, SQUARE_FACES, points, labels, SQUARE, SQUARE_FACES, [5, -1])
    assert metrics.mean_distance == pytest.approx(0, abs=1e-12) and metrics.max_distance == pytest.approx(0, abs=1e-12)
    assert metrics.wrong_point_percent == pytest.approx(50)
    assert metrics.unknown_faces == 1
    custom = sc.evaluate(SQUARE, SQUARE_FACES, points, labels, SQUARE, SQUARE_FACES, [5, 9], unknown=9)
    assert (custom.unknown_faces, custom.wrong_point_percent) == (1, pytest.approx(50))


def test_evaluate_counts_non_manifold_and_border_edges_and_degenerate_faces():
    # A fin standing on the diagonal makes it a three-face edge; face 3 lies on a line.
    vertices = np.vstack([SQUARE, [[0.5, 0.5, 1], [0.5, 0, 0]]])
    faces = np.array([[0, 1, 2], [0, 2, 3], [0, 2, 4], [0, 5, 1]])
    points = np.vstack([points_in(0.6, 0.9, 0.1, 0.3, 4), points_in(0.1, 0.3, 0.6, 0.9, 4)])
    metrics = sc.evaluate(SQUARE, SQUARE_FACES, points, [5] * 8, vertices, faces, [5, 5, 5, 5])
    assert (metrics.non_manifold_edges, metrics.degenerate_faces, metrics.faces) == (1, 1, 4)
    assert metrics.border_edges == 7  # all but the diagonal and the edge 0-1 the line face shares
    assert metrics.contour_length == 0 and metrics.wrong_point_percent == 0


def test_evaluate_samples_and_seed_change_only_the_sampled_direction():
    lifted = SQUARE.copy()
    lifted[2, 2] = 0.3  # one corner raised: distances vary over the result surface
    points = points_in(0.6, 0.9, 0.1, 0.3, 4)
    run = [sc.evaluate(SQUARE, SQUARE_FACES, points, [1] * 4, lifted, SQUARE_FACES, [1, 1], samples=200, seed=s)
           for s in (1, 1, 2)]
    assert run[0] == run[1]
    assert run[0].mean_result_to_original != run[2].mean_result_to_original
    assert run[0].mean_original_to_result == run[2].mean_original_to_result


def test_evaluate_reports_the_floor_and_the_points_on_and_off_the_surface():
    cells = 8
    plane = make_plane(cells=cells, samples=32)
    labels = np.random.default_rng(2).integers(1, 4, len(plane.points)).astype(np.int32)
    # Brute force: each point's face from its cell, the upper-left triangle where y > x in it.
    fx, fy = plane.points[:, 0] * cells, plane.points[:, 1] * cells
    cell = np.floor(fy).astype(int) * cells + np.floor(fx).astype(int)
    face = cell + cells * cells * ((fy % 1) > (fx % 1))
    counts = np.zeros((len(plane.faces), 4), int)
    np.add.at(counts, (face, labels), 1)
    majority = counts.argmax(axis=1).astype(np.int32)  # ties: the smallest label
    floor = 100 * np.mean(labels != majority[face])
    # Points half a unit above the plane: off the surface for on_surface = 0.3.
    above = plane.points[::5] + [0, 0, 0.5]
    points = np.vstack([plane.points, above])
    all_labels = np.concatenate([labels, labels[::5]])
    metrics = sc.evaluate(plane.vertices, plane.faces, plane.points, labels, plane.vertices, plane.faces, majority)
    assert metrics.floor_wrong_point_percent == pytest.approx(floor) and floor > 20
    assert metrics.wrong_point_percent == pytest.approx(floor)  # the floor mesh scores its own floor
    assert metrics.off_surface_points == 0 and metrics.off_surface_wrong_point_percent == 0
    mixed = sc.evaluate(plane.vertices, plane.faces, points, all_labels, plane.vertices, plane.faces, majority)
    assert mixed.off_surface_points == len(above)
    assert mixed.on_surface_wrong_point_percent == pytest.approx(floor)
    # The floor of both sets, the points above voting with those of their face.
    np.add.at(counts, (face[::5], labels[::5]), 1)
    mixed_majority = counts.argmax(axis=1)
    assert mixed.floor_on_surface_wrong_point_percent == pytest.approx(100 * np.mean(labels != mixed_majority[face]))
    assert mixed.floor_off_surface_wrong_point_percent == pytest.approx(
        100 * np.mean(labels[::5] != mixed_majority[face[::5]]))
    close = sc.evaluate(plane.vertices, plane.faces, points, all_labels, plane.vertices, plane.faces, majority,
                        on_surface=0.6)
    assert close.off_surface_points == 0
