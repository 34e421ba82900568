"""mesh_from_points (a TIN of a classified cloud) and sample_faces (a labeled cloud of a labeled mesh)."""

import time

import numpy as np
import pytest

import semcollapse as sc

X0, Y0 = 870123.37, 6612345.81  # Lambert-93: float32 cannot hold these


def terrain(seed=3):
    """An L-shaped 40 x 30 terrain (no quadrant x > 25, y > 18), 12 points per square unit on
    a centimetre lattice, a 10 x 8 box building 12 high, and noise: 7 far above and below, 18 above."""
    rng = np.random.default_rng(seed)
    xy = np.round(rng.uniform(0, 1, (12 * 40 * 30, 2)) * [40, 30], 2)
    xy = xy[~((xy[:, 0] > 25) & (xy[:, 1] > 18))]
    roof = (xy[:, 0] > 8) & (xy[:, 0] < 18) & (xy[:, 1] > 6) & (xy[:, 1] < 14)
    z = 100 + 0.05 * xy[:, 0] + 0.3 * np.sin(0.4 * xy[:, 1]) + 12 * roof + 0.02 * rng.uniform(size=len(xy))
    noise_xy = np.round(rng.uniform(0, 1, (60, 2)) * [25, 18], 2)
    noise_z = np.where(np.arange(60) % 3 == 1, 20.0, 400.0 + np.arange(60))
    points = np.column_stack([np.concatenate([xy, noise_xy]) + [X0, Y0], np.concatenate([z, noise_z])])
    labels = np.concatenate([np.where(roof, 6, 2), np.where(np.arange(60) % 3 == 2, 18, 7)]).astype(np.int32)
    return points, labels


def highest_per_cell(points, labels, cell=0.5, excluded=(7, 18)):
    keep = ~np.isin(labels, excluded)
    p = points[keep]
    cells = np.floor(p[:, :2] / cell).astype(np.int64)
    order = np.lexsort((-p[:, 2], cells[:, 1], cells[:, 0]))  # by cell, highest first
    first = np.ones(len(order), bool)
    first[1:] = np.any(cells[order][1:] != cells[order][:-1], axis=1)
    return p[order[first]]


def rows(array):
    return {tuple(row) for row in np.asarray(array).tolist()}


def edges_of(faces):
    """(undirected edges, count of faces per edge, directed edges)."""
    directed = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    undirected, counts = np.unique(np.sort(directed, axis=1), axis=0, return_counts=True)
    return undirected, counts, directed


def horizontal_edge_lengths(mesh):
    v = mesh.vertices[mesh.faces][:, :, :2]
    return np.linalg.norm(v - np.roll(v, -1, axis=1), axis=2)


@pytest.fixture(scope="module")
def scene():
    return terrain()


@pytest.fixture(scope="module")
def tin(scene):
    return sc.mesh_from_points(*scene)


def test_vertices_are_the_highest_points_per_cell_bit_for_bit(scene, tin):
    points, labels = scene
    assert isinstance(tin, sc.Mesh) and tin.double_precision and tin.face_labels is None
    expected = highest_per_cell(points, labels)
    assert rows(tin.vertices) == rows(expected)  # exact float64 equality: the input's own doubles
    assert rows(tin.vertices) <= rows(points)


def test_noise_never_builds_the_surface(scene, tin):
    points, labels = scene
    assert tin.vertices[:, 2].max() < 115 and tin.vertices[:, 2].min() > 99
    assert not rows(tin.vertices) & rows(points[np.isin(labels, [7, 18])])
    noisy = sc.mesh_from_points(points, labels, excluded_labels=[])
    assert noisy.vertices[:, 2].max() > 400


def test_no_sliver_beyond_the_rule(scene):
    unlimited = sc.mesh_from_points(*scene, max_edge_cells=np.inf)
    assert horizontal_edge_lengths(unlimited).max() > 5  # the L's notch, bridged
    for cells in (4, 2.5):
        mesh = sc.mesh_from_points(*scene, max_edge_cells=cells)
        assert horizontal_edge_lengths(mesh).max() <= cells * 0.5


def test_manifold_facing_up_with_the_hull_as_the_only_border(tin):
    v = tin.vertices[tin.faces]
    assert (np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])[:, 2] > 0).all()
    undirected, counts, directed = edges_of(tin.faces)
    assert counts.max() <= 2
    assert len(np.unique(directed, axis=0)) == len(directed)  # consistently oriented
    border = undirected[counts == 1]
    assert (np.bincount(border.ravel()) [np.unique(border)] == 2).all()
    assert len(tin.vertices) - len(undirected) + len(tin.faces) == 1  # one disk: one border loop
    centroids = v.mean(axis=1)
    assert not ((centroids[:, 0] > X0 + 27) & (centroids[:, 1] > Y0 + 20)).any()


