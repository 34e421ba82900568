"""simplify_tiled(): a whole city in square tiles on Dask, welded into one mesh.

Two passes keep the cuts from showing. Pass 1 simplifies each tile with the
vertices on its cuts locked (kept exactly, never removed), so neighbouring tiles
still share them; the cuts stay at input density. Pass 2 simplifies the bands
along the pass-1 cuts, in tiles shifted by half a tile whose own cuts (inside
pass-1 tiles, already simplified) are locked; the rest stays as pass 1 left it.
After each pass the locked vertices, bit-identical in both tiles, weld the tiles
into one indexed mesh. Every tile also sees a halo: the faces around it, locked,
and their points.
"""

from __future__ import annotations

import os
import time
import uuid
from dataclasses import dataclass
from typing import Any, Callable, Iterator

import numpy as np
import numpy.typing as npt

from . import _arrays
from ._analysis import Metrics, evaluate
from ._arrays import FloatArray, IntArray, ShareArray
from ._classes import ClassTable
from ._io import PathLike, write_mesh
from ._mapped import MappedMesh, MappedPoints, map_mesh, map_points
from ._params import Params
from ._pipeline import simplify
from ._records import Record

_CHUNK = 1 << 20
"""Faces or points handled at once while partitioning: bounds the memory of a pass over a file."""
_BAND = 0.1
"""Pass 2 simplifies the faces this share of a tile or closer to a pass-1 cut."""
_IN_FLIGHT_PER_WORKER = 2
"""Tiles submitted ahead per worker thread: the client holds only these tiles' inputs."""

Progress = Callable[[int, int, "float | None"], Any]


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


# ---------------------------------------------------------------- partition


@dataclass(frozen=True)
class _Grid:
    """Square cells of `size` metres from (x0, y0), moved by `shift` (pass 2: half a cell)."""

    x0: float
    y0: float
    size: float
    shift: float
    columns: int
    rows: int

    @staticmethod
    def over(lo: npt.NDArray[np.float64], hi: npt.NDArray[np.float64], size: float, shift: float) -> _Grid:
        columns, rows = (int(np.floor((hi[k] - lo[k] + shift) / size)) + 1 for k in (0, 1))
        return _Grid(float(lo[0]), float(lo[1]), size, shift, columns, rows)

    def cells(self, xy: npt.NDArray[np.float64]) -> npt.NDArray[np.int64]:
        column = np.clip(np.floor((xy[:, 0] - self.x0 + self.shift) / self.size), 0, self.columns - 1)
        row = np.clip(np.floor((xy[:, 1] - self.y0 + self.shift) / self.size), 0, self.rows - 1)
        return row.astype(np.int64) * self.columns + column.astype(np.int64)

    __call__ = cells

    def near(self, cell: int, xy: npt.NDArray[np.float64], margin: float) -> npt.NDArray[np.bool_]:
        """Whether each point lies in the cell's square grown by margin."""
        x0, y0, x1, y1 = self.square(cell)
        return ((xy[:, 0] >= x0 - margin) & (xy[:, 0] < x1 + margin) & (xy[:, 1] >= y0 - margin)
                & (xy[:, 1] < y1 + margin))

    def neighbours(self, cell: int) -> list[int]:
        """The cell and the (up to 8) cells around it."""
        row, column = divmod(cell, self.columns)
        return [r * self.columns + c for r in range(max(row - 1, 0), min(row + 2, self.rows))
                for c in range(max(column - 1, 0), min(column + 2, self.columns))]

    def square(self, cell: int) -> tuple[float, float, float, float]:
        row, column = divmod(cell, self.columns)
        x = self.x0 - self.shift + column * self.size
        y = self.y0 - self.shift + row * self.size
        return x, y, x + self.size, y + self.size


def _chunks(count: int) -> Iterator[slice]:
    for start in range(0, count, _CHUNK):
        yield slice(start, min(start + _CHUNK, count))


