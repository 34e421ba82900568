"""sc.read_mesh on every format, each file converted from one labeled mesh: OBJ, OFF and STL
written by an independent writer (trimesh; the labeled OBJ by hand, as trimesh merges materials that
differ by name only), glb by the project's own write_gltf. Each must read back as the PLY does:
exactly for OBJ and OFF, within float32 for STL and glb."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import semcollapse as sc

trimesh = pytest.importorskip("trimesh")

REAL = Path(__file__).resolve().parents[3] / "shared" / "datasets" / "real"
GROUND, BUILDING = 2, 6


def lambert_grid(nx: int = 6, ny: int = 4):
    """A grid at Lambert-93 coordinates (decimal values: each the double nearest its text), ground on
    the left half, two building instances on the right."""
    vertices = np.array([[float(f"{651234.25 + 1.5 * i:.2f}"), float(f"{6617114.73 + 1.25 * j:.2f}"),
                          float(f"{35.5 + 0.125 * i * (j % 2):.3f}")] for i in range(nx) for j in range(ny)])
    faces, labels, instances = [], [], []
    for i in range(nx - 1):
        for j in range(ny - 1):
            a = i * ny + j
            faces += [[a, a + ny, a + ny + 1], [a, a + ny + 1, a + 1]]
            building = i >= (nx - 1) // 2
            labels += [BUILDING if building else GROUND] * 2
            instances += [(0 if j < (ny - 1) // 2 else 1) if building else -1] * 2
    return vertices, np.array(faces, dtype=np.int32), np.array(labels, dtype=np.int32), np.array(instances, dtype=np.int32)


@pytest.fixture(scope="module")
def grid(tmp_path_factory):
    """The mesh, and what the project's PLY reader makes of it (doubles, labels, instances)."""
    vertices, faces, labels, instances = lambert_grid()
    path = tmp_path_factory.mktemp("grid") / "grid.ply"
    sc.write_mesh(path, vertices, faces, labels, face_instances=instances, classes=sc.ClassTable.asprs(),
                  double_precision=True)
    ply = sc.read_mesh(path)
    np.testing.assert_array_equal(ply.vertices, vertices)
    return ply


def labeled_obj(mesh: sc.Mesh, names: dict[int, str]) -> str:
    """OBJ text of the mesh: its vertices as repr() gives them, an `o` per instance run, a `usemtl`
    per class run, faces in the mesh's order."""
    lines = ["# written by hand", "mtllib absent.mtl"] + [f"v {x!r} {y!r} {z!r}" for x, y, z in mesh.vertices]
    material = instance = None
    for face, label, inst in zip(mesh.faces, mesh.face_labels, mesh.face_instances):
        if inst != instance:
            lines.append(f"o part_{inst}")
            instance = inst
        if label != material:
            lines.append(f"usemtl {names[label]}")
            material = label
        lines.append("f " + " ".join(str(v + 1) for v in face))
    return "\n".join(lines) + "\n"


def remap_to(reference: np.ndarray, vertices: np.ndarray, tolerance: np.ndarray) -> np.ndarray:
    """For each of `vertices`, the index of the reference vertex within `tolerance` (per vertex and
    axis) of it; fails unless there is exactly one."""
    index = []
    for v, tol in zip(vertices, tolerance):
        near = np.flatnonzero(np.all(np.abs(reference - v) <= tol, axis=1))
        assert len(near) == 1, f"{v}: {len(near)} reference vertices within {tol}"
        index.append(near[0])
    return np.array(index)


def float32_step(values: np.ndarray) -> np.ndarray:
    """The spacing of float32 at each value: how far storing it as float32 may move it, twice over."""
    return np.spacing(np.abs(values).astype(np.float32)).astype(np.float64)


def face_set(faces: np.ndarray, labels, instances) -> list:
    """Faces as rotations starting at their smallest vertex (winding kept), with label and instance, sorted."""
    rows = []
    for f, face in enumerate(faces):
        k = int(np.argmin(face))
        rows.append((tuple(np.roll(face, -k).tolist()), None if labels is None else int(labels[f]),
                     None if instances is None else int(instances[f])))
    return sorted(rows)


def test_obj_of_trimesh_reads_exactly(grid, tmp_path):
    path = tmp_path / "grid.obj"
    path.write_text(trimesh.exchange.obj.export_obj(trimesh.Trimesh(grid.vertices, grid.faces, process=False)))
    mesh = sc.read_mesh(path)
    assert mesh.format == "OBJ" and mesh.double_precision
    np.testing.assert_array_equal(mesh.vertices, grid.vertices)  # bit for bit: 6617114.73 stays itself
    np.testing.assert_array_equal(mesh.faces, grid.faces)
    assert mesh.face_labels is None and mesh.face_instances is None


