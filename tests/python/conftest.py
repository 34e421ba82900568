"""Fixtures of the semcollapse Python tests.

The package is imported from a build tree: $SEMCOLLAPSE_BUILD (default <repo>/build),
built with `cmake --build BUILD --target _core`; the CLI tests also need
`--target semcollapse`.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import numpy as np
import pytest

from scenes import Scene, make_plane

REPO = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("SEMCOLLAPSE_BUILD", REPO / "build")).resolve()
sys.path.insert(0, str(BUILD / "python"))

try:
    import semcollapse as sc
except ImportError as error:
    raise ImportError(f"semcollapse does not import from {BUILD / 'python'} ({error}): build it with "
                      f"`cmake --build {BUILD} --target _core` or point SEMCOLLAPSE_BUILD at a build tree") from error


@pytest.fixture(scope="session")
def repo_root() -> Path:
    return REPO


@pytest.fixture(scope="session")
def build_dir() -> Path:
    return BUILD


@pytest.fixture(scope="session")
def cli() -> Path:
    """The semcollapse executable of the build tree."""
    path = BUILD / "bin" / "semcollapse"
    if not path.is_file():
        pytest.skip(f"the CLI is not built ({path} is missing): cmake --build {BUILD} --target semcollapse")
    return path


@pytest.fixture(scope="session")
def example_paths() -> tuple[Path, Path]:
    """(mesh, points) files of the bundled example."""
    mesh, points = REPO / "examples" / "data" / "city_mesh.ply", REPO / "examples" / "data" / "city_points.ply"
    if not (mesh.is_file() and points.is_file()):
        pytest.skip(f"the bundled example is missing ({mesh.parent})")
    return mesh, points


@pytest.fixture(scope="session")
def tile(example_paths: tuple[Path, Path]) -> Scene:
    """A 24 m x 24 m tile of the bundled example: a building, trees, ground; 1,152 faces.

    The whole example takes minutes to simplify on a busy two-core machine, the tile seconds.
    """
    mesh, cloud = sc.read_mesh(example_paths[0]), sc.read_points(example_paths[1])
    lo = mesh.vertices.min(axis=0)[:2] + [12, 62]
    hi = lo + 24
    centres = mesh.vertices[mesh.faces].mean(axis=1)[:, :2]
    used, faces = np.unique(mesh.faces[np.all((centres >= lo) & (centres <= hi), axis=1)], return_inverse=True)
    inside = np.all((cloud.points[:, :2] >= lo) & (cloud.points[:, :2] <= hi), axis=1)
    return Scene(mesh.vertices[used], faces.reshape(-1, 3).astype(np.int32), cloud.points[inside],
                 cloud.labels[inside], cloud.instances[inside])


@pytest.fixture(scope="session")
def tile_paths(tile: Scene, tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    """(mesh, points) files of the tile, in double precision."""
    folder = tmp_path_factory.mktemp("tile")
    mesh, points = folder / "tile_mesh.ply", folder / "tile_points.ply"
    sc.write_mesh(mesh, tile.vertices, tile.faces, None, double_precision=True)
    sc.write_points(points, tile.points, tile.labels, tile.instances)
    return mesh, points


@pytest.fixture(scope="session")
def datasets() -> Path:
    """The shared datasets folder (the repository's sibling ../shared/datasets)."""
    path = REPO.parent / "shared" / "datasets"
    if not path.is_dir():
        pytest.skip(f"the shared datasets are absent ({path})")
    return path


@pytest.fixture
def plane() -> Scene:
    return make_plane()