class _Bands:
    """Pass 2's cells: the bands along the pass-1 cuts, cut by the shifted grid; the rest of each
    pass-1 tile, which pass 2 keeps as it is, is one cell more per pass-1 tile."""

    def __init__(self, first: _Grid, second: _Grid, width: float) -> None:
        self.first, self.second, self.width = first, second, width
        self.tasks = second.columns * second.rows
        """Cells below this are bands (tasks); the others are kept."""
        self.count = self.tasks + first.columns * first.rows

    def _cut_distance(self, values: npt.NDArray[np.float64], origin: float, lines: int) -> npt.NDArray[np.float64]:
        """Distance to the nearest inner grid line (the outer border is no cut)."""
        if lines < 2:
            return np.full(len(values), np.inf)
        position = (values - origin) / self.first.size
        return np.abs(position - np.clip(np.round(position), 1, lines - 1)) * self.first.size

    def _in_band(self, xy: npt.NDArray[np.float64], width: float) -> npt.NDArray[np.bool_]:
        return np.minimum(self._cut_distance(xy[:, 0], self.first.x0, self.first.columns),
                          self._cut_distance(xy[:, 1], self.first.y0, self.first.rows)) < width

    def __call__(self, xy: npt.NDArray[np.float64]) -> npt.NDArray[np.int64]:
        return np.where(self._in_band(xy, self.width), self.second.cells(xy), self.tasks + self.first.cells(xy))

    def near(self, cell: int, xy: npt.NDArray[np.float64], margin: float) -> npt.NDArray[np.bool_]:
        """Whether each point lies within about margin of the band cell (a band cell only)."""
        return self.second.near(cell, xy, margin) & self._in_band(xy, self.width + margin)


def _face_cells(vertices: npt.NDArray[Any], faces: npt.NDArray[Any], cell_of: _Grid | _Bands) -> npt.NDArray[np.int64]:
    """Cell of each face's centroid (x, y)."""
    cells = np.empty(len(faces), np.int64)
    for part in _chunks(len(faces)):
        corners = np.asarray(faces[part], np.int64)
        centroid = sum(np.asarray(vertices[corners[:, k], :2], np.float64) for k in range(3)) / 3
        cells[part] = cell_of(centroid)
    return cells


def _cut_vertices(faces: npt.NDArray[Any], face_cells: npt.NDArray[np.int64], vertex_count: int) -> npt.NDArray[np.bool_]:
    """Vertices used by faces of more than one cell: the cuts between tiles."""
    low = np.full(vertex_count, np.iinfo(np.int64).max)
    high = np.full(vertex_count, -1, np.int64)
    for part in _chunks(len(faces)):
        corners = np.asarray(faces[part], np.int64).ravel()
        cells = np.repeat(face_cells[part], 3)
        np.minimum.at(low, corners, cells)
        np.maximum.at(high, corners, cells)
    return (high >= 0) & (low != high)


class _Sorted:
    """Items grouped by cell: members(cell) without a scan of every item."""

    def __init__(self, cells: npt.NDArray[np.int64], cell_count: int) -> None:
        self.order = np.argsort(cells, kind="stable")
        self.starts = np.searchsorted(cells[self.order], np.arange(cell_count + 1))

    def members(self, cell: int) -> npt.NDArray[np.int64]:
        return self.order[self.starts[cell]:self.starts[cell + 1]]

    def occupied(self) -> npt.NDArray[np.int64]:
        return np.flatnonzero(np.diff(self.starts))


def _point_cells(points: MappedPoints, cell_of: _Grid | _Bands) -> npt.NDArray[np.int64]:
    cells = np.empty(points.count, np.int64)
    for part in _chunks(points.count):
        cells[part] = cell_of(points.xy(part.start, part.stop))
    return cells


# ---------------------------------------------------------------- the tile task


def _fans(faces: npt.NDArray[np.int64]) -> npt.NDArray[np.int64]:
    """Fan id of each corner (faces.ravel() order): corners around one vertex joined by an edge.

    A cut by centroids can leave a vertex with two fans in one tile (faces meeting at the
    vertex only), which a half-edge mesh cannot hold; such a vertex is always on a cut or
    on the halo's rim, hence locked, so each fan becomes its own vertex and the weld joins
    them again.
    """
    corner = faces.ravel()
    count = len(corner)
    nxt = np.roll(faces, -1, axis=1).ravel()
    prv = np.roll(faces, 1, axis=1).ravel()
    # Each corner touches the edges (v, next) and (v, prev); corners at v sharing an edge share a fan.
    key = np.concatenate([corner * (corner.max() + 1) + nxt, corner * (corner.max() + 1) + prv])
    owner = np.tile(np.arange(count), 2)
    by_key = np.argsort(key, kind="stable")
    key, owner = key[by_key], owner[by_key]
    starts = np.flatnonzero(np.r_[True, key[1:] != key[:-1]])
    label = np.arange(count)
    while True:  # propagate the smallest corner of each fan: a fan has a handful of corners
        least = np.minimum.reduceat(label[owner], starts)
        spread = label.copy()
        np.minimum.at(spread, owner, np.repeat(least, np.diff(np.r_[starts, len(key)])))
        if np.array_equal(spread, label):
            return label
        label = spread


