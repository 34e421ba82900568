"""Geometry on a generated city (examples/make_city.py): what the semantics cost in
mean distance. Each departure from the paper that serves it must lower the
distance without mislabeling more points (issue: real urban data)."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import semcollapse as sc

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


@pytest.fixture(scope="module")
def city(tmp_path_factory):
    folder = tmp_path_factory.mktemp("city")
    subprocess.run([sys.executable, str(EXAMPLES / "make_city.py"), "60", str(folder)], check=True,
                   capture_output=True)
    return sc.read_mesh(folder / "city_mesh.ply"), sc.read_points(folder / "city_points.ply")


def metrics(city, **params):
    mesh, points = city
    faces = mesh.faces
    edges = len(np.unique(np.sort(np.vstack([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1), axis=0))
    result = sc.simplify(mesh.vertices, faces, points.points, points.labels, params=sc.Params(**params),
                         target_edges=edges // 10)
    m = sc.evaluate(mesh.vertices, faces, points.points, points.labels, result.vertices, result.faces,
                    result.face_labels)
    return m, result.stats


def at_most_as_wrong(m, reference, city):
    """No more mislabeled points than the reference, give or take two (a different path
    of collapses tips a face near a tie)."""
    return m.wrong_point_percent <= reference.wrong_point_percent + 2 * 100 / len(city[1].labels)


def test_the_geometric_cost_measures_the_points_feet_on_the_surface(city):
    # The points lie 2 cm off the surface: their own squared distances hide the millimetres.
    literal, stats = metrics(city, surface_distances=False, geometric_candidate=False)
    assert not stats.surface_distances
    feet, stats = metrics(city, geometric_candidate=False)
    assert stats.surface_distances and stats.cloud_offset == pytest.approx(0.0135, rel=0.2)
    assert feet.mean_distance < 0.9 * literal.mean_distance
    assert at_most_as_wrong(feet, literal, city)


def test_the_geometric_placement_competes_with_the_label_planes(city):
    planes_only, _ = metrics(city, geometric_candidate=False)
    default, _ = metrics(city)
    assert default.mean_distance < 0.9 * planes_only.mean_distance
    assert at_most_as_wrong(default, planes_only, city)