def test_regular_grid_with_duplicate_xy():
    i, j = np.meshgrid(np.arange(30), np.arange(20), indexing="ij")
    xy = np.column_stack([X0 + 0.5 * i.ravel() + 0.25, Y0 + 0.5 * j.ravel() + 0.25])
    points = np.concatenate([np.column_stack([xy, np.full(len(xy), 50.0 + dz)]) for dz in (0, 2, 1)])
    mesh = sc.mesh_from_points(points, np.full(len(points), 2))
    assert len(mesh.vertices) == 600 and len(mesh.faces) == 2 * 29 * 19
    assert (mesh.vertices[:, 2] == 52).all()


@pytest.mark.parametrize("kwargs, error, message", [
    ({"cell": 0}, ValueError, "cell"),
    ({"cell": np.nan}, ValueError, "cell"),
    ({"cell": np.inf}, ValueError, "cell"),
    ({"cell": "1"}, TypeError, "cell"),
    ({"max_edge_cells": -1}, ValueError, "max_edge_cells"),
    ({"excluded_labels": 7}, TypeError, "excluded_labels"),
    ({"excluded_labels": [7.5]}, TypeError, "excluded_labels"),
])
def test_mesh_from_points_refuses(scene, kwargs, error, message):
    with pytest.raises(error, match=message):
        sc.mesh_from_points(*scene, **kwargs)


def test_mesh_from_points_refuses_what_makes_no_surface(scene):
    points, labels = scene
    with pytest.raises(ValueError, match="labels"):
        sc.mesh_from_points(points, labels[:-1])
    line = np.column_stack([X0 + np.arange(10.0), Y0 + 2 * np.arange(10.0), np.zeros(10)])
    with pytest.raises(ValueError, match="collinear"):
        sc.mesh_from_points(line, np.full(10, 2))
    with pytest.raises(ValueError, match="excluded"):
        sc.mesh_from_points(line, np.full(10, 7))


# ---------------------------------------------------------------------------- sample_faces

def squares():
    """A 20 x 20 square at Lambert-93 coordinates in 2 x 2 quads, tilted (z = 0.1 x):
    label 2 left of x = 10, 6 right of it; instance: the quad's number."""
    i, j = np.meshgrid(np.arange(11), np.arange(11), indexing="xy")
    vertices = np.column_stack([X0 + 2 * i.ravel(), Y0 + 2 * j.ravel(), 30 + 0.2 * i.ravel()])
    a = (np.arange(10)[None, :] + 11 * np.arange(10)[:, None]).ravel()
    faces = np.concatenate([np.column_stack([a, a + 1, a + 12]), np.column_stack([a, a + 12, a + 11])])
    quad = np.concatenate([np.arange(100), np.arange(100)])
    labels = np.where(quad % 10 < 5, 2, 6)
    return vertices, faces, labels, quad


def min_distance(points):
    order = np.argsort(points[:, 0])
    p = points[order]
    best = np.inf
    for shift in range(1, 40):  # neighbours in x order; enough at these densities
        best = min(best, np.linalg.norm(p[shift:] - p[:-shift], axis=1).min())
    return best


def test_sample_count_follows_the_density():
    vertices, faces, labels, _ = squares()
    area = 400 * np.sqrt(1.01)
    for density in (4, 25):
        cloud = sc.sample_faces(vertices, faces, labels, density=density)
        assert abs(len(cloud.points) - density * area) < 0.05 * density * area
    default = sc.sample_faces(vertices, faces, labels)
    assert abs(len(default.points) - 40 * len(faces)) < 0.05 * 40 * len(faces)


def test_samples_keep_the_poisson_radius():
    vertices, faces, labels, _ = squares()
    cloud = sc.sample_faces(vertices, faces, labels, density=25, seed=9)
    assert min_distance(cloud.points) >= np.sqrt(0.57 / 25) * (1 - 1e-9)