def _tile_job(source_vertices: npt.NDArray[Any], tile_faces: npt.NDArray[np.int64],
              halo_faces: npt.NDArray[np.int64], cut: npt.NDArray[np.bool_], points: MappedPoints,
              chosen: npt.NDArray[np.int64], params: dict[str, Any], pass_number: int, column: int, row: int,
              ring: bool) -> dict[str, Any]:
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
    return {
        "vertices": np.asarray(source_vertices[vertex_ids], np.float64),
        "faces": faces,
        "halo_faces": len(halo_faces),
        "vertex_ids": vertex_ids,
        "locked": locked,
        "points": points.xyz(chosen),
        "labels": points.labels(chosen),
        "instances": points.instances(chosen),
        "params": dict(params),
        "pass_number": pass_number, "column": column, "row": row, "ring": ring,
    }


def _run_tile(job: dict[str, Any]) -> dict[str, Any]:
    """Simplifies one tile (on a worker) and drops its halo. Deterministic: a retried task gives the same tile."""
    start = time.perf_counter()
    params = Params(**job["params"])
    locked = job["locked"]
    if len(job["points"]):
        result = simplify(job["vertices"], job["faces"], job["points"], job["labels"], instances=job["instances"],
                          locked=locked, params=params)
        vertices, faces, labels, instances = result.vertices, result.faces, result.face_labels, result.face_instances
        shares, counts = result.face_label_share, result.face_point_counts
        stop_reason = result.stats.stop_reason
    else:  # no point to guide the method: the tile stays as it is, unlabeled
        vertices, faces = job["vertices"], job["faces"]
        labels = np.full(len(faces), params.unknown_label, np.int32)
        instances = None if job["instances"] is None else labels.copy()
        shares, counts = np.full(len(faces), np.nan, np.float32), np.zeros(len(faces), np.int32)
        stop_reason = "no points"
    # The source id of every locked vertex, found by its bit-exact coordinates: the weld's key.
    by_position = {row.tobytes(): vertex for row, vertex in zip(job["vertices"][locked], job["vertex_ids"][locked])}
    source = np.array([by_position.get(row.tobytes(), -1) for row in vertices], np.int64)
    if len(set(source[source >= 0].tolist())) != len(by_position):
        raise RuntimeError(f"tile {job['column']},{job['row']}: a locked vertex moved")
    # The halo faces come out unchanged (all their vertices are locked): drop them by their corners.
    halo = job["faces"][len(job["faces"]) - job["halo_faces"]:]
    halo_keys = set(map(tuple, np.sort(job["vertex_ids"][halo], axis=1).tolist()))
    corners = np.where(source[faces] >= 0, source[faces], -1 - faces)
    own = np.array([key not in halo_keys for key in map(tuple, np.sort(corners, axis=1).tolist())], bool)
    used, local = np.unique(faces[own], return_inverse=True)
    stats = TileStats(pass_number=job["pass_number"], column=job["column"], row=job["row"],
                      input_faces=len(job["faces"]) - job["halo_faces"], halo_faces=job["halo_faces"],
                      points=len(job["points"]), locked_vertices=int(locked.sum()), ring_locked=job["ring"],
                      result_faces=int(own.sum()), seconds=time.perf_counter() - start, stop_reason=stop_reason)
    return {"vertices": vertices[used], "faces": local.reshape(-1, 3).astype(np.int32), "labels": labels[own],
            "instances": None if instances is None else instances[own], "label_share": shares[own],
            "point_counts": counts[own], "source": source[used], "stats": stats}


# ---------------------------------------------------------------- the weld


@dataclass(frozen=True)
class _Welded:
    vertices: FloatArray
    faces: IntArray
    labels: IntArray
    instances: IntArray | None
    label_share: ShareArray
    point_counts: IntArray
    """Both per face, as the tile that made the face gave them (TiledResult)."""


