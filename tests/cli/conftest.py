"""Fixtures for the command-line tests: the built executable and small valid inputs.

The build directory is $SEMCOLLAPSE_BUILD (default: <repo>/build); the tests
skip when <build>/bin/semcollapse is absent.
"""
import os
import subprocess
from pathlib import Path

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
