"""The scene generators' sampling (examples/sampling.py): airborne density and label flips."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import semcollapse as sc

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
sys.path.insert(0, str(EXAMPLES))
import sampling  # noqa: E402


def step_scene():
    """Two flat 10 m x 10 m squares, at z = 0 (x < 10) and z = 10 (x > 11), joined by a
    1 m wide, 10 m high steep strip: ground, a wall, a roof."""
    xs = [0.0, 10.0, 11.0, 21.0]
    zs = [0.0, 0.0, 10.0, 10.0]
    vertices = np.array([[x, y, z] for y in (0.0, 10.0) for x, z in zip(xs, zs)])
    faces = []
    for i in range(3):
        a, b, c, d = i, i + 1, i + 5, i + 4
        faces += [[a, b, c], [a, c, d]]
    return vertices, np.array(faces, dtype=np.int32)


def test_airborne_points_follow_the_horizontal_footprint():
    vertices, faces = step_scene()
    rng = np.random.default_rng(1)
    strip, sampling.STRIP_WIDTH = sampling.STRIP_WIDTH, 1000.0  # one strip: density as given
    try:
        points = sampling.sample_airborne(rng, vertices, faces, 20.0)
    finally:
        sampling.STRIP_WIDTH = strip
    ground = np.sum(points[:, 0] < 10)
    roof = np.sum(points[:, 0] > 11)
    wall = len(points) - ground - roof
    # 100 m2 of footprint each at 20 points per m2; the wall's 1 m x 10 m footprint at WALL_SHARE.
    assert abs(ground - 2000) < 200 and abs(roof - 2000) < 200
    assert wall < 0.1 * 20 * 10 * 1
    uniform = sampling.sample_uniform(np.random.default_rng(1), vertices, faces, len(points))
    wall_uniform = np.sum((uniform[:, 0] >= 10) & (uniform[:, 0] <= 11))
    assert wall_uniform > 10 * max(wall, 1)  # area-uniform sampling puts its share of points on the wall


def test_flight_strips_and_water_change_the_density():
    vertices, faces = step_scene()
    weight = sampling.airborne_weight(vertices, faces)
    flat = sampling.airborne_weight(vertices, faces, water=lambda x, y: x < 10)
    ground, roof = [0, 1], [4, 5]
    np.testing.assert_allclose(flat[ground], sampling.WATER_SHARE * weight[ground])
    np.testing.assert_allclose(flat[roof], weight[roof])
    # The same 10 m x 10 m of footprint in another strip gets another density.
    shifted = vertices + [sampling.STRIP_WIDTH, 0, 0]
    ratio = sampling.airborne_weight(shifted, faces)[ground].sum() / weight[ground].sum()
    assert ratio == pytest.approx(sampling.STRIP_FACTORS[1] / sampling.STRIP_FACTORS[0])


def test_label_flips_change_the_share_asked_to_another_class():
    labels = np.repeat([2, 5, 6, 11], 2500)
    noisy = sampling.flip_labels(np.random.default_rng(3), labels, 0.005)
    changed = noisy != labels
    assert changed.sum() == 50
    assert set(np.unique(noisy)) <= {2, 5, 6, 11}
    np.testing.assert_array_equal(sampling.flip_labels(np.random.default_rng(3), labels, 0), labels)


def test_airborne_example_with_label_flips(tmp_path):
    run = subprocess.run([sys.executable, str(EXAMPLES / "make_example.py"), str(tmp_path), "--sampling",
                          "airborne", "--label-flips", "0.005"], capture_output=True, text=True, check=True)
    assert "0.50% flipped at random" in run.stdout
    noisy = sc.read_points(tmp_path / "city_points.ply")
    clean = sc.read_points(tmp_path / "city_points.ply", label_property="true_label")
    assert noisy.label_property == "label"
    flipped = np.mean(noisy.labels != clean.labels)
    assert 0.005 <= flipped < 0.03  # the flips, and the boundary noise both clouds share not
    assert sampling.ASPRS_WATER in clean.labels and np.sum(clean.labels == sampling.ASPRS_WATER) < 200
    # Walls hold most of a building's surface: seen from above, the class loses most of its points.
    uniform = sc.read_points(EXAMPLES / "data" / "city_points.ply")
    assert np.mean(clean.labels == 6) < 0.5 * np.mean(uniform.labels == 6)


def test_airborne_city_with_label_flips(tmp_path):
    """make_city.py --sampling airborne --label-flips: ponds return almost nothing, walls few
    points, and the noise-free labels come along as true_label."""
    args = [sys.executable, str(EXAMPLES / "make_city.py"), "120"]
    subprocess.run(args + [str(tmp_path / "uniform")], capture_output=True, check=True)
    subprocess.run(args + [str(tmp_path / "airborne"), "--sampling", "airborne", "--label-flips", "0.005"],
                   capture_output=True, check=True)
    uniform = sc.read_points(tmp_path / "uniform" / "city_points.ply")
    noisy = sc.read_points(tmp_path / "airborne" / "city_points.ply")
    clean = sc.read_points(tmp_path / "airborne" / "city_points.ply", label_property="true_label")
    assert np.mean(noisy.labels != clean.labels) == pytest.approx(0.005, abs=1e-4)
    assert sampling.ASPRS_WATER not in uniform.labels  # water is an airborne scene's class
    import make_city

    ponds = [p for features in make_city.City(120).features.values() for p in features[2]]
    dry = 4 * sum(np.pi * r**2 for _, _, r in ponds)  # points they would return at 4 per m2
    water = np.sum(clean.labels == sampling.ASPRS_WATER)
    assert 0 < water < 0.25 * dry  # 2 % inside, the rim's faces (centre outside) at full density
    assert np.mean(clean.labels == 6) < 0.5 * np.mean(uniform.labels == 6)  # walls seen from above
