"""Real data of ../shared/datasets/real/ through the command a user runs (skipped when it is absent).

Whole tiles and the complete method on them belong to benchmarks/real.py; here: the SUM crop (small),
the IGN tiles from their LAS/LAZ alone, b9's partly labeled cloud, and the 3DBAG block's repair and
weld, geometry-only.
"""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

import semcollapse as sc


@pytest.fixture(scope="module")
def real(datasets: Path) -> Path:
    return datasets / "real"


def run(cli, *args):
    result = subprocess.run([str(cli), *map(str, args)], capture_output=True, text=True, timeout=900)
    assert result.returncode == 0, result.stderr
    return result.stdout


def wrong_percent(mesh, cloud, result):
    return sc.evaluate(mesh.vertices, mesh.faces, cloud.points, cloud.labels, result.vertices, result.faces,
                       result.face_labels).wrong_point_percent


# ------------------------------------------------------------------ SUM: the paper's third case


@pytest.fixture(scope="module")
def sum_crop(real):
    path = real / "sum_crop" / "tiny_test_c.ply"
    if not path.is_file():
        pytest.skip(f"{path} is absent")
    return path


@pytest.fixture(scope="module")
def trimesh_cloud(sum_crop, tmp_path_factory):
    """The scoring cloud: sampled evenly on the faces by trimesh (20 per face, seed 1), labels from the faces."""
    trimesh = pytest.importorskip("trimesh")
    mesh = sc.read_mesh(sum_crop)
    surface = trimesh.Trimesh(mesh.vertices, mesh.faces, process=False)
    points, face = trimesh.sample.sample_surface_even(surface, 20 * len(mesh.faces), seed=1)
    path = tmp_path_factory.mktemp("sum") / "sum_trimesh.ply"
    sc.write_points(path, points, mesh.face_labels[face])
    return path


def test_sum_crop_from_its_labeled_mesh_alone(cli, sum_crop, trimesh_cloud, tmp_path):
    mesh, scoring = sc.read_mesh(sum_crop), sc.read_points(trimesh_cloud)
    # The one command: the mesh alone, a cloud sampled on its faces by the run.
    out = tmp_path / "alone.ply"
    summary = run(cli, "simplify", sum_crop, "-o", out, "--ratio", 0.25, "--no-metrics", "--threads", 1)
    assert re.search(r"points:\s+\d+ sampled on the labeled faces", summary)
    labels = sc.read_mesh(out).face_labels
    assert set(np.unique(labels)) <= {-1, 1, 2, 3} and np.mean(labels == -1) < 0.02  # -1: unknown
    # Its figures, scored against the independent cloud, over five sampling seeds (the median:
    # which few boundary points end up wrong changes from seed to seed).
    geometry_only = sc.simplify(mesh.vertices, mesh.faces, scoring.points, scoring.labels, target_ratio=0.1,
                                params=sc.Params.preset("without_point_cloud"))
    for ratio, bound in ((0.25, 0.05), (0.1, 0.25 * wrong_percent(mesh, scoring, geometry_only))):
        wrong = []
        for seed in range(1, 6):
            cloud = sc.sample_faces(mesh.vertices, mesh.faces, mesh.face_labels, seed=seed)
            result = sc.simplify(mesh.vertices, mesh.faces, cloud.points, cloud.labels, target_ratio=ratio)
            wrong.append(wrong_percent(mesh, scoring, result))
        print(f"SUM crop alone at {ratio}: wrong points {np.round(wrong, 3)} %, bound {bound:.3f} %")
        assert np.median(wrong) <= bound


