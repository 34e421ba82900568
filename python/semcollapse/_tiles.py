"""simplify_tiled(): a whole city in square tiles on Dask, welded into one mesh.

Two passes keep the cuts from showing. Pass 1 simplifies each tile with the
vertices on its cuts locked (kept exactly, never removed), so neighbouring tiles
still share them; the cuts stay at input density. Pass 2 simplifies the bands
along the pass-1 cuts, in tiles shifted by half a tile whose own cuts (inside
pass-1 tiles, already simplified) are locked; the rest stays as pass 1 left it.
After each pass the locked vertices, bit-identical in both tiles, weld the tiles
into one indexed mesh. Every tile also sees a halo: the faces around it, locked,
and their points.

The parts: _tiles_inputs (the checks of the input), _tiles_grid (the partition into
cells), _tiles_pass (one pass: its tiles, their jobs and weld), _tiles_job (the tile
task), _tiles_run (running the jobs on Dask) and _tiles_weld (the weld).
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass
from typing import Any, Iterable

import numpy as np

from ._analysis import Metrics, evaluate
from ._arrays import FloatArray, IntArray, ShareArray
from ._classes import ClassTable
from ._io import PathLike, write_mesh
from ._mapped import MappedMesh, MappedPoints
from ._params import Params
from ._records import Record
from ._tiles_grid import _BAND, _Bands, _bounds, _face_cells, _Grid, _Sorted
from ._tiles_inputs import check_inputs
from ._tiles_job import TileStats
from ._tiles_pass import _kept, _Pass
from ._tiles_run import Progress, _dask_client, _Tracker, local_client
from ._tiles_weld import _Welded

__all__ = ["TileStats", "TiledResult", "check_inputs", "local_client", "simplify_tiled"]


@dataclass(frozen=True, eq=False, repr=False)
class TiledResult(Record):
    """The welded structured mesh of a tiled run (also written to out_path)."""

    vertices: FloatArray
    faces: IntArray
    face_labels: IntArray
    face_instances: IntArray | None
    face_label_share: ShareArray
    """(M,) float32 share of each face's points that carry its label, as Result has it: 0 for an
    unknown face, NaN for a face without points. A face's points are those of the tile that made
    it (with its halo) nearest to it; the faces pass 2 leaves keep pass 1's values, so a point at
    the edge of a pass-2 band may count for two faces or none."""
    face_point_counts: IntArray
    """(M,) int32 points nearest to each face in the tile that made it (0: no points); their sum
    is near the number of points, a little more or less (see face_label_share)."""
    tiles: tuple[TileStats, ...]
    input_faces: int
    input_points: int
    seconds: float
    """Wall time of the simplification (reading, both passes and the weld)."""
    metrics: Metrics | None
    """The paper's evaluation against the whole input, when asked for."""


def simplify_tiled(mesh_path: PathLike, points_path: PathLike, out_path: PathLike, *, tile_size: float = 100.0,
                   target_ratio: float | None = None, target_edges: int | None = None, halo: float = 3.0,
                   params: Params | None = None, client: Any = None, workers: int | None = None,
                   progress: Progress | None = None, tiles_dir: PathLike | None = None,
                   classes: ClassTable | None = None, metrics: bool = False,
                   noise_labels: Iterable[int] | None = None) -> TiledResult:
    """Simplifies a mesh of any size in tiles of tile_size metres and writes one welded mesh to out_path.

    mesh_path is a binary PLY triangle mesh and points_path a binary PLY or LAS labeled
    cloud (its withheld points and those of the noise_labels classes left out, as
    read_points() leaves them out: by default ASPRS 7 and 18); both are memory-mapped, and each tile task receives only its own faces and
    points, and a halo: the faces within `halo` metres around the tile, all locked, with
    their points. Points near a cut are then associated with the faces they are nearest
    to and see their neighbours across it, while only the tile's faces change and keep
    their labels and confidence (TiledResult; the halo's are dropped). The result keeps
    target_ratio of the input faces (or about target_edges edges), written with each
    face's label, instance, label share and point count.

    Tiles run as Dask tasks on `client` (a distributed.Client), by default on a
    LocalCluster of `workers` processes (default: one per core) of one thread each; a
    task uses one core (params.threads is ignored). progress(done, total, eta_seconds)
    is called as tiles finish (eta None until it can be estimated). tiles_dir also
    receives the result cut into the pass-1 tiles, one PLY each; classes gives the
    face colours (see write_mesh). metrics=True evaluates the result against the whole
    input (which then has to fit in memory).

    Bad input raises ValueError (FileNotFoundError for a missing file) before any
    output is written.
    """
    start = time.perf_counter()
    mesh, points, run, share = check_inputs(mesh_path, points_path, out_path, tile_size=tile_size, halo=halo,
                                            target_ratio=target_ratio, target_edges=target_edges, params=params,
                                            noise_labels=noise_labels)
    final, first_grid, stats = _two_passes(mesh, points, dict(run.as_dict(), target_edges=0), share, tile_size,
                                           halo, client, workers, progress)
    seconds = time.perf_counter() - start

    evaluation = None
    if metrics:
        cloud = points.kept()
        evaluation = evaluate(np.asarray(mesh.vertices, np.float64), np.asarray(mesh.faces, np.int32),
                              points.xyz(cloud), points.labels(cloud), final.vertices, final.faces, final.labels,
                              unknown=run.unknown_label)
    double = mesh.vertices.dtype == np.float64  # the input's precision
    if tiles_dir is not None:
        _write_tiles(os.fspath(tiles_dir), final, first_grid, classes, double)
    write_mesh(os.fspath(out_path), final.vertices, final.faces, final.labels, final.instances, classes=classes,
               double_precision=double, face_label_share=final.label_share, face_point_counts=final.point_counts)
    return TiledResult(vertices=final.vertices, faces=final.faces, face_labels=final.labels,
                       face_instances=final.instances, face_label_share=final.label_share,
                       face_point_counts=final.point_counts, tiles=tuple(stats), input_faces=len(mesh.faces),
                       input_points=points.count, seconds=seconds, metrics=evaluation)


