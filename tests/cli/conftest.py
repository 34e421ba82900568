"""Fixtures for the command-line tests: the built executable and small valid inputs.

The build directory is $SEMCOLLAPSE_BUILD (default: <repo>/build); the tests
skip when <build>/bin/semcollapse is absent.
"""
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

from cli_support import REPO, grid_mesh, grid_points, write_ply


@pytest.fixture(scope="session")
def executable():
    build = Path(os.environ.get("SEMCOLLAPSE_BUILD", REPO / "build"))
    exe = build / "bin" / "semcollapse"
    if not exe.is_file():
        pytest.skip(f"{exe} not found: build the 'semcollapse' target, or set SEMCOLLAPSE_BUILD to the build directory")
    return exe


@pytest.fixture(scope="session")
def semcollapse(executable):
    """Runs the tool: semcollapse("simplify", ...) -> CompletedProcess (text)."""
    def run(*args, timeout=300):
        return subprocess.run([str(executable), *map(str, args)], capture_output=True, text=True, timeout=timeout)
    return run


@pytest.fixture
def small_inputs(tmp_path):
    """A valid small mesh and labeled cloud: (mesh path, points path)."""
    vertices, faces = grid_mesh()
    points, labels = grid_points()
    return (write_ply(tmp_path / "mesh.ply", vertices, faces),
            write_ply(tmp_path / "points.ply", points, vertex_properties={"label": labels}))


@pytest.fixture
def three_classes(tmp_path):
    """A 10 m grid and points labeled 3, 4 and 5 (ASPRS low, medium, high vegetation) in thirds, 6 beyond."""
    vertices, faces = grid_mesh()
    rng = np.random.default_rng(5)
    points = np.column_stack([rng.uniform(0, 10, (3000, 2)), np.zeros(3000)])
    labels = np.select([points[:, 0] < 2, points[:, 0] < 4, points[:, 0] < 6], [3, 4, 5], 6)
    return (write_ply(tmp_path / "mesh.ply", vertices, faces),
            write_ply(tmp_path / "points.ply", points, vertex_properties={"label": labels}))