def _weld(tiles: list[dict[str, Any]]) -> _Welded:
    """One indexed mesh: vertices with the same source id are one, every other vertex stays its tile's."""
    source = np.concatenate([tile["source"] for tile in tiles])
    shared = source >= 0
    ids, slot = np.unique(source[shared], return_inverse=True)
    index = np.empty(len(source), np.int64)
    index[shared] = slot
    index[~shared] = len(ids) + np.arange(np.count_nonzero(~shared))
    vertices = np.empty((len(ids) + np.count_nonzero(~shared), 3))
    vertices[index] = np.concatenate([tile["vertices"] for tile in tiles])
    offsets = np.cumsum([0] + [len(tile["vertices"]) for tile in tiles])
    faces = np.concatenate([index[tile["faces"] + offset] for tile, offset in zip(tiles, offsets)])
    with_instances = all(tile["instances"] is not None for tile in tiles)
    return _Welded(vertices=vertices, faces=faces.astype(np.int32),
                   labels=np.concatenate([tile["labels"] for tile in tiles]),
                   instances=np.concatenate([tile["instances"] for tile in tiles]) if with_instances else None,
                   label_share=np.concatenate([tile["label_share"] for tile in tiles]),
                   point_counts=np.concatenate([tile["point_counts"] for tile in tiles]))


# ---------------------------------------------------------------- running


class _Tracker:
    """Tiles done / total and an ETA from the points handled per second so far (a tile's time
    follows its points more than its faces)."""

    def __init__(self, callback: Progress | None, total_tiles: int, total_points: float) -> None:
        self._callback, self.total_tiles, self._total_points = callback, total_tiles, total_points
        self._done, self._points, self._start = 0, 0.0, time.perf_counter()
        self.run = uuid.uuid4().hex  # names this run's tasks on a shared cluster

    def tile_done(self, points: int) -> None:
        self._done += 1
        self._points += points
        rate = self._points / max(time.perf_counter() - self._start, 1e-9)
        eta = max(self._total_points - self._points, 0.0) / rate if rate > 0 else None
        if self._callback is not None:
            self._callback(self._done, self.total_tiles, eta)


def _run_pass(client: Any, jobs: Iterator[dict[str, Any]], tracker: _Tracker) -> list[dict[str, Any]]:
    """Runs the tile jobs as Dask tasks, a few per worker at a time; results in job order."""
    from distributed import as_completed

    window = _IN_FLIGHT_PER_WORKER * max(sum(client.nthreads().values()), 1)
    order: dict[str, int] = {}
    results: dict[int, dict[str, Any]] = {}
    running = as_completed()

    def collect(future: Any) -> None:
        result = future.result()
        results[order[future.key]] = result
        tracker.tile_done(result["stats"].points)
        future.release()

    for job in jobs:
        # One key per tile and run: a task retried after a lost worker is the same tile.
        key = f"semcollapse-{tracker.run}-{job['pass_number']}-{job['column']}-{job['row']}-{job['ring']}"
        order[key] = len(order)
        running.add(client.submit(_run_tile, job, key=key, retries=2))
        while running.count() >= window:
            collect(next(running))
    for future in running:
        collect(future)
    return [results[k] for k in sorted(results)]


