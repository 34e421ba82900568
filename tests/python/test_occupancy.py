"""The occupancy rule on airborne-sampled data (examples/sampling.py): walls seen edge-on
are not unknown with occupancy="auto", as they are with the paper's one density; and on
uniform clouds, faces empty by chance are not unknown with occupancy="poisson"."""

import sys
from pathlib import Path

import numpy as np
import pytest

import semcollapse as sc

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "examples"))
import sampling  # noqa: E402

GROUND, BUILDING = 2, 6


def block_city(size=60, block=(20.0, 40.0), height=10.0, cell=1.0):
    """A 2.5-D grid mesh, cells of `cell` m, of a size x size m ground with a flat-roofed block over
    block[0] <= x, y < block[1]: its walls are the steep faces of the cells on its rim."""
    ticks = np.arange(0, size + cell / 2, cell)
    size = len(ticks) - 1
    x, y = np.meshgrid(ticks, ticks, indexing="xy")
    inside = (x > block[0]) & (x < block[1]) & (y > block[0]) & (y < block[1])
    vertices = np.column_stack([x.ravel(), y.ravel(), np.where(inside, height, 0.0).ravel()])
    corner = (np.arange(size)[None, :] + (size + 1) * np.arange(size)[:, None]).ravel()
    faces = np.concatenate([np.column_stack([corner, corner + 1, corner + size + 2]),
                            np.column_stack([corner, corner + size + 2, corner + size + 1])]).astype(np.int32)
    return vertices, faces


def airborne_scene(density=4.0, hole=None):
    """Airborne points on block_city() (strips, walls at WALL_SHARE), labeled building above 1 m;
    none within the square hole = (x0, x1, y0, y1) if given."""
    vertices, faces = block_city()
    points = sampling.sample_airborne(np.random.default_rng(7), vertices, faces, density)
    if hole is not None:
        x0, x1, y0, y1 = hole
        points = points[~((points[:, 0] > x0) & (points[:, 0] < x1) & (points[:, 1] > y0) & (points[:, 1] < y1))]
    labels = np.where(points[:, 2] > 1, BUILDING, GROUND).astype(np.int32)
    return vertices, faces, points, labels


def steep(vertices, faces):
    a, b, c = (vertices[faces[:, k]] for k in range(3))
    n = np.cross(b - a, c - a)
    return np.abs(n[:, 2]) < sampling.STEEP * np.linalg.norm(n, axis=1)


def test_airborne_walls_are_unknown_only_with_the_papers_density():
    vertices, faces, points, labels = airborne_scene()
    walls = steep(vertices, faces)
    paper = sc.label_faces(vertices, faces, points, labels, occupancy="paper")
    auto = sc.label_faces(vertices, faces, points, labels)
    assert np.mean(paper[walls] == -1) > 0.5
    assert not np.any(auto[walls] == -1)
    assert set(np.unique(auto[walls])) <= {GROUND, BUILDING}


@pytest.mark.parametrize("occupancy", ["auto", "paper"])
def test_simplified_airborne_walls(occupancy):
    """Through the whole pipeline (the rule also labels the faces the costs see): at a tenth of
    the faces, the paper's rule leaves unknown walls, auto none."""
    vertices, faces, points, labels = airborne_scene()
    result = sc.simplify(vertices, faces, points, labels, target_ratio=0.1,
                         params=sc.Params(occupancy=occupancy, threads=1))
    unknown_walls = np.sum((result.face_labels == -1) & steep(result.vertices, result.faces))
    if occupancy == "auto":
        assert unknown_walls == 0
    else:
        assert unknown_walls > 0


def test_a_hole_in_a_roofs_points_is_unknown():
    """6 m x 6 m without points on the roof, labeled on 2 m faces (16 points expected on each)."""
    vertices, faces, points, labels = airborne_scene(density=16, hole=(27, 33, 27, 33))
    coarse_vertices, coarse_faces = block_city()
    # Faces of 2 m x 2 m cells: every other grid line of the same scene.
    keep = (coarse_vertices[:, 0] % 2 == 0) & (coarse_vertices[:, 1] % 2 == 0)
    index = -np.ones(len(coarse_vertices), dtype=np.int64)
    index[keep] = np.arange(keep.sum())
    v2 = coarse_vertices[keep]
    n = 31  # vertices per row of the 2 m grid
    corner = (np.arange(30)[None, :] + n * np.arange(30)[:, None]).ravel()
    f2 = np.concatenate([np.column_stack([corner, corner + 1, corner + n + 1]),
                         np.column_stack([corner, corner + n + 1, corner + n])]).astype(np.int32)
    auto = sc.label_faces(v2, f2, points, labels)
    centre = v2[f2].mean(axis=1)
    in_hole = (np.abs(centre[:, 0] - 30) < 2) & (np.abs(centre[:, 1] - 30) < 2)
    assert in_hole.sum() == 8 and np.all(auto[in_hole] == -1)
    assert np.mean(auto[~in_hole & ~steep(v2, f2)] == -1) < 0.01


def test_label_faces_refuses_an_unknown_occupancy(plane):
    with pytest.raises(ValueError, match="occupancy"):
        sc.label_faces(plane.vertices, plane.faces, plane.points, plane.labels, occupancy="local")


def uniform_ground(density, cell, hole=None):
    """Flat ground (block_city without its block) sampled area-uniformly, none within the square
    hole = (x0, x1, y0, y1) if given; and each face's centre."""
    vertices, faces = block_city(height=0.0, cell=cell)
    points = sampling.sample_uniform(np.random.default_rng(11), vertices, faces, int(density * 60 * 60))
    if hole is not None:
        x0, x1, y0, y1 = hole
        points = points[~((points[:, 0] > x0) & (points[:, 0] < x1) & (points[:, 1] > y0) & (points[:, 1] < y1))]
    return vertices, faces, points, np.full(len(points), GROUND, np.int32), vertices[faces].mean(axis=1)


def test_poisson_occupancy_calls_no_face_unknown_for_its_chance_gaps():
    """4 points per m2 on faces of 0.5 m2: each expects 2 and holds none once in 7, which the
    paper's rule (auto's on a uniform cloud) calls unknown; poisson lets its neighbours label it."""
    vertices, faces, points, labels, _ = uniform_ground(4, cell=1.0)
    auto = sc.label_faces(vertices, faces, points, labels)
    poisson = sc.label_faces(vertices, faces, points, labels, occupancy="poisson")
    assert 0.08 < np.mean(auto == -1) < 0.2
    assert np.all(poisson == GROUND)


def test_poisson_occupancy_still_calls_a_hole_unknown():
    """A 6 m x 6 m hole in the points under faces of 2 m2 (8 points expected on each)."""
    vertices, faces, points, labels, centre = uniform_ground(4, cell=2.0, hole=(27, 33, 27, 33))
    poisson = sc.label_faces(vertices, faces, points, labels, occupancy="poisson")
    in_hole = (np.abs(centre[:, 0] - 30) < 2) & (np.abs(centre[:, 1] - 30) < 2)
    assert in_hole.sum() == 8 and np.all(poisson[in_hole] == -1)
    assert np.mean(poisson[~in_hole] == -1) < 0.01
