"""Running a tiled run's tile jobs on Dask: the client (a given one or a local cluster), a few
tasks per worker in flight, and the progress callback with its ETA."""

from __future__ import annotations

import os
import time
import uuid
from contextlib import contextmanager
from typing import Any, Callable, Iterator

from ._tiles_job import _run_tile, _SimplifiedTile, _TileJob

_IN_FLIGHT_PER_WORKER = 2
"""Tiles submitted ahead per worker thread: the client holds only these tiles' inputs."""

Progress = Callable[[int, int, "float | None"], Any]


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


def _run_pass(client: Any, jobs: Iterator[_TileJob], tracker: _Tracker) -> list[_SimplifiedTile]:
    """Runs the tile jobs as Dask tasks, a few per worker at a time; results in job order."""
    from distributed import as_completed

    window = _IN_FLIGHT_PER_WORKER * max(sum(client.nthreads().values()), 1)
    order: dict[str, int] = {}
    results: dict[int, _SimplifiedTile] = {}
    running = as_completed()

    def collect(future: Any) -> None:
        result = future.result()
        results[order[future.key]] = result
        tracker.tile_done(result.stats.points)
        future.release()

    for job in jobs:
        # One key per tile and run: a task retried after a lost worker is the same tile.
        key = f"semcollapse-{tracker.run}-{job.pass_number}-{job.column}-{job.row}-{job.ring}"
        order[key] = len(order)
        running.add(client.submit(_run_tile, job, key=key, retries=2))
        while running.count() >= window:
            collect(next(running))
    for future in running:
        collect(future)
    return [results[k] for k in sorted(results)]


def local_client(workers: int | None) -> Any:
    """A distributed.Client of a new LocalCluster: `workers` processes (default: one per core) of one thread."""
    from distributed import Client, LocalCluster

    cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1, processes=True)
    return Client(cluster)


@contextmanager
def _dask_client(client: Any, workers: int | None) -> Iterator[Any]:
    """`client`, or else one of a new LocalCluster (see local_client), closed with it at the end."""
    if client is not None:
        yield client
        return
    own = local_client(workers)
    try:
        yield own
    finally:
        cluster = own.cluster
        own.close()
        cluster.close()
