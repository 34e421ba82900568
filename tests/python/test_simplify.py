import signal
import subprocess
import sys
import threading
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

import semcollapse as sc
from scenes import Scene, make_plane

FAST = sc.Params(threads=1)  # small inputs: sparing thread start-ups on a busy machine
TILE_EDGES = 400


def run(scene, **kwargs):
    return sc.simplify(scene.vertices, scene.faces, scene.points, scene.labels, instances=scene.instances, **kwargs)


def edge_count(faces):
    edges = np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
    return len(np.unique(edges, axis=0))


def test_result_and_stats(plane):
    result = run(plane, target_edges=60, params=FAST)
    assert result.vertices.dtype == np.float64 and result.vertices.shape[1] == 3
    assert result.faces.dtype == np.int32 and result.faces.min() >= 0 and result.faces.max() < len(result.vertices)
    assert result.face_labels.dtype == np.int32 and result.face_labels.shape == (len(result.faces),)
    assert {1, 2} <= set(result.face_labels.tolist()) <= {1, 2, -1}  # -1: too few points
    assert result.face_instances is None
    assert edge_count(result.faces) <= 60

    stats = result.stats
    assert isinstance(stats, sc.RunStats)
    assert stats.input_faces == 512 and stats.faces_divided > 0
    assert stats.faces_after_division >= 512 + stats.faces_divided  # a split adds at least one face
    assert stats.collapses > 0 and stats.stop_reason == "target edges"
    assert set(stats.as_dict()) == {
        "input_faces", "repaired", "unsupported_labels", "surface_band", "points_off_surface", "cloud_offset", "surface_distances", "faces_after_division", "faces_divided", "mixed_faces_left", "collapses", "svm_fits",
        "direct_searches", "largest_star_points", "thinned_stars",
        "seconds_association", "seconds_division", "seconds_collapse", "seconds_labeling", "stop_reason"}
    assert all(stats.as_dict()[f"seconds_{phase}"] >= 0 for phase in ("association", "division", "collapse", "labeling"))


def test_face_labels_are_the_majority_of_the_points(plane):
    result = run(plane, target_edges=60, params=FAST)
    np.testing.assert_array_equal(result.face_labels,
                                  sc.label_faces(result.vertices, result.faces, plane.points, plane.labels))


def test_label_share_and_point_counts_are_those_of_the_final_association():
    """A noisy label moves into a face without shaping it: that face's support drops below 1."""
    scene = make_plane(16, 64)
    labels = scene.labels.copy()
    labels[np.flatnonzero(scene.points[:, 0] > 0.8)[::97]] = 7  # scattered wrong labels
    result = sc.simplify(scene.vertices, scene.faces, scene.points, labels, target_edges=80, params=FAST)
    support, counts = result.face_label_share, result.face_point_counts
    assert support.dtype == np.float32 and support.shape == (len(result.faces),)
    assert counts.dtype == np.int32 and counts.shape == (len(result.faces),)
    assert counts.sum() == len(scene.points)  # every point is nearest to one face
    assert np.array_equal(np.isnan(support), counts == 0)
    held = ~np.isnan(support)
    assert np.all((support[held] >= 0) & (support[held] <= 1))
    assert np.all(support[result.face_labels == -1][counts[result.face_labels == -1] > 0] == 0)
    # share x count is the number of the face's points carrying its label
    agreeing = np.rint(support[held] * counts[held])
    assert np.all(np.abs(agreeing - support[held] * counts[held]) < 1e-3)
    labeled = result.face_labels[held] != -1
    assert np.all(agreeing[labeled] >= 1)  # a face's label is its points' majority
    assert np.any(support[held] < 1) and np.any(support[held] == 1)


def test_instances_label_faces_too():
    scene = make_plane(8, 32)
    instances = np.where(scene.points[:, 1] < 0.5, 10, 20) + scene.labels
    result = sc.simplify(scene.vertices, scene.faces, scene.points, scene.labels, instances=instances,
                         target_edges=60, params=sc.Params(threads=1, boundaries="both"))
    assert set(result.face_instances.tolist()) <= {11, 12, 21, 22, -1}
    assert len(set(result.face_instances.tolist()) - {-1}) == 4


