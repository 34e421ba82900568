"""Tiled runs: readers, the weld, and the same result on any Dask cluster."""
from __future__ import annotations

import os
import signal
import struct

import numpy as np
import pytest
from distributed import Client

import semcollapse as sc
from semcollapse._mapped import map_mesh, map_points
from semcollapse._tiles_grid import _Grid, _point_cells
from semcollapse._tiles_job import _run_tile, _TileJob
from semcollapse._tiles_pass import _clashing_tiles
from semcollapse._tiles_weld import _fans, _TilePiece, _weld
from tiled_scene import RATIO, TILE_SIZE


def edge_counts(faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unique undirected edges (k, 2) and how many faces use each."""
    pairs = np.sort(faces[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1)
    return np.unique(pairs, axis=0, return_counts=True)


def assert_same(a: sc.TiledResult, b: sc.TiledResult) -> None:
    assert np.array_equal(a.vertices, b.vertices)
    assert np.array_equal(a.faces, b.faces)
    assert np.array_equal(a.face_labels, b.face_labels)
    assert np.array_equal(a.face_instances, b.face_instances)
    assert np.array_equal(a.face_label_share, b.face_label_share, equal_nan=True)
    assert np.array_equal(a.face_point_counts, b.face_point_counts)


def squared_distances(points: np.ndarray, a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """(n, m) squared distance of each point to each triangle (a, b, c: (m, 3) corners): the plane's
    distance where the point projects inside the triangle, else the nearest of its three edges'."""
    normal = np.cross(b - a, c - a)
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    offset = points[:, None] - a
    height = (offset * normal).sum(-1)
    foot = offset - height[..., None] * normal
    inside = np.ones(height.shape, bool)
    for start, end in ((a, b), (b, c), (c, a)):  # the foot lies on the inner side of every edge
        inside &= (np.cross(end - start, foot + a - start) * normal).sum(-1) >= 0
    edge = np.full(height.shape, np.inf)
    for start, end in ((a, b), (b, c), (c, a)):
        along, rel = end - start, points[:, None] - start
        t = np.clip((rel * along).sum(-1) / (along * along).sum(-1), 0, 1)
        edge = np.minimum(edge, ((rel - t[..., None] * along) ** 2).sum(-1))
    return np.where(inside, height ** 2, edge)


def nearest_faces(vertices: np.ndarray, faces: np.ndarray, points: np.ndarray,
                  chunk: int = 256) -> tuple[np.ndarray, np.ndarray]:
    """The face nearest to each point, by brute force, and which faces tie with another for a point
    (a point nearest to an edge or a corner: which face takes it is the association's choice)."""
    origin = vertices.min(axis=0)  # distances of coordinates near the origin keep their precision
    a, b, c = (vertices[faces[:, k]] - origin for k in range(3))
    nearest = np.empty(len(points), np.int64)
    tied = np.zeros(len(faces), bool)
    for start in range(0, len(points), chunk):
        distances = squared_distances(points[start:start + chunk] - origin, a, b, c)
        nearest[start:start + chunk] = distances.argmin(axis=1)
        # Ties are equal to rounding (below 1e-15 m2 on the test city), other gaps above 1e-9 m2.
        near = distances <= distances.min(axis=1, keepdims=True) + 1e-12
        tied |= near[near.sum(axis=1) > 1].any(axis=0)
    return nearest, tied


# ------------------------------------------------------------------ readers

def test_mapped_mesh_and_ply_points_match_the_core_readers(city):
    mesh, points = map_mesh(str(city[0])), map_points(str(city[1]))
    core_mesh, core_points = sc.read_mesh(city[0]), sc.read_points(city[1])
    assert np.array_equal(mesh.vertices, core_mesh.vertices) and np.array_equal(mesh.faces, core_mesh.faces)
    every = np.arange(points.count)
    assert np.array_equal(points.xyz(every), core_points.points)
    assert np.array_equal(points.labels(every), core_points.labels)
    assert np.array_equal(points.instances(every), core_points.instances)


def test_mapped_las_matches_the_core_reader(tmp_path):
    rng = np.random.default_rng(3)
    xyz = rng.uniform(0, 50, (200, 3)) + [650000, 6860000, 100]
    classes = rng.integers(0, 32, 200)
    scale, offset = 0.001, xyz.min(axis=0)
    header = b"LASF" + struct.pack("<HH16sBB32s32sHHHIIBHI5I", 0, 0, bytes(16), 1, 2, b"test", b"semcollapse tests",
                                   1, 2024, 227, 227, 0, 0, 20, len(xyz), len(xyz), 0, 0, 0, 0)
    header += struct.pack("<3d3d", scale, scale, scale, *offset) + struct.pack("<6d", *[0.0] * 6)
    # Class byte with flags in its top bits: both readers keep the low 5 bits, and leave out the
    # points flagged withheld (0x80).
    withheld = np.arange(200) % 4 == 0
    records = b"".join(struct.pack("<iiiHBBbBH", *np.round((p - offset) / scale).astype(int), 0, 1,
                                   int(c) | (0xC0 if w else 0x40), 0, 0, 0) for p, c, w in zip(xyz, classes, withheld))
    path = tmp_path / "cloud.las"
    path.write_bytes(header + records)
    # And both leave out the points of noise classes: ASPRS 7 and 18 by default, or those named.
    for noise_labels in [(7, 18), (3, 31)]:
        mapped, core = map_points(str(path), noise_labels), sc.read_points(path, noise_labels=noise_labels)
        if noise_labels == (7, 18):
            assert np.array_equal(map_points(str(path)).kept(), mapped.kept())
            assert np.array_equal(sc.read_points(path).labels, core.labels)
        noise = np.isin(classes, noise_labels)
        kept = mapped.kept()
        assert np.array_equal(kept, np.flatnonzero(~withheld & ~noise)) and core.withheld == 50
        assert core.noise == {c: np.count_nonzero(~withheld & (classes == c)) for c in noise_labels}
        assert all(core.noise.values())
        assert np.array_equal(mapped.xyz(kept), core.points)
        assert np.array_equal(mapped.labels(kept), core.labels) and np.array_equal(core.labels, classes[kept])
        cells = _point_cells(mapped, _Grid.over(xyz.min(axis=0), xyz.max(axis=0), 20.0, 0.0))
        assert np.array_equal(np.flatnonzero(cells >= 0), kept)  # no tile takes a point left out


def test_ascii_ply_is_refused_with_a_clear_message(tmp_path):
    path = tmp_path / "mesh.ply"
    path.write_text("ply\nformat ascii 1.0\nelement vertex 0\nend_header\n")
    with pytest.raises(ValueError, match="binary PLY"):
        map_mesh(str(path))


def test_fans_split_a_vertex_whose_faces_meet_only_there():
    # Two triangles sharing vertex 0 and no edge (a bow tie), and a third joined to the first by an edge.
    faces = np.array([[0, 1, 2], [0, 3, 4], [0, 2, 5]])
    fan = _fans(faces).reshape(-1, 3)
    assert fan[0, 0] == fan[2, 0] != fan[1, 0]  # vertex 0: one fan with faces 0 and 2, another with face 1
    assert fan[0, 2] == fan[2, 1]                # vertex 2, shared by faces 0 and 2 along an edge


# ------------------------------------------------------------------ the weld

def tile_with_edge(shift):
    """A tile of two faces on both sides of the edge between shared vertices 10 and 11."""
    vertices = np.array([[0, 0, 0], [1, 0, 0], [0.5, 1 + shift, 0], [0.5, -1 - shift, 0]], float)
    return _TilePiece(vertices=vertices, faces=np.array([[0, 1, 2], [1, 0, 3]]), labels=np.zeros(2, np.int32),
                      instances=None, label_share=np.array([1.0, np.nan], np.float32),
                      point_counts=np.array([3 + shift, 0], np.int32), source=np.array([10, 11, -1, -1]))


def test_weld_joins_shared_vertices_and_finds_tiles_whose_edges_clash():
    tiles = [tile_with_edge(0), tile_with_edge(1)]
    welded = _weld(tiles)
    assert len(welded.vertices) == 6 and len(welded.faces) == 4  # 10 and 11 once each
    # The confidence follows the faces, tile by tile.
    assert np.array_equal(welded.point_counts, [3, 0, 4, 0])
    assert np.array_equal(welded.label_share, [1, np.nan, 1, np.nan], equal_nan=True)
    assert _clashing_tiles(welded, tiles, 2) == [1]   # the edge 10-11 has four faces: one tile runs again
    assert _clashing_tiles(welded, tiles, 1) == [0]   # tile 1 is kept as it is: tile 0 runs again
    single = _weld(tiles[:1])
    assert _clashing_tiles(single, tiles[:1], 1) == []


def test_the_core_weld_refuses_ids_that_are_not_one_per_vertex_and_an_unknown_order():
    vertices, faces = np.eye(3), np.array([[0, 1, 2]], np.int32)
    with pytest.raises(ValueError, match="2 vertex ids for 3 vertices"):
        sc._core.weld_by_id(vertices, faces, np.array([0, 0], np.int64), "shared_first")
    with pytest.raises(ValueError, match="order must be"):
        sc._core.weld_by_id(vertices, faces, np.array([0, 0, 1], np.int64), "sorted")
    welded = sc._core.weld_by_id(vertices, faces, np.array([5, -1, 5], np.int64), "shared_first")
    assert welded["new_index"].tolist() == [0, 1, 0] and welded["faces"].tolist() == [[0, 1, 0]]


def test_a_tile_without_points_stays_as_it_is_unlabeled_and_without_confidence():
    vertices = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], float)
    faces = np.array([[0, 1, 2], [0, 2, 3]], np.int32)
    job = _TileJob(vertices=vertices, faces=faces, halo_faces=0, vertex_ids=np.arange(4),
                   locked=np.array([True, True, False, False]), points=np.empty((0, 3)),
                   labels=np.empty(0, np.int32), instances=None, params=sc.Params().as_dict(),
                   pass_number=1, column=0, row=0, ring=False)
    tile = _run_tile(job)
    assert len(tile.faces) == 2 and tile.stats.stop_reason == "no points"
    assert np.all(tile.labels == sc.Params().unknown_label)
    assert np.all(np.isnan(tile.label_share)) and np.array_equal(tile.point_counts, [0, 0])