def test_labeled_obj_reads_like_the_ply(grid, tmp_path):
    path = tmp_path / "labeled.obj"
    path.write_text(labeled_obj(grid, {GROUND: "Ground", BUILDING: "building"}))
    mesh = sc.read_mesh(path)
    np.testing.assert_array_equal(mesh.vertices, grid.vertices)
    np.testing.assert_array_equal(mesh.faces, grid.faces)
    np.testing.assert_array_equal(mesh.face_labels, grid.face_labels)  # ASPRS names, any case
    # Instances: one per `o` statement in order, where the PLY has -1 for the ground.
    runs = np.cumsum(np.r_[True, grid.face_instances[1:] != grid.face_instances[:-1]]) - 1
    np.testing.assert_array_equal(mesh.face_instances, runs)
    assert mesh.added_classes == {} and mesh.classes.lookup(BUILDING)[0] == "building"


def test_obj_material_names_through_the_class_table(grid, tmp_path):
    path = tmp_path / "named.obj"
    path.write_text(labeled_obj(grid, {GROUND: "TerrainSurface", BUILDING: "RoofSurface"}))
    mesh = sc.read_mesh(path)  # ASPRS lacks both: new ids above its last, reported
    assert mesh.added_classes == {"TerrainSurface": 19, "RoofSurface": 20}
    assert set(mesh.face_labels.tolist()) == {19, 20}
    assert mesh.classes.lookup(20)[0] == "RoofSurface"
    table = tmp_path / "classes.json"
    table.write_text(json.dumps([{"id": 1, "name": "terrain", "color": [170, 85, 0], "materials": ["terrain_surface"]},
                                 {"id": 3, "name": "roof", "color": "#ff0000", "materials": ["Roof Surface"]}]))
    mesh = sc.read_mesh(path, classes=sc.ClassTable.from_json(table))
    np.testing.assert_array_equal(mesh.face_labels, np.where(grid.face_labels == GROUND, 1, 3))
    assert mesh.added_classes == {}
    with pytest.raises(TypeError):
        sc.read_mesh(path, classes="asprs")


def test_off_of_trimesh_reads_exactly(grid, tmp_path):
    path = tmp_path / "grid.off"
    path.write_text(trimesh.exchange.off.export_off(trimesh.Trimesh(grid.vertices, grid.faces, process=False)))
    mesh = sc.read_mesh(path)
    assert mesh.format == "OFF"
    np.testing.assert_array_equal(mesh.vertices, grid.vertices)
    np.testing.assert_array_equal(mesh.faces, grid.faces)
    assert mesh.face_labels is None


@pytest.mark.parametrize("kind", ["binary", "ascii"])
def test_stl_of_trimesh_reads_within_float32(grid, tmp_path, kind):
    path = tmp_path / f"grid_{kind}.stl"
    m = trimesh.Trimesh(grid.vertices, grid.faces, process=False)
    path.write_bytes(trimesh.exchange.stl.export_stl(m) if kind == "binary" else
                     trimesh.exchange.stl.export_stl_ascii(m).encode())
    mesh = sc.read_mesh(path)
    assert mesh.format == "STL" and mesh.face_labels is None
    assert len(mesh.vertices) == len(grid.vertices), "corners at one position are one vertex"
    assert mesh.welded_corners == 3 * len(grid.faces) - len(grid.vertices)
    index = remap_to(grid.vertices, mesh.vertices, float32_step(mesh.vertices))
    np.testing.assert_array_equal(index[mesh.faces], grid.faces)


def test_glb_of_write_gltf_round_trips(grid, tmp_path):
    path = tmp_path / "grid.glb"
    sc.write_gltf(path, grid.vertices, grid.faces, grid.face_labels, grid.face_instances, classes=sc.ClassTable.asprs())
    mesh = sc.read_mesh(path)
    assert mesh.format == "glTF" and mesh.added_classes == {}
    assert len(mesh.vertices) == len(grid.vertices)
    # float32 around the origin write_gltf records: the error of the local coordinates' float32.
    origin = np.round((grid.vertices.min(axis=0) + grid.vertices.max(axis=0)) / 2)
    index = remap_to(grid.vertices, mesh.vertices, float32_step(mesh.vertices - origin))
    assert np.abs(mesh.vertices - grid.vertices[index]).max() < 1e-5
    assert face_set(index[mesh.faces], mesh.face_labels, mesh.face_instances) == \
        face_set(grid.faces, grid.face_labels, grid.face_instances)


def test_bad_files_raise_value_error_naming_the_file(tmp_path):
    for name, content in [("empty.obj", b""), ("bad.obj", b"v 0 0 0\nf 1 2 3\n"), ("short.stl", b"x" * 90),
                          ("nan.off", b"OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n"),
                          ("broken.glb", b"glTF\x02\x00\x00\x00")]:
        path = tmp_path / name
        path.write_bytes(content)
        with pytest.raises(ValueError, match=str(path)):
            sc.read_mesh(path)
    with pytest.raises(FileNotFoundError):
        sc.read_mesh(tmp_path / "absent.obj")


def test_real_3dbag_obj():
    path = REAL / "3dbag_gelderseplein.obj"
    if not path.is_file():
        pytest.skip(f"dataset not found: {path}")
    mesh = sc.read_mesh(path)
    assert (len(mesh.vertices), len(mesh.faces)) == (10903, 24348)
    assert len(np.unique(mesh.face_instances)) == 105 and mesh.face_labels is None