def test_samples_lie_on_their_faces_with_their_labels():
    vertices, faces, labels, quad = squares()
    cloud = sc.sample_faces(vertices, faces, labels, density=10, face_instances=quad)
    assert isinstance(cloud, sc.PointCloud)
    assert (cloud.label_property, cloud.instance_property) == ("label", "instance")
    local = cloud.points - [X0, Y0, 30]
    assert (local[:, :2] >= 0).all() and (local[:, :2] <= 20).all()
    np.testing.assert_allclose(local[:, 2], 0.1 * local[:, 0], atol=1e-6)
    np.testing.assert_array_equal(cloud.labels, np.where(local[:, 0] < 10, 2, 6))
    cells = np.minimum(local[:, :2] // 2, 9).astype(int)
    np.testing.assert_array_equal(cloud.instances, 10 * cells[:, 1] + cells[:, 0])


def test_a_repeated_face_is_sampled_once_with_the_first_faces_label():
    vertices, faces, labels, quad = squares()
    # Every face again, reversed and with another label and instance, as stacked duplicates come.
    doubled = np.concatenate([faces, faces[:, ::-1]])
    cloud = sc.sample_faces(vertices, doubled, np.concatenate([labels, labels + 100]), density=10,
                            face_instances=np.concatenate([quad, quad + 1000]))
    alone = sc.sample_faces(vertices, faces, labels, density=10, face_instances=quad)
    assert abs(len(cloud.points) - len(alone.points)) < 0.01 * len(alone.points)
    local = cloud.points - [X0, Y0, 30]
    np.testing.assert_array_equal(cloud.labels, np.where(local[:, 0] < 10, 2, 6))
    cells = np.minimum(local[:, :2] // 2, 9).astype(int)
    np.testing.assert_array_equal(cloud.instances, 10 * cells[:, 1] + cells[:, 0])


def test_same_seed_same_samples():
    vertices, faces, labels, _ = squares()
    a, b = (sc.sample_faces(vertices, faces, labels, density=5, seed=4) for _ in range(2))
    np.testing.assert_array_equal(a.points, b.points)
    c = sc.sample_faces(vertices, faces, labels, density=5, seed=5)
    assert a.instances is None and a.instance_property is None
    assert len(c.points) != len(a.points) or not np.array_equal(c.points, a.points)


@pytest.mark.parametrize("kwargs, error, message", [
    ({"density": 0}, ValueError, "density"),
    ({"density": -2}, ValueError, "density"),
    ({"density": 1e9}, ValueError, "density"),
    ({"seed": -1}, ValueError, "seed"),
    ({"seed": 1.5}, TypeError, "seed"),
    ({"face_instances": [1, 2]}, ValueError, "face_instances"),
])
def test_sample_faces_refuses(kwargs, error, message):
    vertices, faces, labels, _ = squares()
    with pytest.raises(error, match=message):
        sc.sample_faces(vertices, faces, labels, **kwargs)


def test_sample_faces_needs_face_labels():
    vertices, faces, _, _ = squares()
    with pytest.raises(ValueError, match="face_labels"):
        sc.sample_faces(vertices, faces, None)


# ---------------------------------------------------------------------------- real data

def test_ign_tile(datasets):
    path = datasets / "real" / "ign_myria3d_100x62m.las"
    if not path.is_file():
        pytest.skip(f"{path} is absent")
    cloud = sc.read_points(path)
    lo = cloud.points.min(axis=0)
    crop = (cloud.points[:, 0] < lo[0] + 40) & (cloud.points[:, 1] < lo[1] + 30)
    start = time.perf_counter()
    mesh = sc.mesh_from_points(cloud.points[crop], cloud.labels[crop], cell=0.5)
    seconds = time.perf_counter() - start
    print(f"IGN crop 40 x 30 m: {crop.sum()} points -> {len(mesh.faces)} faces in {seconds:.3f} s")
    assert rows(mesh.vertices) <= rows(cloud.points)
    assert rows(mesh.vertices) == rows(highest_per_cell(cloud.points[crop], cloud.labels[crop]))
    assert horizontal_edge_lengths(mesh).max() <= 2.0
    _, counts, _ = edges_of(mesh.faces)
    assert counts.max() <= 2
    assert len(mesh.faces) > 1.5 * 80 * 60  # about two faces per 0.5 m cell


def test_sum_crop_cloud_labels_its_mesh_back(datasets):
    path = datasets / "real" / "sum_crop" / "tiny_test_c.ply"
    if not path.is_file():
        pytest.skip(f"{path} is absent")
    mesh = sc.read_mesh(path)
    cloud = sc.sample_faces(mesh.vertices, mesh.faces, mesh.face_labels)
    assert abs(len(cloud.points) - 40 * len(mesh.faces)) < 0.1 * 40 * len(mesh.faces)
    assert set(np.unique(cloud.labels)) == set(np.unique(mesh.face_labels))
    relabeled = sc.label_faces(mesh.vertices, mesh.faces, cloud.points, cloud.labels)
    agree = np.mean(relabeled == mesh.face_labels)
    assert agree > 0.95, agree
