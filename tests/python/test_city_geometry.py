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


def make_city(folder, *options):
    subprocess.run([sys.executable, str(EXAMPLES / "make_city.py"), "60", str(folder), *options], check=True,
                   capture_output=True)
    return sc.read_mesh(folder / "city_mesh.ply"), sc.read_points(folder / "city_points.ply")


@pytest.fixture(scope="module")
def city(tmp_path_factory):
    return make_city(tmp_path_factory.mktemp("city"))


@pytest.fixture(scope="module")
def airborne_city(tmp_path_factory):
    return make_city(tmp_path_factory.mktemp("airborne_city"), "--sampling", "airborne")


def simplified(city, **params):
    mesh, points = city
    faces = mesh.faces
    edges = len(np.unique(np.sort(np.vstack([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1), axis=0))
    return sc.simplify(mesh.vertices, faces, points.points, points.labels, params=sc.Params(**params),
                       target_edges=edges // 10)


def metrics(city, **params):
    mesh, points = city
    result = simplified(city, **params)
    m = sc.evaluate(mesh.vertices, mesh.faces, points.points, points.labels, result.vertices, result.faces,
                    result.face_labels)
    return m, result.stats


def wall_distance(city, result):
    """Mean distance from the result's walls (faces steeper than 60 degrees) to the input surface."""
    mesh, points = city
    v, f = result.vertices, result.faces
    normal = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    steep = np.abs(normal[:, 2]) < 0.5 * np.linalg.norm(normal, axis=1)
    assert steep.sum() > 100
    return sc.evaluate(mesh.vertices, mesh.faces, points.points, points.labels, v, f[steep],
                       result.face_labels[steep]).mean_result_to_original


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


def test_walls_an_airborne_cloud_leaves_without_points_stay_on_the_input_walls(airborne_city):
    # Walls get a few thousandths of the ground's points per m2: the points alone cannot see a
    # wall tilting, the unsampled surface's quadrics can (geometry-only: 0.4 mm).
    points_only = simplified(airborne_city, unsampled_surface=False)
    default = simplified(airborne_city)
    assert wall_distance(airborne_city, default) < 0.3 * wall_distance(airborne_city, points_only)
    mesh, points = airborne_city
    m = [sc.evaluate(mesh.vertices, mesh.faces, points.points, points.labels, r.vertices, r.faces, r.face_labels)
         for r in (default, points_only)]
    assert m[0].mean_distance < 0.9 * m[1].mean_distance  # 2.56 against 3.01 mm; the walls 0.5 against 7.3
    assert at_most_as_wrong(m[0], m[1], airborne_city)
