"""The partition of a tiled run: which cell of a grid (pass 1) or of the bands along its cuts
(pass 2) each face and point falls in, and the cut vertices between cells; read in chunks, so
that a pass over a memory-mapped file holds only a chunk at a time."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Iterator

import numpy as np
import numpy.typing as npt

from ._mapped import MappedPoints

_CHUNK = 1 << 20
"""Faces or points handled at once while partitioning: bounds the memory of a pass over a file."""
_BAND = 0.1
"""Pass 2 simplifies the faces this share of a tile or closer to a pass-1 cut."""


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
    """Each point's cell; -1 (no cell) for a withheld or noise one, which no tile takes."""
    cells = np.empty(points.count, np.int64)
    for part in _chunks(points.count):
        cells[part] = np.where(points.left_out(part.start, part.stop), -1, cell_of(points.xy(part.start, part.stop)))
    return cells


def _bounds(vertices: npt.NDArray[Any]) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    lo = np.full(3, np.inf)
    hi = np.full(3, -np.inf)
    for part in _chunks(len(vertices)):
        chunk = np.asarray(vertices[part], np.float64)
        if not np.isfinite(chunk).all():
            raise ValueError("mesh: a vertex coordinate is not finite (NaN or infinity)")
        lo, hi = np.minimum(lo, chunk.min(axis=0)), np.maximum(hi, chunk.max(axis=0))
    return lo, hi