def test_tiled_result_is_one_seamless_manifold_mesh(local_run, local_out, city):
    mesh = sc.read_mesh(city[0])
    result = local_run
    edges, counts = edge_counts(result.faces)
    assert counts.max() == 2                     # manifold: no edge has more than two faces
    # No crack: every border edge lies on the input's outer border (x or y at the bounding box).
    lo, hi = mesh.vertices[:, :2].min(axis=0), mesh.vertices[:, :2].max(axis=0)
    ends = result.vertices[edges[counts == 1]][:, :, :2]
    on_outer = (np.isclose(ends, lo, atol=1e-9) | np.isclose(ends, hi, atol=1e-9)).any(axis=2)
    assert on_outer.all()
    # No duplicate vertex, on the seams or anywhere.
    assert len(np.unique(result.vertices, axis=0)) == len(result.vertices)
    # Every vertex is used.
    assert len(np.unique(result.faces)) == len(result.vertices)
    # Both passes ran over several tiles, and the result has about the asked share of faces.
    passes = [t.pass_number for t in result.tiles]
    assert passes.count(1) == 9 and passes.count(2) > 1
    assert abs(len(result.faces) / len(mesh.faces) - RATIO) < 0.2 * RATIO
    # The file holds the same mesh.
    written = sc.read_mesh(local_out)
    assert np.array_equal(written.faces, result.faces) and np.array_equal(written.vertices, result.vertices)