def test_sum_crop_with_a_cloud(cli, sum_crop, trimesh_cloud, tmp_path):
    mesh, cloud = sc.read_mesh(sum_crop), sc.read_points(trimesh_cloud)
    figures = {}
    for name, preset in (("complete", []), ("geometry-only", ["--preset", "without_point_cloud"])):
        for ratio in (0.25, 0.1):
            out = tmp_path / f"{name}_{ratio}.ply"
            run(cli, "simplify", sum_crop, trimesh_cloud, "-o", out, "--ratio", ratio, "--quiet", *preset)
            figures[name, ratio] = wrong_percent(mesh, cloud, sc.read_mesh(out))
    print(f"SUM crop with the trimesh cloud, wrong points: {figures}")
    assert figures["complete", 0.25] <= 0.05 < figures["geometry-only", 0.25]
    assert figures["complete", 0.1] <= 0.25 * figures["geometry-only", 0.1]


# ------------------------------------------------------------------ IGN LiDAR HD: the cloud alone


@pytest.fixture(scope="module")
def ign_laz(real):
    path = real / "ign_building_50m.laz"
    if not path.is_file():
        pytest.skip(f"{path} is absent")
    return path


def test_ign_laz_tile_mesh_then_simplify_is_the_one_command(cli, ign_laz, tmp_path):
    tin, two_steps, one_command = tmp_path / "tin.ply", tmp_path / "two.ply", tmp_path / "one.ply"
    run(cli, "mesh", ign_laz, "-o", tin, "--cell", 0.5, "--quiet")
    options = ["--ratio", 0.1, "--preset", "without_point_cloud", "--quiet", "--threads", 1]
    run(cli, "simplify", tin, ign_laz, "-o", two_steps, *options)
    run(cli, "simplify", ign_laz, "--mesh-from-points", 0.5, "-o", one_command, *options)
    assert two_steps.read_bytes() == one_command.read_bytes()
    result, faces = sc.read_mesh(one_command), len(sc.read_mesh(tin).faces)
    assert abs(len(result.faces) - 0.1 * faces) <= 0.01 * faces
    assert result.vertices[:, 1].min() > 6.4e6  # Lambert-93 northings, kept in doubles
    assert set(np.unique(result.face_labels)) <= {-1, 1, 2, 3, 4, 5, 6}  # -1: unknown


@pytest.mark.parametrize("name", ["ign_myria3d_100x62m.las", "ign_water_50m.laz"])
def test_ign_tile_crop_complete_method_from_the_cloud_alone(cli, real, name, tmp_path):
    path = real / name
    if not path.is_file():
        pytest.skip(f"{path} is absent")
    cloud = sc.read_points(path)
    lo = cloud.points.min(axis=0)
    inside = ((cloud.points[:, :2] >= lo[:2]) & (cloud.points[:, :2] < lo[:2] + 20)).all(axis=1)
    crop = tmp_path / "crop.ply"
    sc.write_points(crop, cloud.points[inside], cloud.labels[inside])
    out = tmp_path / "out.ply"
    summary = run(cli, "simplify", crop, "--mesh-from-points", 0.5, "-o", out, "--ratio", 0.1, "--threads", 1)
    metrics = dict(re.findall(r"^  (wrong points \(%\)|non-manifold edges)\s+(\S+)$", summary, re.M))
    print(f"{name}, 20 m crop: {inside.sum()} points; {summary.splitlines()[-18:]}")
    assert metrics["non-manifold edges"] == "0" and float(metrics["wrong points (%)"]) < 50
    assert sc.read_mesh(out).face_labels is not None


# ------------------------------------------------------------------ CGAL's b9: a partly labeled cloud


