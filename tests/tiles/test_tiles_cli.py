"""python3 -m semcollapse tiles: the result, the tiles folder, and one error line on bad input."""
from __future__ import annotations

import os
import re
import subprocess
import sys

import numpy as np
import pytest

import semcollapse as sc
from tiled_scene import BUILD, RATIO, TILE_SIZE


def tiles(*args, cwd=None):
    env = dict(os.environ, PYTHONPATH=str(BUILD / "python"))
    return subprocess.run([sys.executable, "-m", "semcollapse", "tiles", *map(str, args)], capture_output=True,
                          text=True, env=env, timeout=600, cwd=cwd)


def assert_one_error(result, code, fragment, out_dir):
    assert result.returncode == code, result.stderr
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("semcollapse: error: "), result.stderr
    assert fragment.lower() in lines[0].lower(), lines[0]
    assert list(out_dir.iterdir()) == []


def test_command_writes_the_local_result_and_its_tiles(city, local_run, tmp_path):
    out, folder = tmp_path / "city.ply", tmp_path / "tiles"
    result = tiles(*city, "-o", out, "--tile-size", TILE_SIZE, "--ratio", RATIO, "--workers", "2", "--tiles-dir",
                   folder)
    assert result.returncode == 0, result.stderr
    assert "dashboard at http" in result.stderr and re.search(r"tiles (\d+)/\1", result.stderr)
    written = sc.read_mesh(out)
    assert np.array_equal(written.faces, local_run.faces) and np.array_equal(written.face_labels, local_run.face_labels)
    pieces = [sc.read_mesh(path) for path in sorted(folder.glob("tile_*.ply"))]
    assert len(pieces) == 9 and sum(len(piece.faces) for piece in pieces) == len(local_run.faces)
    assert np.array_equal(written.face_point_counts, local_run.face_point_counts)
    assert sum(piece.face_point_counts.sum() for piece in pieces) == local_run.face_point_counts.sum()
    assert all(np.array_equal(np.isnan(piece.face_label_share), piece.face_point_counts == 0) for piece in pieces)


@pytest.mark.parametrize("case", ["missing mesh", "ascii mesh", "bad ratio", "no output folder"])
def test_bad_input_is_one_error_line_and_no_output(case, city, tmp_path):
    out_dir = tmp_path / "out"
    out_dir.mkdir()
    mesh, points, out, ratio, fragment = city[0], city[1], out_dir / "city.ply", RATIO, ""
    if case == "missing mesh":
        mesh, fragment = tmp_path / "absent.ply", "absent.ply"
    elif case == "ascii mesh":
        mesh, fragment = tmp_path / "ascii.ply", "binary PLY"
        mesh.write_text("ply\nformat ascii 1.0\nelement vertex 0\nend_header\n")
    elif case == "bad ratio":
        ratio, fragment = 0, "target_ratio"
    else:
        out, fragment = out_dir / "absent" / "city.ply", "folder does not exist"
    assert_one_error(tiles(mesh, points, "-o", out, "--ratio", ratio, "--workers", "1"), 1, fragment, out_dir)


def test_command_line_mistake_exits_2(city, tmp_path):
    out_dir = tmp_path / "out"
    out_dir.mkdir()
    assert_one_error(tiles(*city, "--ratio", RATIO), 2, "-o/--output", out_dir)


def test_native_help_names_the_tiles_command():
    exe = BUILD / "bin" / "semcollapse"
    if not exe.is_file():
        pytest.skip(f"{exe} not found: build the 'semcollapse' target")
    result = subprocess.run([str(exe), "--help"], capture_output=True, text=True, timeout=60)
    assert result.returncode == 0 and "python3 -m semcollapse tiles MESH POINTS" in result.stdout