def test_tiled_confidence_is_that_of_the_whole_cloud(local_run, local_out, city):
    cloud = sc.read_points(city[1])
    result = local_run
    shares, counts = result.face_label_share, result.face_point_counts
    assert shares.dtype == np.float32 and shares.shape == (len(result.faces),)
    assert counts.dtype == np.int32 and counts.shape == (len(result.faces),)
    assert np.array_equal(np.isnan(shares), counts == 0)
    held = counts > 0
    assert np.all((shares[held] >= 0) & (shares[held] <= 1))
    # Each face's points are those its tile (with its halo) put nearest to it. The faces pass 2
    # leaves keep pass 1's counts, computed beside the band faces pass 2 then simplifies again:
    # a point at a band's edge can count for a kept face and for a band face (or for neither).
    # Measured: 13,073 for 12,800 points (+2.1 %), the excess on faces 2-6 m from a pass-1 cut
    # (the bands are 3 m wide).
    assert len(cloud.points) <= counts.sum() <= 1.04 * len(cloud.points)
    # Against each face's nearest points among all the points, on the welded mesh (the faces a
    # point is equally near to left out: 96 of 1,402): measured, the counts of 97.6 % of the other
    # faces agree (the rest at the bands' edges), the shares of 98.7 %.
    nearest, tied = nearest_faces(result.vertices, result.faces, cloud.points)
    whole = np.bincount(nearest, minlength=len(result.faces))
    agreeing = np.bincount(nearest, weights=cloud.labels == result.face_labels[nearest], minlength=len(result.faces))
    with np.errstate(invalid="ignore"):
        whole_shares = (agreeing / whole).astype(np.float32)
    assert np.mean((whole == counts)[~tied]) >= 0.95
    assert np.mean(np.isclose(whole_shares, shares, atol=1e-6, equal_nan=True)[~tied]) >= 0.97
    # The file holds them too.
    written = sc.read_mesh(local_out)
    assert np.array_equal(written.face_point_counts, counts)
    assert np.array_equal(written.face_label_share, shares, equal_nan=True)


# ------------------------------------------------------------------ Dask clusters


def test_real_scheduler_and_workers_give_the_local_result(dask_cluster, city, local_run, tmp_path):
    scheduler_file, _ = dask_cluster
    with Client(scheduler_file=str(scheduler_file), timeout=60) as client:
        client.wait_for_workers(2, timeout=60)
        result = sc.simplify_tiled(*city, tmp_path / "result.ply", tile_size=TILE_SIZE, target_ratio=RATIO,
                                   client=client)
        assert len(client.scheduler_info()["workers"]) == 2
    assert_same(result, local_run)


def test_a_killed_worker_does_not_change_the_result(dask_cluster, city, local_run, tmp_path):
    scheduler_file, workers = dask_cluster
    victim = workers[1]

    def kill_after_the_first_tile(done, total, eta):
        if done == 1:
            os.kill(victim.pid, signal.SIGKILL)

    with Client(scheduler_file=str(scheduler_file), timeout=60) as client:
        client.wait_for_workers(2, timeout=60)
        result = sc.simplify_tiled(*city, tmp_path / "result.ply", tile_size=TILE_SIZE, target_ratio=RATIO,
                                   client=client, progress=kill_after_the_first_tile)
        assert victim.wait(timeout=10) == -signal.SIGKILL
        assert len(client.scheduler_info()["workers"]) == 1
    assert_same(result, local_run)
