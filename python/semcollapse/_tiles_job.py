"""The tile task of a tiled run: the job that carries everything a worker needs for one tile
(built on the client), and its run on a worker, which gives the tile's piece of the weld."""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from ._mapped import MappedPoints
from ._params import Params
from ._pipeline import simplify
from ._records import Record
from ._tiles_weld import _fans, _TilePiece


@dataclass(frozen=True, repr=False)
class TileStats(Record):
    """One tile of one pass."""

    pass_number: int
    """1 (the grid) or 2 (a band along the pass-1 cuts in the grid shifted by half a tile)."""
    column: int
    row: int
    input_faces: int
    halo_faces: int
    """Faces around the tile, locked, that its points near the cuts may be nearest to."""
    points: int
    """Points over the tile and its halo."""
    locked_vertices: int
    ring_locked: bool
    """Run again with the vertices next to its cuts locked too (see _Pass.run)."""
    result_faces: int
    seconds: float
    stop_reason: str


@dataclass(frozen=True, eq=False)
class _TileJob:
    """One tile's task: its faces, then its halo's, over its own vertices, and its points."""

    vertices: npt.NDArray[np.float64]
    faces: npt.NDArray[np.int32]
    """The tile's faces, then the halo's (the last halo_faces)."""
    halo_faces: int
    vertex_ids: npt.NDArray[np.int64]
    """The source vertex (in the pass's input) of each vertex."""
    locked: npt.NDArray[np.bool_]
    points: npt.NDArray[np.float64]
    labels: npt.NDArray[np.int32]
    instances: npt.NDArray[np.int32] | None
    params: dict[str, Any]
    """Params.as_dict() of the tile's run."""
    pass_number: int
    column: int
    row: int
    ring: bool
    """The vertices next to the cuts are locked too (a run again, see _Pass.run)."""


@dataclass(frozen=True, eq=False)
class _SimplifiedTile(_TilePiece):
    """A tile's piece of the weld, as its run gave it, and the run's figures."""

    stats: TileStats


def _tile_job(source_vertices: npt.NDArray[Any], tile_faces: npt.NDArray[np.int64],
              halo_faces: npt.NDArray[np.int64], cut: npt.NDArray[np.bool_], points: MappedPoints,
              chosen: npt.NDArray[np.int64], params: dict[str, Any], pass_number: int, column: int, row: int,
              ring: bool) -> _TileJob:
    """Everything a worker needs for one tile, and nothing of the other tiles.

    The tile's faces come first, then its halo: the faces around it, every vertex of
    which is locked, so that points near the cut are associated with the faces they
    are nearest to while no collapse changes a halo face. The cut vertices are locked;
    with `ring` also the tile's vertices next to them.
    """
    both = np.concatenate([tile_faces, halo_faces])
    fans, corner_vertex = np.unique(_fans(both), return_inverse=True)
    vertex_ids = both.ravel()[fans]  # the source vertex of each tile vertex
    faces = corner_vertex.reshape(-1, 3).astype(np.int32)
    locked = cut[vertex_ids]
    locked[faces[len(tile_faces):]] = True
    if ring:
        own = faces[:len(tile_faces)]
        locked[own[locked[own].any(axis=1)]] = True
    return _TileJob(vertices=np.asarray(source_vertices[vertex_ids], np.float64), faces=faces,
                    halo_faces=len(halo_faces), vertex_ids=vertex_ids, locked=locked, points=points.xyz(chosen),
                    labels=points.labels(chosen), instances=points.instances(chosen), params=dict(params),
                    pass_number=pass_number, column=column, row=row, ring=ring)


def _run_tile(job: _TileJob) -> _SimplifiedTile:
    """Simplifies one tile (on a worker) and drops its halo. Deterministic: a retried task gives the same tile."""
    start = time.perf_counter()
    params = Params(**job.params)
    locked = job.locked
    if len(job.points):
        result = simplify(job.vertices, job.faces, job.points, job.labels, instances=job.instances,
                          locked=locked, params=params)
        vertices, faces, labels, instances = result.vertices, result.faces, result.face_labels, result.face_instances
        shares, counts = result.face_label_share, result.face_point_counts
        stop_reason = result.stats.stop_reason
    else:  # no point to guide the method: the tile stays as it is, unlabeled
        vertices, faces = job.vertices, job.faces
        labels = np.full(len(faces), params.unknown_label, np.int32)
        instances = None if job.instances is None else labels.copy()
        shares, counts = np.full(len(faces), np.nan, np.float32), np.zeros(len(faces), np.int32)
        stop_reason = "no points"
    # The source id of every locked vertex, found by its bit-exact coordinates: the weld's key.
    by_position = {row.tobytes(): vertex for row, vertex in zip(job.vertices[locked], job.vertex_ids[locked])}
    source = np.array([by_position.get(row.tobytes(), -1) for row in vertices], np.int64)
    if len(set(source[source >= 0].tolist())) != len(by_position):
        raise RuntimeError(f"tile {job.column},{job.row}: a locked vertex moved")
    # The halo faces come out unchanged (all their vertices are locked): drop them by their corners.
    halo = job.faces[len(job.faces) - job.halo_faces:]
    halo_keys = set(map(tuple, np.sort(job.vertex_ids[halo], axis=1).tolist()))
    corners = np.where(source[faces] >= 0, source[faces], -1 - faces)
    own = np.array([key not in halo_keys for key in map(tuple, np.sort(corners, axis=1).tolist())], bool)
    used, local = np.unique(faces[own], return_inverse=True)
    stats = TileStats(pass_number=job.pass_number, column=job.column, row=job.row,
                      input_faces=len(job.faces) - job.halo_faces, halo_faces=job.halo_faces,
                      points=len(job.points), locked_vertices=int(locked.sum()), ring_locked=job.ring,
                      result_faces=int(own.sum()), seconds=time.perf_counter() - start, stop_reason=stop_reason)
    return _SimplifiedTile(vertices=vertices[used], faces=local.reshape(-1, 3).astype(np.int32), labels=labels[own],
                           instances=None if instances is None else instances[own], label_share=shares[own],
                           point_counts=counts[own], source=source[used], stats=stats)
