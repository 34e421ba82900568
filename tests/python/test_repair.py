"""Repair on read: a generated city carrying the defects of real city models (non-manifold edges,
bow-ties, flipped faces, duplicate and zero-area faces) simplifies in one command as the clean city
does, and its result keeps the input's topology where the repair cut it."""
import re
import subprocess
import sys

import numpy as np
import pytest

import semcollapse as sc

FINS, BOW_TIES, DUPLICATES, ZERO_AREA = 300, 20, 200, 50
FIN = 0.02  # m: the fins and bow-ties barely add surface, so both cities are scored alike


def edge_counts(faces):
    """{(a, b): number of faces} over the undirected edges of `faces`."""
    edges = np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
    unique, counts = np.unique(edges, axis=0, return_counts=True)
    return unique, counts


def border_loops(faces):
    """The number of closed chains the border edges (of one face) form."""
    edges, counts = edge_counts(faces)
    border = edges[counts == 1]
    parent = {v: v for v in np.unique(border)}

    def root(v):
        while parent[v] != v:
            parent[v] = parent[parent[v]]
            v = parent[v]
        return v
    for a, b in border:
        parent[root(a)] = root(b)
    return len({root(v) for v in parent})


def deduplicated(faces):
    """The faces without those repeating a corner and without repeats of the same three vertices."""
    faces = faces[(faces[:, 0] != faces[:, 1]) & (faces[:, 1] != faces[:, 2]) & (faces[:, 0] != faces[:, 2])]
    _, first = np.unique(np.sort(faces, axis=1), axis=0, return_index=True)
    return faces[np.sort(first)]


def with_defects(vertices, faces, seed=7):
    """The city with defects added: fins on interior edges (non-manifold edges), small triangles
    touching one vertex (bow-ties), a flipped block of faces, duplicate and zero-area faces;
    and the number of faces flipped."""
    rng = np.random.default_rng(seed)
    vertices, faces = list(vertices), [tuple(f) for f in faces]
    edges, counts = edge_counts(np.array(faces))
    interior = edges[counts == 2]
    for a, b in interior[rng.choice(len(interior), FINS, replace=False)]:
        vertices.append((vertices[a] + vertices[b]) / 2 + [0, 0, FIN])
        faces.append((a, b, len(vertices) - 1))
    for v in rng.choice(len(vertices), BOW_TIES, replace=False):
        vertices += [vertices[v] + [FIN, FIN / 3, FIN], vertices[v] + [FIN / 3, FIN, FIN]]
        faces.append((v, len(vertices) - 2, len(vertices) - 1))
    original = np.array(faces[:len(faces) - FINS - BOW_TIES])
    centres = np.array(vertices)[original].mean(axis=1)
    block = np.flatnonzero((centres[:, 0] < centres[:, 0].min() + 10) & (centres[:, 1] < centres[:, 1].min() + 10))
    for f in block:  # a flipped patch: its faces against their neighbours
        faces[f] = (faces[f][0], faces[f][2], faces[f][1])
    for f in rng.choice(len(original), DUPLICATES, replace=False):
        a, b, c = faces[f]
        faces.append((a, c, b) if f % 2 else (b, c, a))
    for a, b, _ in np.array(faces)[rng.choice(len(original), ZERO_AREA, replace=False)]:
        faces.append((a, b, a))  # a corner twice: a face of zero area, as exporters leave them
    return np.array(vertices), np.array(faces, np.int32), len(block)


@pytest.fixture(scope="module")
def city(repo_root, tmp_path_factory):
    folder = tmp_path_factory.mktemp("city")
    subprocess.run(["/usr/bin/python3", repo_root / "examples" / "make_city.py", "120", folder], check=True,
                   capture_output=True)
    return sc.read_mesh(folder / "city_mesh.ply"), sc.read_points(folder / "city_points.ply"), folder


def simplify(cli, mesh, points, out, edges):
    run = subprocess.run([cli, "simplify", mesh, points, "-o", out, "--edges", str(edges), "--no-metrics"],
                         capture_output=True, text=True, timeout=900)
    assert run.returncode == 0, run.stderr
    return run.stdout, sc.read_mesh(out)


def test_a_defective_city_simplifies_as_the_clean_one(cli, city, tmp_path):
    clean, cloud, folder = city
    vertices, faces, flipped = with_defects(clean.vertices, clean.faces)
    defective = tmp_path / "defective.ply"
    sc.write_mesh(defective, vertices, faces, None, double_precision=True)
    edges = len(edge_counts(clean.faces)[0]) // 5

    _, clean_result = simplify(cli, folder / "city_mesh.ply", folder / "city_points.ply", tmp_path / "a.ply", edges)
    summary, result = simplify(cli, defective, folder / "city_points.ply", tmp_path / "b.ply", edges)

    report = re.search(r"^repaired: +(.*)$", summary, re.M)[1]
    assert f"merged {DUPLICATES} duplicate faces" in report and f"dropped {ZERO_AREA} zero-area faces" in report
    assert f"split {FINS} non-manifold edges and {BOW_TIES} bow-tie vertices" in report
    assert f"flipped {flipped} faces" in report
    # The edge count asked for (a collapse removes two or three edges: both stop within one of it);
    # the input's non-manifold edges welded back, and no crack or hole: the border chains are the
    # input's (the city's outline, the fins' and bow-ties' free edges).
    for mesh in (clean_result, result):
        assert edges - 2 <= len(edge_counts(mesh.faces)[0]) <= edges
    counts = edge_counts(result.faces)[1]
    assert np.count_nonzero(counts > 2) == np.count_nonzero(edge_counts(deduplicated(faces))[1] > 2) == FINS
    assert border_loops(result.faces) == border_loops(deduplicated(faces))
    # Scored against the clean city and its cloud, within 1.2x of the clean city's result.
    scores = [sc.evaluate(clean.vertices, clean.faces, cloud.points, cloud.labels, r.vertices, r.faces,
                          r.face_labels) for r in (clean_result, result)]
    assert scores[1].wrong_point_percent <= 1.2 * scores[0].wrong_point_percent
    assert scores[1].mean_distance <= 1.2 * scores[0].mean_distance


def test_no_repair_refuses_what_repair_mends(city):
    clean, cloud, _ = city
    vertices, faces, _ = with_defects(clean.vertices, clean.faces)
    with pytest.raises(ValueError, match="not manifold|repeats a vertex"):
        sc.simplify(vertices, faces, cloud.points, cloud.labels, target_ratio=0.5,
                    params=sc.Params(repair=False))


def test_a_clean_mesh_is_not_repaired(city):
    clean, cloud, _ = city
    result = sc.simplify(clean.vertices, clean.faces, cloud.points, cloud.labels, target_ratio=0.5)
    assert result.stats.repaired == ""