@dataclass(frozen=True)
class _Pass:
    """One pass over a mesh: which faces and points go to which tile, and the locked cut vertices."""

    number: int
    cells_of: _Grid | _Bands
    grid: _Grid
    """Names the tiles (their column and row) and finds what lies around them."""
    face_cells: npt.NDArray[np.int64]
    faces: _Sorted
    faces_by_grid: _Sorted
    points_by_grid: _Sorted
    cut: npt.NDArray[np.bool_]
    tasks: int
    """Cells below this are tiles to simplify."""
    halo: float

    @staticmethod
    def make(number: int, vertices: npt.NDArray[Any], faces: npt.NDArray[Any], points: MappedPoints,
             cells_of: _Grid | _Bands, grid: _Grid, cells: int, tasks: int, halo: float) -> _Pass:
        face_cells = _face_cells(vertices, faces, cells_of)
        by_cell = _Sorted(face_cells, cells)
        grid_cells = grid.columns * grid.rows
        by_grid = by_cell if cells_of is grid else _Sorted(_face_cells(vertices, faces, grid), grid_cells)
        return _Pass(number, cells_of, grid, face_cells, by_cell, by_grid,
                     _Sorted(_point_cells(points, grid), grid_cells), _cut_vertices(faces, face_cells, len(vertices)),
                     tasks, halo)

    def _around(self, cell: int, by_grid: _Sorted) -> npt.NDArray[np.int64]:
        return np.concatenate([by_grid.members(c) for c in self.grid.neighbours(cell)])

    def halo_faces(self, cell: int, vertices: npt.NDArray[Any], faces: npt.NDArray[Any]) -> npt.NDArray[np.int64]:
        """The faces of other cells whose centroid lies within `halo` of the tile."""
        around = self._around(cell, self.faces_by_grid)
        around = np.sort(around[self.face_cells[around] != cell])
        corners = np.asarray(faces[around], np.int64)
        centroids = sum(np.asarray(vertices[corners[:, k], :2], np.float64) for k in range(3)) / 3
        return around[self.cells_of.near(cell, centroids, self.halo)]

    def tile_points(self, cell: int, points: MappedPoints) -> npt.NDArray[np.int64]:
        """The points over the tile and its halo."""
        around = np.sort(self._around(cell, self.points_by_grid))
        return around[self.cells_of.near(cell, points.xyz(around)[:, :2], self.halo)]

    def tiles(self) -> npt.NDArray[np.int64]:
        occupied = self.faces.occupied()
        return occupied[occupied < self.tasks]

    def jobs(self, vertices: npt.NDArray[Any], faces: npt.NDArray[Any], points: MappedPoints,
             params: dict[str, Any], ratio_of: Callable[[int, int, int], float], cells: list[int],
             ring: bool) -> Iterator[dict[str, Any]]:
        """The jobs of these tiles, built as they are submitted; ratio_of(cell, faces, cut vertices) is
        the share of its faces a tile keeps."""
        for cell in cells:
            members = np.sort(self.faces.members(cell))
            row, column = divmod(cell, self.grid.columns)
            tile_faces = np.asarray(faces[members], np.int64)
            halo = np.asarray(faces[self.halo_faces(cell, vertices, faces)], np.int64)
            job = _tile_job(vertices, tile_faces, halo, self.cut, points, self.tile_points(cell, points), params,
                            self.number, column, row, ring)
            kept = ratio_of(cell, len(members), int(self.cut[np.unique(tile_faces)].sum())) * len(members)
            # The core counts the halo's faces too, and keeps every one of them.
            job["params"]["target_ratio"] = (kept + len(halo)) / (len(members) + len(halo))
            yield job

    def run(self, client: Any, vertices: npt.NDArray[Any], faces: npt.NDArray[Any], points: MappedPoints,
            params: dict[str, Any], ratio_of: Callable[[int, int, int], float], tracker: _Tracker,
            kept: list[dict[str, Any]]) -> tuple[list[dict[str, Any]], _Welded]:
        """Simplifies every tile and welds them (with `kept`, tiles left as they are).

        Two tiles may each join the same two cut vertices by a new edge, which the weld
        then gives four faces. All but one of such tiles run again with the vertices next
        to their cuts locked too: a collapse then cannot touch the cut's neighbourhood, so
        no new edge reaches the cut (locking them everywhere would keep rows of dense
        faces along the cuts, which pass 2 does not revisit).
        """
        # Largest tiles first, so that no worker is left with a large one at the end; the
        # weld takes them in cell order whatever the order they ran in.
        cells = sorted(self.tiles().tolist(), key=lambda cell: -len(self.faces.members(cell)))
        tiles = _run_pass(client, self.jobs(vertices, faces, points, params, ratio_of, cells, False), tracker)
        order = np.argsort(cells, kind="stable")
        cells, tiles = [cells[i] for i in order], [tiles[i] for i in order]
        welded = _weld(tiles + kept)
        redo = _clashing_tiles(welded, tiles + kept, len(tiles))
        if redo:
            tracker.total_tiles += len(redo)
            again = _run_pass(client, self.jobs(vertices, faces, points, params, ratio_of,
                                                [cells[i] for i in redo], True), tracker)
            for i, tile in zip(redo, again):
                tiles[i] = tile
            welded = _weld(tiles + kept)
            if _clashing_tiles(welded, tiles + kept, len(tiles)):
                raise RuntimeError(f"pass {self.number}: tiles still share an edge after locking their cuts' rings")
        return tiles, welded


