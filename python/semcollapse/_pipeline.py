"""simplify(): the whole method, with progress reporting and cancellation."""

from __future__ import annotations

import threading
from dataclasses import dataclass
from typing import Any, Callable

from . import _arrays, _core
from ._arrays import FloatArray, IntArray, ShareArray
from ._params import Params
from ._records import Record

Cancelled = _core.Cancelled

_POLL_SECONDS = 0.05
"""Period of progress reports (<= 20 Hz) and of forwarding a cancellation."""

_PHASE_SPANS = {
    "idle": (0.0, 0.0),
    "association": (0.0, 0.05),
    "division": (0.05, 0.15),
    "costs": (0.15, 0.25),
    "collapse": (0.25, 0.95),
    "labeling": (0.95, 1.0),
    "done": (1.0, 1.0),
}
"""Share of the whole run each phase roughly takes: the native fraction restarts at 0
in every phase, the reported one grows over the whole run."""


class _Reporter:
    """Turns the native per-phase progress into one non-decreasing fraction of the run."""

    def __init__(self, callback: Callable[[float, str], Any]) -> None:
        self._callback = callback
        self._phase = ""
        self._fraction = 0.0

    def poll(self, native: _core.Progress) -> None:
        phase = native.phase
        start, end = _PHASE_SPANS.get(phase, (0.0, 0.0))
        # Phase and fraction are two atomics: a phase seen for the first time may come
        # with the previous phase's fraction, so it counts from its start.
        share = min(max(native.fraction, 0.0), 1.0) if phase == self._phase else 0.0
        self._phase = phase
        self._fraction = max(self._fraction, start + (end - start) * share)
        self._callback(self._fraction, phase)

    def finish(self) -> None:
        if self._phase != "done":
            self._callback(1.0, "done")


class CancelToken:
    """Stops a running simplify() from any thread: it then raises Cancelled.

    A token stays cancelled; a run started with a cancelled token raises at once.
    """

    __slots__ = ("_event",)

    def __init__(self) -> None:
        self._event = threading.Event()

    def cancel(self) -> None:
        """Asks every run using this token to stop at the native code's next check."""
        self._event.set()

    @property
    def cancelled(self) -> bool:
        """Whether cancel() was called."""
        return self._event.is_set()


@dataclass(frozen=True, repr=False)
class RunStats(Record):
    """Counters and timings of one simplify() run."""

    input_faces: int
    repaired: str
    """What the repair did (Params.repair) as one line, e.g. "merged 12 duplicate faces"; "" when nothing needed it."""
    unsupported_labels: int
    """Points whose label too few of their neighbours share: the mesh follows their neighbours' (label_support)."""
    surface_band: float
    """The band around the input surface the points had to lie in (Params.surface_band; inf: every point)."""
    points_off_surface: int
    """Points beyond the band, left out of the run (they are still scored by evaluate)."""
    cloud_offset: float
    """Median distance of the points to the input surface (0 when not measured)."""
    surface_distances: bool
    """Whether Cg measured the points' nearest points on the input surface (the cloud lies off it; surface_distances)."""
    faces_after_division: int
    faces_divided: int
    """Faces the initial division split (paper section 6)."""
    mixed_faces_left: int
    """Faces still holding points of several labels after the division."""
    collapses: int
    svm_fits: int
    direct_searches: int
    largest_star_points: int
    """The most points the star of a costed candidate held."""
    thinned_stars: int
    """Candidates costed on an even sample of their star's points (more than about 20,000: a dense cloud on a small mesh)."""
    seconds_association: float
    seconds_division: float
    seconds_collapse: float
    seconds_labeling: float
    stop_reason: str
    """"target edges", "target ratio", "max cost" or "no legal collapse"."""


@dataclass(frozen=True, eq=False, repr=False)
class Result(Record):
    """The structured mesh simplify() made, in the input's coordinate frame."""

    vertices: FloatArray
    """(N, 3) float64."""
    faces: IntArray
    """(M, 3) int32."""
    face_labels: IntArray
    """(M,) int32; Params.unknown_label for faces with too few points."""
    face_instances: IntArray | None
    """(M,) int32, or None when no instances were given."""
    face_label_share: ShareArray
    """(M,) float32 share of each face's points (nearest to it in the result) that carry its
    label: a label's confidence; 0 for an unknown face, NaN for a face without points."""
    face_point_counts: IntArray
    """(M,) int32 points nearest to each face (0: its label came from its neighbours)."""
    stats: RunStats