def test_b9_unlabeled_training_points_shape_the_mesh_but_are_not_scored(real):
    mesh_path, training = real / "cgal_b9" / "b9_mesh.off", real / "cgal_b9" / "b9_training.ply"
    if not training.is_file():
        pytest.skip(f"{training} is absent")
    mesh, cloud = sc.read_mesh(mesh_path), sc.read_points(training)
    points = cloud.points - np.array([596693.5, 243676.0, 85.3436])  # its georeference, off the mesh's frame
    unlabeled = cloud.labels == -1
    assert unlabeled.mean() > 0.85  # 19,853 of 22,300 (the datasets' README)
    run = sc.simplify(mesh.vertices, mesh.faces, points, cloud.labels, target_ratio=0.1)
    labeled_only = sc.simplify(mesh.vertices, mesh.faces, points[~unlabeled], cloud.labels[~unlabeled],
                               target_ratio=0.1)
    assert set(np.unique(run.face_labels)) <= {0, 1, 2, -1}
    assert not np.array_equal(run.vertices, labeled_only.vertices)  # the unlabeled points weigh in Cg
    scores = [sc.evaluate(mesh.vertices, mesh.faces, p, l, run.vertices, run.faces, run.face_labels)
              for p, l in [(points, cloud.labels), (points[~unlabeled], cloud.labels[~unlabeled])]]
    assert scores[0].wrong_point_percent == scores[1].wrong_point_percent < 1
    geometry_only = sc.simplify(mesh.vertices, mesh.faces, points, cloud.labels, target_ratio=0.1,
                                params=sc.Params.preset("without_point_cloud"))
    distance = sc.evaluate(mesh.vertices, mesh.faces, points, cloud.labels, geometry_only.vertices,
                           geometry_only.faces, geometry_only.face_labels).mean_distance
    assert scores[0].mean_distance < 1.2 * distance  # 1.03x measured; 2.8x when they weighed in C_s


# ------------------------------------------------------------------ 3DBAG: a defective city model


def edge_faces(position, faces):
    """{(position, position): face count} of a mesh's edges: the weld's view. position: an id per
    vertex, the same for the same coordinates (in every mesh compared)."""
    ends = np.sort(position[faces[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2)], axis=1)
    keys, counts = np.unique(ends, axis=0, return_counts=True)
    return {(a, b): n for (a, b), n in zip(keys.tolist(), counts.tolist())}


def border_loops(edges):
    parent = {}

    def find(x):
        while parent.setdefault(x, x) != x:
            x = parent[x]
        return x

    border = [key for key, n in edges.items() if n == 1]
    for a, b in border:
        parent[find(a)] = find(b)
    return len({find(a) for a, _ in border})


def test_3dbag_repaired_simplified_and_welded_back(cli, real, tmp_path):
    path = real / "3dbag_gelderseplein.obj"
    if not path.is_file():
        pytest.skip(f"{path} is absent")
    out = tmp_path / "bag.ply"
    summary = run(cli, "simplify", path, "-o", out, "--ratio", 0.1, "--boundaries", "instance", "--preset",
                  "without_point_cloud", "--no-metrics", "--threads", 1)
    assert "merged 1176 duplicate faces" in summary
    assert "split 1041 non-manifold edges and 55 bow-tie vertices" in summary
    mesh, result = sc.read_mesh(path), sc.read_mesh(out)
    merged = mesh.faces[np.sort(np.unique(np.sort(mesh.faces, axis=1), axis=0, return_index=True)[1])]
    _, position = np.unique(np.vstack([mesh.vertices, result.vertices]), axis=0, return_inverse=True)
    position = position.ravel()
    before = edge_faces(position[:len(mesh.vertices)], merged)
    after = edge_faces(position[len(mesh.vertices):], result.faces)
    crowded = {key for key, n in before.items() if n > 2}
    assert len(crowded) == 1041
    assert {key for key, n in after.items() if n > 2} == crowded  # every one welded back, no new one
    assert border_loops(after) <= border_loops(before) == 17
    # The instances that own a face once the duplicates are merged (into the first one's instance).
    owners = set(np.unique(mesh.face_instances[np.unique(np.sort(mesh.faces, axis=1), axis=0,
                                                         return_index=True)[1]]).tolist())
    kept = set(np.unique(result.face_instances).tolist()) - {-1}
    assert kept <= owners and len(kept) >= 0.9 * len(owners)
    print(f"3DBAG: {len(mesh.faces)} -> {len(result.faces)} faces; {summary}")
    assert len(result.faces) < 0.2 * len(mesh.faces)