def _clashing_tiles(mesh: _Welded, tiles: list[dict[str, Any]], tasks: int) -> list[int]:
    """Tiles (below `tasks`, the others are kept as they are) to run again: on each edge of
    more than two faces, all of its tiles but the first."""
    pairs = np.sort(mesh.faces[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1).astype(np.int64)
    _, edge, counts = np.unique(pairs[:, 0] * len(mesh.vertices) + pairs[:, 1], return_inverse=True,
                                return_counts=True)
    crowded = np.flatnonzero(counts[edge] > 2)  # corners (face * 3 + k) whose edge is crowded
    face_tile = np.searchsorted(np.cumsum([len(tile["faces"]) for tile in tiles]), crowded // 3, side="right")
    redo: set[int] = set()
    for e in np.unique(edge[crowded]).tolist():
        involved = sorted(set(face_tile[edge[crowded] == e].tolist()))
        simplified = [t for t in involved if t < tasks]
        redo.update(simplified if len(simplified) < len(involved) else simplified[1:])
    return sorted(redo)


def _kept(mesh: _Welded, cells: npt.NDArray[np.int64], tasks: int) -> dict[str, Any]:
    """The faces pass 2 leaves as they are, as a tile of the weld (each vertex is its own source),
    with the labels and confidence pass 1 gave them."""
    keep = cells >= tasks
    used, faces = np.unique(mesh.faces[keep], return_inverse=True)
    return {"vertices": mesh.vertices[used], "faces": faces.reshape(-1, 3), "labels": mesh.labels[keep],
            "instances": None if mesh.instances is None else mesh.instances[keep],
            "label_share": mesh.label_share[keep], "point_counts": mesh.point_counts[keep], "source": used}


def _bounds(vertices: npt.NDArray[Any]) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    lo = np.full(3, np.inf)
    hi = np.full(3, -np.inf)
    for part in _chunks(len(vertices)):
        chunk = np.asarray(vertices[part], np.float64)
        if not np.isfinite(chunk).all():
            raise ValueError("mesh: a vertex coordinate is not finite (NaN or infinity)")
        lo, hi = np.minimum(lo, chunk.min(axis=0)), np.maximum(hi, chunk.max(axis=0))
    return lo, hi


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


def local_client(workers: int | None) -> Any:
    """A distributed.Client of a new LocalCluster: `workers` processes (default: one per core) of one thread."""
    from distributed import Client, LocalCluster

    cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1, processes=True)
    return Client(cluster)


def check_inputs(mesh_path: PathLike, points_path: PathLike, out_path: PathLike, *, tile_size: float, halo: float,
                 target_ratio: float | None, target_edges: int | None, params: Params | None
                 ) -> tuple[MappedMesh, MappedPoints, Params, float]:
    """simplify_tiled()'s checks of its input (the command line makes them before starting a cluster):
    the mapped mesh and points, the parameters of every tile and the share of faces kept."""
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
    points = map_points(points_path)
    _check_faces(mesh, mesh_path)
    if points.count == 0:
        raise ValueError(f"{points_path}: the point cloud is empty")
    share = _share(target_ratio, target_edges, len(mesh.faces))
    run.target_ratio = share
    run.validate()
    return mesh, points, run, share


def simplify_tiled(mesh_path: PathLike, points_path: PathLike, out_path: PathLike, *, tile_size: float = 100.0,
                   target_ratio: float | None = None, target_edges: int | None = None, halo: float = 3.0,
                   params: Params | None = None, client: Any = None, workers: int | None = None,
                   progress: Progress | None = None, tiles_dir: PathLike | None = None,
                   classes: ClassTable | None = None, metrics: bool = False) -> TiledResult:
    """Simplifies a mesh of any size in tiles of tile_size metres and writes one welded mesh to out_path.

    mesh_path is a binary PLY triangle mesh and points_path a binary PLY or LAS labeled
    cloud; both are memory-mapped, and each tile task receives only its own faces and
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
                                            target_ratio=target_ratio, target_edges=target_edges, params=params)
    base = dict(run.as_dict(), target_edges=0)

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

    own_client = client is None
    client = local_client(workers) if own_client else client
    try:
        tracker = _Tracker(progress, len(first.tiles()) + int(np.count_nonzero(band_faces[:bands.tasks])),
                           points.count * (1 + _BAND * 4))  # the bands hold about 4 * _BAND of the points
        tiles, middle = first.run(client, mesh.vertices, mesh.faces, points, base, first_ratio, tracker, [])
        stats = [tile["stats"] for tile in tiles]
        del tiles, first
        second = _Pass.make(2, middle.vertices, middle.faces, points, bands, bands.second, bands.count, bands.tasks,
                            halo)
        tracker.total_tiles = len(stats) + len(second.tiles())
        tiles, final = second.run(client, middle.vertices, middle.faces, points, base, band_ratio, tracker,
                                  [_kept(middle, second.face_cells, second.tasks)])
    finally:
        if own_client:
            cluster = client.cluster
            client.close()
            cluster.close()
    stats += [tile["stats"] for tile in tiles]
    seconds = time.perf_counter() - start

    evaluation = None
    if metrics:
        cloud = np.arange(points.count)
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
