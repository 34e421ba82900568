"""Label noise on a generated city (examples/make_city.py --label-flips): with label
support, scattered wrong labels shape no faces, and the complete method scores well
against the noise-free labels (issue: real urban data)."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import semcollapse as sc

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
TINY = 0.05  # m2


@pytest.fixture(scope="module", params=["uniform", "airborne"])
def city(request, tmp_path_factory):
    folder = tmp_path_factory.mktemp(f"city_{request.param}")
    subprocess.run([sys.executable, str(EXAMPLES / "make_city.py"), "60", str(folder), "--sampling", request.param,
                    "--label-flips", "0.005"], check=True, capture_output=True)
    mesh = sc.read_mesh(folder / "city_mesh.ply")
    noisy = sc.read_points(folder / "city_points.ply")
    clean = sc.read_points(folder / "city_points.ply", label_property="true_label")
    return mesh, noisy, clean


def edge_count(faces):
    edges = np.sort(np.vstack([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
    return len(np.unique(edges, axis=0))


def run(city, params):
    mesh, noisy, _ = city
    return sc.simplify(mesh.vertices, mesh.faces, noisy.points, noisy.labels, params=params,
                       target_edges=edge_count(mesh.faces) // 10)


def noise_led_faces(result, city):
    """Faces whose points' majority is another label with the flips than without them,
    and how many of those are tiny."""
    _, noisy, clean = city
    given = sc.label_faces(result.vertices, result.faces, noisy.points, noisy.labels, min_occupancy=0)
    true = sc.label_faces(result.vertices, result.faces, clean.points, clean.labels, min_occupancy=0)
    corners = result.vertices[result.faces]
    area = 0.5 * np.linalg.norm(np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]), axis=1)
    led = given != true
    return int(led.sum()), int((led & (area < TINY)).sum())


def wrong_against(result, city, cloud):
    mesh = city[0]
    return sc.evaluate(mesh.vertices, mesh.faces, cloud.points, cloud.labels, result.vertices, result.faces,
                       result.face_labels).wrong_point_percent


def test_the_flips_are_scattered_and_the_clean_labels_kept(city):
    _, noisy, clean = city
    assert np.mean(noisy.labels != clean.labels) == pytest.approx(0.005, abs=1e-4)


def test_scattered_wrong_labels_shape_no_faces(city):
    literal = run(city, sc.Params(label_support=0))
    supported = run(city, sc.Params())
    assert supported.stats.unsupported_labels >= 0.8 * 0.005 * len(city[1].labels)
    led_literal, tiny_literal = noise_led_faces(literal, city)
    led, tiny = noise_led_faces(supported, city)
    # Taken literally, the flips get faces of their own, many of them tiny; supported, hardly any
    # (a face whose majority is near a tie can still tip: a handful of 60 with the defaults).
    assert led_literal > 40 and tiny_literal > 5
    assert led <= 0.15 * led_literal and tiny <= max(1, 0.2 * tiny_literal)


def test_complete_method_halves_geometry_only_wrong_points_against_the_clean_labels(city):
    complete = run(city, sc.Params())
    geometric = run(city, sc.Params.preset("without_point_cloud"))  # its faces relabeled by majority at the end
    clean = city[2]
    assert wrong_against(complete, city, clean) <= 0.5 * wrong_against(geometric, city, clean)
    m = sc.evaluate(city[0].vertices, city[0].faces, clean.points, clean.labels, complete.vertices, complete.faces,
                    complete.face_labels)
    assert m.non_manifold_edges == 0 and m.degenerate_faces == 0


def test_urban_preset_spends_fewer_vertices_on_the_labels(city, request):
    """With the paper's weights the labels take the terrain's vertices (about 1.9x geometry-only's
    mean distance on the airborne city, 3.7x on the uniform one, whose walls hold labeled points);
    the urban preset keeps the airborne city within the issue's 1.5x and still halves geometry-only's
    wrong points against the noise-free labels."""
    mesh, _, clean = city
    urban = run(city, sc.Params.preset("urban"))
    paper = run(city, sc.Params())
    geometric = run(city, sc.Params.preset("without_point_cloud"))

    def measured(result):
        return sc.evaluate(mesh.vertices, mesh.faces, clean.points, clean.labels, result.vertices, result.faces,
                           result.face_labels)

    u, p, g = measured(urban), measured(paper), measured(geometric)
    assert u.mean_distance <= 0.7 * p.mean_distance
    if request.node.callspec.params["city"] == "airborne":
        assert u.mean_distance <= 1.5 * g.mean_distance
    assert u.wrong_point_percent <= 0.5 * g.wrong_point_percent
    assert u.non_manifold_edges == 0 and u.degenerate_faces == 0
