"""One pass of a tiled run: its tiles (the faces, halo and points each one gets, and the locked
cut vertices), their jobs, and the weld of their results, with the tiles that run again where
two of them joined the same cut vertices by a new edge."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Iterator, Sequence

import numpy as np
import numpy.typing as npt

from ._mapped import MappedPoints
from ._tiles_grid import _Bands, _cut_vertices, _face_cells, _Grid, _point_cells, _Sorted
from ._tiles_job import _SimplifiedTile, _tile_job, _TileJob
from ._tiles_run import _run_pass, _Tracker
from ._tiles_weld import _TilePiece, _weld, _Welded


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
             ring: bool) -> Iterator[_TileJob]:
        """The jobs of these tiles, built as they are submitted; ratio_of(cell, faces, cut vertices) is
        the share of its faces a tile keeps."""
        for cell in cells:
            members = np.sort(self.faces.members(cell))
            row, column = divmod(cell, self.grid.columns)
            tile_faces = np.asarray(faces[members], np.int64)
            halo = np.asarray(faces[self.halo_faces(cell, vertices, faces)], np.int64)
            kept = ratio_of(cell, len(members), int(self.cut[np.unique(tile_faces)].sum())) * len(members)
            # The core counts the halo's faces too, and keeps every one of them.
            ratio = (kept + len(halo)) / (len(members) + len(halo))
            yield _tile_job(vertices, tile_faces, halo, self.cut, points, self.tile_points(cell, points),
                            dict(params, target_ratio=ratio), self.number, column, row, ring)

    def run(self, client: Any, vertices: npt.NDArray[Any], faces: npt.NDArray[Any], points: MappedPoints,
            params: dict[str, Any], ratio_of: Callable[[int, int, int], float], tracker: _Tracker,
            kept: list[_TilePiece]) -> tuple[list[_SimplifiedTile], _Welded]:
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


def _clashing_tiles(mesh: _Welded, tiles: Sequence[_TilePiece], tasks: int) -> list[int]:
    """Tiles (below `tasks`, the others are kept as they are) to run again: on each edge of
    more than two faces, all of its tiles but the first."""
    pairs = np.sort(mesh.faces[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1).astype(np.int64)
    _, edge, counts = np.unique(pairs[:, 0] * len(mesh.vertices) + pairs[:, 1], return_inverse=True,
                                return_counts=True)
    crowded = np.flatnonzero(counts[edge] > 2)  # corners (face * 3 + k) whose edge is crowded
    sizes = [len(tile.faces) for tile in tiles]
    face_tile = np.searchsorted(np.cumsum(sizes), crowded // 3, side="right")
    redo: set[int] = set()
    for e in np.unique(edge[crowded]).tolist():
        involved = sorted(set(face_tile[edge[crowded] == e].tolist()))
        simplified = [t for t in involved if t < tasks]
        redo.update(simplified if len(simplified) < len(involved) else simplified[1:])
    return sorted(redo)


def _kept(mesh: _Welded, cells: npt.NDArray[np.int64], tasks: int) -> _TilePiece:
    """The faces pass 2 leaves as they are, as a tile of the weld (each vertex is its own source),
    with the labels and confidence pass 1 gave them."""
    keep = cells >= tasks
    used, faces = np.unique(mesh.faces[keep], return_inverse=True)
    return _TilePiece(vertices=mesh.vertices[used], faces=faces.reshape(-1, 3), labels=mesh.labels[keep],
                      instances=None if mesh.instances is None else mesh.instances[keep],
                      label_share=mesh.label_share[keep], point_counts=mesh.point_counts[keep], source=used)
