"""Points off the surface (Params.surface_band): they shape nothing and vote for nothing."""

from __future__ import annotations

import numpy as np
import pytest

import semcollapse as sc
from scenes import make_plane


def canopy():
    """A 20 m canopy at 10 m height, its points with 3 cm of noise: vegetation (5) and a building
    roof (6) side by side, as an airborne first surface holds them."""
    plane = make_plane(cells=24, samples=64)
    rng = np.random.default_rng(4)
    vertices = plane.vertices * [20, 20, 1] + [870_000, 6_620_000, 10]
    points = plane.points * [20, 20, 1] + [870_000, 6_620_000, 10] + [0, 0, 1] * rng.normal(0, 0.03,
                                                                                          (len(plane.points), 1))
    labels = np.where(plane.labels == 1, 5, 6).astype(np.int32)
    return vertices, plane.faces, points, labels


def run(vertices, faces, points, labels, **params):
    return sc.simplify(vertices, faces, points, labels, target_ratio=0.2, params=sc.Params(**params))


def same(a, b):
    for name in ("vertices", "faces", "face_labels", "face_point_counts"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)
    np.testing.assert_array_equal(a.face_label_share, b.face_label_share)


def test_a_point_under_the_canopy_changes_nothing():
    vertices, faces, points, labels = canopy()
    under = np.vstack([points, [870_005, 6_620_005, 8]])  # ground, 2 m under the vegetation
    alone = run(vertices, faces, points, labels)
    with_ground = run(vertices, faces, under, np.append(labels, 2))
    same(with_ground, alone)
    assert (alone.stats.points_off_surface, with_ground.stats.points_off_surface) == (0, 1)
    assert 0.09 < with_ground.stats.surface_band < 2  # three spacings (0.31 m) and more, below 2 m
    # The paper's method takes it as a sample of the surface (every label counts: label_support 0).
    paper = run(vertices, faces, under, np.append(labels, 2), surface_band=np.inf, label_support=0)
    assert paper.stats.points_off_surface == 0 and np.isinf(paper.stats.surface_band)
    assert paper.stats.faces_divided > run(vertices, faces, points, labels, label_support=0).stats.faces_divided


def test_a_given_band_leaves_out_the_points_beyond_it():
    vertices, faces, points, labels = canopy()
    result = run(vertices, faces, points, labels, surface_band=0.05)
    beyond = np.abs(points[:, 2] - 10) > 0.05  # the plane is flat: distances are |dz|
    assert result.stats.surface_band == 0.05
    assert result.stats.points_off_surface == np.count_nonzero(beyond)


@pytest.mark.parametrize("band", [-1.0, np.nan])
def test_a_band_below_zero_is_refused(band):
    with pytest.raises(ValueError, match="surface_band"):
        sc.Params(target_ratio=0.5, surface_band=band).validate()


def test_geometry_only_keeps_every_point_as_the_paper():
    assert np.isinf(sc.Params.preset("without_point_cloud").surface_band)
