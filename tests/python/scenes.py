"""Scenes the Python tests build from numpy alone (a module of its own: test
modules import it by name, which is ambiguous for conftest.py across test folders)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Scene:
    """Mesh and labeled points as arrays."""

    vertices: np.ndarray
    faces: np.ndarray
    points: np.ndarray
    labels: np.ndarray
    instances: np.ndarray | None = None


def make_plane(cells: int = 16, samples: int = 64) -> Scene:
    """The unit square in z = 0 as a cells x cells grid of triangle pairs, and a
    samples x samples lattice of points labeled 1 where x < 0.4, else 2."""
    ticks = np.linspace(0.0, 1.0, cells + 1)
    x, y = np.meshgrid(ticks, ticks, indexing="xy")
    vertices = np.column_stack([x.ravel(), y.ravel(), np.zeros(x.size)])
    corner = (np.arange(cells)[None, :] + (cells + 1) * np.arange(cells)[:, None]).ravel()
    faces = np.concatenate([np.column_stack([corner, corner + 1, corner + cells + 2]),
                            np.column_stack([corner, corner + cells + 2, corner + cells + 1])]).astype(np.int32)
    centres = (np.arange(samples) + 0.5) / samples
    px, py = np.meshgrid(centres, centres, indexing="xy")
    points = np.column_stack([px.ravel(), py.ravel(), np.zeros(px.size)])
    labels = np.where(points[:, 0] < 0.4, 1, 2).astype(np.int32)
    return Scene(vertices, faces, points, labels)