def test_target_ratio(plane):
    result = run(plane, target_ratio=0.25, params=FAST)
    assert len(result.faces) <= 0.25 * 512 and result.stats.stop_reason == "target ratio"


def test_inputs_are_left_untouched(plane):
    copies = [a.copy() for a in (plane.vertices, plane.faces, plane.points, plane.labels)]
    run(plane, target_edges=60, params=FAST)
    for original, copy in zip((plane.vertices, plane.faces, plane.points, plane.labels), copies):
        np.testing.assert_array_equal(original, copy)


def test_round_trip_matches_the_cli(tile_paths, cli, tmp_path):
    """The CLI and the package simplify the same files into the same structured mesh."""
    out = tmp_path / "structured.ply"
    cli_run = subprocess.run([str(cli), "simplify", str(tile_paths[0]), str(tile_paths[1]), "-o", str(out),
                              "--edges", str(TILE_EDGES), "--threads", "1", "--no-metrics", "--quiet"],
                             capture_output=True, text=True, timeout=600)
    assert cli_run.returncode == 0, cli_run.stderr
    written = sc.read_mesh(out)

    mesh, cloud = sc.read_mesh(tile_paths[0]), sc.read_points(tile_paths[1])
    result = sc.simplify(mesh.vertices, mesh.faces, cloud.points, cloud.labels, instances=cloud.instances,
                         target_edges=TILE_EDGES, params=FAST)
    assert written.double_precision  # the input stores doubles: no rounding on the way
    np.testing.assert_array_equal(written.vertices, result.vertices)
    np.testing.assert_array_equal(written.faces, result.faces)
    np.testing.assert_array_equal(written.face_labels, result.face_labels)
    np.testing.assert_array_equal(written.face_instances, result.face_instances)
    assert edge_count(result.faces) <= TILE_EDGES


@dataclass
class Observed:
    result: sc.Result
    calls: list  # (fraction, phase, thread id, time)
    ticks: list  # times a pure-Python thread ran during the run
    start: float
    end: float


@pytest.fixture(scope="module")
def observed(example_paths):
    """One run of the whole example (a few seconds: long enough to watch) with a
    progress callback, while another Python thread ticks."""
    mesh, cloud = sc.read_mesh(example_paths[0]), sc.read_points(example_paths[1])
    scene = Scene(mesh.vertices, mesh.faces, cloud.points, cloud.labels, cloud.instances)
    calls, ticks, stop = [], [], threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.002)

    ticker = threading.Thread(target=tick)
    ticker.start()
    start = time.perf_counter()
    try:
        result = run(scene, target_edges=12000,
                     progress=lambda f, p: calls.append((f, p, threading.get_ident(), time.perf_counter())))
    finally:
        end = time.perf_counter()
        stop.set()
        ticker.join()
    return Observed(result, calls, ticks, start, end)


def test_progress_is_reported_from_the_calling_thread(observed):
    fractions = [f for f, *_ in observed.calls]
    assert len(observed.calls) >= 3
    assert all(0 <= f <= 1 for f in fractions)
    assert fractions == sorted(fractions), "fractions must not decrease"
    assert observed.calls[-1][:2] == (1.0, "done")
    assert {phase for _, phase, *_ in observed.calls} >= {"collapse", "done"}
    assert {thread for *_, thread, _ in observed.calls} == {threading.get_ident()}
    # Bounded rate: about 20 calls a second at most, whatever the run's length.
    assert len(observed.calls) <= 25 * (observed.end - observed.start) + 2


def test_gil_is_released_during_the_run(observed):
    # The other thread kept running Python all along: it ticked in every fifth of the run.
    span = observed.end - observed.start
    fifths = {int(5 * (t - observed.start) / span) for t in observed.ticks if observed.start < t < observed.end}
    assert fifths == set(range(5)), "another Python thread was held up during the run"


def test_progress_callback_error_stops_the_run(plane):
    def fail(fraction, phase):
        raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        run(plane, target_edges=60, params=FAST, progress=fail)


