"""The weld of a tiled run: the tiles' pieces joined into one indexed mesh by the source ids of
their locked vertices (the core's one weld, semcollapse/weld.hpp), and the corner fans that split
a vertex a tile's half-edge mesh cannot hold (the weld joins them again).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np
import numpy.typing as npt

from . import _core
from ._arrays import FloatArray, IntArray, ShareArray

@dataclass(frozen=True, eq=False)
class _TilePiece:
    """A tile's part of the result, as the weld takes it: its own faces with its vertices."""

    vertices: npt.NDArray[np.float64]
    faces: npt.NDArray[np.integer[Any]]
    """Indices into vertices."""
    labels: npt.NDArray[np.int32]
    instances: npt.NDArray[np.int32] | None
    label_share: npt.NDArray[np.float32]
    point_counts: npt.NDArray[np.int32]
    source: npt.NDArray[np.integer[Any]]
    """Each vertex's id in the pass's input (a locked vertex, or any vertex of a piece kept as it
    is), or -1: a vertex of this piece alone. Vertices with the same id become one."""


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


@dataclass(frozen=True)
class _Welded:
    vertices: FloatArray
    faces: IntArray
    labels: IntArray
    instances: IntArray | None
    label_share: ShareArray
    point_counts: IntArray
    """Both per face, as the tile that made the face gave them (TiledResult)."""


def _weld(pieces: Sequence[_TilePiece]) -> _Welded:
    """One indexed mesh: vertices with the same source id are one, every other vertex stays its tile's."""
    offsets = np.cumsum([0] + [len(tile.vertices) for tile in pieces])
    welded = _core.weld_by_id(np.concatenate([tile.vertices for tile in pieces]),
                              np.concatenate([tile.faces + offset for tile, offset in zip(pieces, offsets)])
                              .astype(np.int32),
                              np.concatenate([tile.source for tile in pieces]).astype(np.int64), "shared_first")
    with_instances = all(tile.instances is not None for tile in pieces)
    return _Welded(vertices=welded["vertices"], faces=welded["faces"],
                   labels=np.concatenate([tile.labels for tile in pieces]),
                   instances=np.concatenate([tile.instances for tile in pieces]) if with_instances else None,
                   label_share=np.concatenate([tile.label_share for tile in pieces]),
                   point_counts=np.concatenate([tile.point_counts for tile in pieces]))
