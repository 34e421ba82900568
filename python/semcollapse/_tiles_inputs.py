"""simplify_tiled()'s checks of its input, made before any tile runs (and by the command line
before it starts a cluster)."""

from __future__ import annotations

import os
from typing import Any, Iterable

import numpy as np

from . import _arrays
from ._io import PathLike
from ._mapped import MappedMesh, MappedPoints, map_mesh, map_points
from ._params import Params
from ._tiles_grid import _chunks


def _check_faces(mesh: MappedMesh, path: str) -> None:
    if len(mesh.faces) == 0:
        raise ValueError(f"{path}: the mesh has no faces")
    for part in _chunks(len(mesh.faces)):
        chunk = np.asarray(mesh.faces[part], np.int64)
        bad = (chunk < 0) | (chunk >= len(mesh.vertices))
        if bad.any():
            face = part.start + int(np.argwhere(bad)[0][0])
            raise ValueError(f"{path}: face {face} refers to a vertex outside [0, {len(mesh.vertices)})")


def _share(target_ratio: Any, target_edges: Any, input_faces: int) -> float:
    """The share of the input faces the whole result keeps."""
    if (target_ratio is None) == (target_edges is None):
        raise ValueError("give one of target_ratio and target_edges")
    if target_edges is not None:
        # A triangle mesh has about 1.5 edges per face.
        return min(_arrays.integer("target_edges", target_edges, 1) / (1.5 * input_faces), 1.0)
    ratio = _arrays.real("target_ratio", target_ratio)
    if not 0 < ratio <= 1:
        raise ValueError(f"target_ratio: expected a value in (0, 1], got {ratio}")
    return ratio


def check_inputs(mesh_path: PathLike, points_path: PathLike, out_path: PathLike, *, tile_size: float, halo: float,
                 target_ratio: float | None, target_edges: int | None, params: Params | None,
                 noise_labels: Iterable[int] | None = None) -> tuple[MappedMesh, MappedPoints, Params, float]:
    """simplify_tiled()'s checks of its input (the command line makes them before starting a cluster):
    the mapped mesh and points (LAS: without the noise_labels classes, by default ASPRS 7 and 18),
    the parameters of every tile and the share of faces kept."""
    mesh_path, points_path, out_path = os.fspath(mesh_path), os.fspath(points_path), os.fspath(out_path)
    for path in (mesh_path, points_path):
        if not os.path.isfile(path):
            raise FileNotFoundError(2, "No such file", path)
    if not os.path.isdir(os.path.dirname(os.path.abspath(out_path))):
        raise ValueError(f"{out_path}: its folder does not exist")
    if _arrays.real("tile_size", tile_size) <= 0:
        raise ValueError(f"tile_size: expected a value > 0, got {tile_size}")
    if not 0 <= _arrays.real("halo", halo) < tile_size:
        raise ValueError(f"halo: expected a value in [0, tile_size), got {halo}")
    if params is not None and not isinstance(params, Params):
        raise TypeError(f"params: expected a semcollapse.Params, got {type(params).__name__}")
    run = Params() if params is None else params.copy()
    run.threads = 1
    mesh = map_mesh(mesh_path)
    points = map_points(points_path) if noise_labels is None else \
        map_points(points_path, tuple(_arrays.labels("noise_labels", noise_labels)))
    _check_faces(mesh, mesh_path)
    if points.count == 0:
        raise ValueError(f"{points_path}: the point cloud is empty")
    share = _share(target_ratio, target_edges, len(mesh.faces))
    run.target_ratio = share
    run.validate()
    return mesh, points, run, share