def _run_params(params: Params | None, target_edges: Any, target_ratio: Any, max_cost: Any) -> Params:
    if params is None:
        run = Params()
    elif isinstance(params, Params):
        run = params.copy()
    else:
        raise TypeError(f"params: expected a semcollapse.Params, got {type(params).__name__}")
    if target_edges is not None:
        run.target_edges = _arrays.integer("target_edges", target_edges, 1)
    if target_ratio is not None:
        ratio = _arrays.real("target_ratio", target_ratio)
        if not 0 < ratio <= 1:
            raise ValueError(f"target_ratio: expected a value in (0, 1], got {ratio}")
        run.target_ratio = ratio
    if max_cost is not None:
        run.max_cost = _arrays.real("max_cost", max_cost)
    run.validate()
    return run


def _watch(call: Callable[[], Any], native: _core.Progress, progress: Callable[[float, str], Any] | None,
           cancel: CancelToken | None) -> Any:
    """Runs call() on a worker thread while this thread reports progress and forwards cancel.

    The native call releases the GIL, so this thread and any other keep running Python.
    """
    outcome: dict[str, Any] = {}
    # An Event, not Thread.join(): a join interrupted by Ctrl-C can leave Python 3.11
    # believing the thread stopped while it still runs.
    finished = threading.Event()

    def work() -> None:
        try:
            outcome["value"] = call()
        except BaseException as error:  # handed to the calling thread below
            outcome["error"] = error
        finally:
            finished.set()

    threading.Thread(target=work, name="semcollapse.simplify", daemon=True).start()
    reporter = _Reporter(progress) if progress is not None else None
    try:
        while not finished.wait(_POLL_SECONDS):
            if cancel is not None and cancel.cancelled:
                native.cancel()
            if reporter is not None:
                reporter.poll(native)
    except BaseException:
        # Ctrl-C, or the callback raised: stop the native run before the error propagates.
        native.cancel()
        finished.wait()
        raise
    if "error" in outcome:
        raise outcome.pop("error")
    if reporter is not None:
        reporter.finish()
    return outcome["value"]


def simplify(vertices: Any, faces: Any, points: Any, labels: Any, *, instances: Any = None, locked: Any = None,
             target_edges: int | None = None, target_ratio: float | None = None, max_cost: float | None = None,
             params: Params | None = None, progress: Callable[[float, str], Any] | None = None,
             cancel: CancelToken | None = None) -> Result:
    """Simplifies a dense mesh into a structured mesh guided by a labeled point cloud.

    vertices (N, 3), faces (M, 3), points (K, 3), labels (K,) and instances (K,) are
    array-likes; they are read, never modified. locked, a bool mask of N flags or an array
    of vertex ids, names vertices that keep their exact coordinates and are never removed
    (Params.lock_border locks every border vertex too); an edge between two locked vertices
    is kept as it is, so tiles simplified apart still fit together. The run stops at the first of
    target_edges, target_ratio (share of input faces kept, in (0, 1]) and max_cost
    reached; these override the same fields of params (default: Params()).

    progress(fraction, phase) is called from this thread about 20 times a second with
    a non-decreasing fraction in [0, 1], finally with (1.0, "done"); an exception it
    raises stops the run and propagates. cancel.cancel() from any thread, or Ctrl-C,
    stops the run at the native code's next check (a fraction of a second): Cancelled
    (or KeyboardInterrupt) is raised.
    Bad input raises ValueError (TypeError for a value of the wrong kind).
    """
    vertices = _arrays.coordinates("vertices", vertices)
    faces = _arrays.faces("faces", faces, len(vertices))
    points = _arrays.coordinates("points", points)
    labels = _arrays.per_item("labels", labels, len(points), "point")
    instances = _arrays.optional_per_item("instances", instances, len(points), "point")
    locked = _arrays.vertex_mask("locked", locked, len(vertices))
    run = _run_params(params, target_edges, target_ratio, max_cost)
    if progress is not None and not callable(progress):
        raise TypeError(f"progress: expected a callable, got {type(progress).__name__}")
    if cancel is not None and not isinstance(cancel, CancelToken):
        raise TypeError(f"cancel: expected a semcollapse.CancelToken, got {type(cancel).__name__}")
    if cancel is not None and cancel.cancelled:
        raise Cancelled("cancelled")

    native = _core.Progress()
    out = _watch(lambda: _core.simplify(vertices, faces, points, labels, instances, locked, run, native),
                 native, progress, cancel)
    return Result(vertices=out["vertices"], faces=out["faces"], face_labels=out["face_labels"],
                  face_instances=out["face_instances"], face_label_share=out["face_label_share"],
                  face_point_counts=out["face_point_counts"], stats=RunStats(**out["stats"]))