def _two_passes(mesh: MappedMesh, points: MappedPoints, base: dict[str, Any], share: float, tile_size: float,
                halo: float, client: Any, workers: int | None, progress: Progress | None
                ) -> tuple[_Welded, _Grid, list[TileStats]]:
    """Both passes, on `client` or else a new local cluster of `workers`: the welded result, the
    pass-1 grid and the figures of every tile run."""
    lo, hi = _bounds(mesh.vertices)
    first_grid = _Grid.over(lo, hi, tile_size, 0.0)
    bands = _Bands(first_grid, _Grid.over(lo, hi, tile_size, tile_size / 2), _BAND * tile_size)
    # Each band keeps the final share of the input faces under it.
    band_faces = np.bincount(_face_cells(mesh.vertices, mesh.faces, bands), minlength=bands.count)
    first = _Pass.make(1, mesh.vertices, mesh.faces, points, first_grid, first_grid,
                       first_grid.columns * first_grid.rows, first_grid.columns * first_grid.rows, halo)

    def first_ratio(cell: int, faces: int, cut: int) -> float:
        # A locked cut vertex keeps about one face: on top of the share, so that the
        # tile's inside gets the final density.
        return min(share + cut / faces, 1.0)

    def band_ratio(cell: int, faces: int, cut: int) -> float:
        return float(np.clip(share * band_faces[cell] / faces, 1e-9, 1.0))

    with _dask_client(client, workers) as dask:
        tracker = _Tracker(progress, len(first.tiles()) + int(np.count_nonzero(band_faces[:bands.tasks])),
                           points.count * (1 + _BAND * 4))  # the bands hold about 4 * _BAND of the points
        tiles, middle = first.run(dask, mesh.vertices, mesh.faces, points, base, first_ratio, tracker, [])
        stats = [tile.stats for tile in tiles]
        del tiles, first
        second = _Pass.make(2, middle.vertices, middle.faces, points, bands, bands.second, bands.count, bands.tasks,
                            halo)
        tracker.total_tiles = len(stats) + len(second.tiles())
        tiles, final = second.run(dask, middle.vertices, middle.faces, points, base, band_ratio, tracker,
                                  [_kept(middle, second.face_cells, second.tasks)])
    return final, first_grid, stats + [tile.stats for tile in tiles]


def _write_tiles(folder: str, mesh: _Welded, grid: _Grid, classes: ClassTable | None, double: bool) -> None:
    """The result cut by the pass-1 grid, one PLY per tile (tile_COLUMN_ROW.ply), for streaming viewers."""
    os.makedirs(folder, exist_ok=True)
    cells = _face_cells(mesh.vertices, mesh.faces, grid)
    by_cell = _Sorted(cells, grid.columns * grid.rows)
    for cell in by_cell.occupied().tolist():
        members = np.sort(by_cell.members(cell))
        used, faces = np.unique(mesh.faces[members], return_inverse=True)
        row, column = divmod(cell, grid.columns)
        write_mesh(os.path.join(folder, f"tile_{column}_{row}.ply"), mesh.vertices[used], faces.reshape(-1, 3),
                   mesh.labels[members], None if mesh.instances is None else mesh.instances[members],
                   classes=classes, double_precision=double, face_label_share=mesh.label_share[members],
                   face_point_counts=mesh.point_counts[members])