def test_cancel_from_another_thread(tile):
    token, entered = sc.CancelToken(), threading.Event()
    cancelled_at = []

    phases = []

    def watch(fraction, phase):
        phases.append(phase)
        if phase == "collapse":
            entered.set()

    def cancel_in_collapse():
        entered.wait(600)
        cancelled_at.append(time.perf_counter())
        token.cancel()

    canceller = threading.Thread(target=cancel_in_collapse)
    canceller.start()
    copies = [a.copy() for a in (tile.vertices, tile.faces, tile.points, tile.labels)]
    try:
        with pytest.raises(sc.Cancelled):
            run(tile, target_edges=TILE_EDGES, params=FAST, progress=watch, cancel=token)
    finally:
        entered.set()
        canceller.join()
    assert token.cancelled and cancelled_at
    assert "collapse" in phases and "labeling" not in phases and "done" not in phases  # stopped in the collapse
    for original, copy in zip((tile.vertices, tile.faces, tile.points, tile.labels), copies):
        np.testing.assert_array_equal(original, copy)


def test_cancelled_token_raises_at_once(plane):
    token = sc.CancelToken()
    token.cancel()
    calls = []
    with pytest.raises(sc.Cancelled):
        run(plane, target_edges=60, params=FAST, cancel=token, progress=lambda *call: calls.append(call))
    assert calls == []  # the run never started
    assert issubclass(sc.Cancelled, Exception)


CTRL_C_CHILD = """
import signal
import sys
# Python leaves SIGINT ignored when it starts so (a background job of a script): take Ctrl-C as a terminal gives it.
signal.signal(signal.SIGINT, signal.default_int_handler)
sys.path[:0] = [{python!r}, {tests!r}]
import semcollapse as sc
from scenes import Scene, make_plane

scene = make_plane(32, 128)
told = []

def report(fraction, phase):
    if phase == "collapse" and not told:
        told.append(print("collapse", flush=True))

try:
    sc.simplify(scene.vertices, scene.faces, scene.points, scene.labels, target_edges=60,
                params=sc.Params(threads=1), progress=report)
except KeyboardInterrupt:
    print("interrupted", flush=True)
"""


def test_ctrl_c_stops_the_native_run(build_dir):
    """SIGINT mid-run raises KeyboardInterrupt, and the native run ends with it (else the
    interpreter would abort at exit with the worker still inside native code)."""
    script = CTRL_C_CHILD.format(python=str(build_dir / "python"), tests=str(Path(__file__).parent))
    child = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert child.stdout.readline().strip() == "collapse"
        child.send_signal(signal.SIGINT)
        interrupted_at = time.perf_counter()
        out, err = child.communicate(timeout=60)
    finally:
        child.kill()
    assert time.perf_counter() - interrupted_at < 2
    assert (child.returncode, out.strip(), err) == (0, "interrupted", "")


def _rows(vertices):
    return {tuple(v) for v in vertices.tolist()}


def test_locked_vertices_stay_put_as_a_mask_or_as_ids(plane):
    ids = np.arange(0, len(plane.vertices), 5)
    mask = np.zeros(len(plane.vertices), dtype=bool)
    mask[ids] = True
    by_mask = run(plane, target_edges=60, params=FAST, locked=mask)
    by_ids = run(plane, target_edges=60, params=FAST, locked=ids)
    assert _rows(plane.vertices[ids]) <= _rows(by_mask.vertices)
    np.testing.assert_array_equal(by_mask.vertices, by_ids.vertices)
    np.testing.assert_array_equal(by_mask.faces, by_ids.faces)
    free = run(plane, target_edges=60, params=FAST)
    assert not _rows(plane.vertices[ids]) <= _rows(free.vertices)  # the lock is what kept them


@pytest.mark.parametrize("locked, message", [
    (np.zeros(5, dtype=bool), "the mask has 5 flags"),
    ([0, 3, 10_000], "vertex id 10000"),
    ([-1], "vertex id -1"),
    ([0.5], "expected integers"),
    (np.zeros((2, 2), dtype=int), "one-dimensional"),
    (["a"], "bool mask or integer vertex ids"),
])
def test_bad_locked_is_a_value_error(plane, locked, message):
    with pytest.raises(ValueError, match=message):
        run(plane, target_edges=60, params=FAST, locked=locked)
