"""Running one simplification: the native work on a worker thread (or the caller's), its
progress, and cancelling it. Touches only the arrays of its Inputs, never bpy."""

import threading
import time
import traceback

from .native import sc


class Worker:
    """Runs the core on an Inputs: run() here or start() on a thread; then result and metrics are
    set, or error, or nothing once cancelled."""

    def __init__(self, inputs):
        self.inputs = inputs
        self.token = sc.CancelToken()
        self.cancelled = False
        self.thread = None
        self.phase, self.fraction = "starting", 0.0
        self.result = self.metrics = self.error = None
        self.started = self.seconds = None
        self._echo, self._printed = False, None

    def run(self, echo=False):
        """The native work, on any thread: sets result and metrics, or error, or nothing once cancelled.

        echo prints progress lines (for background runs, where nothing else shows progress)."""
        self._echo = echo
        self.started = time.monotonic()
        i = self.inputs
        try:
            self.result = sc.simplify(i.vertices, i.faces, i.points, i.labels, instances=i.instances,
                                      params=i.params, progress=self._progress, cancel=self.token)
            if self.cancelled:
                return
            self._progress(1.0, "evaluating")
            r = self.result
            self.metrics = sc.evaluate(i.vertices, i.faces, i.points, i.labels, r.vertices, r.faces, r.face_labels,
                                       seed=i.params.seed, unknown=i.params.unknown_label)
        except sc.Cancelled:
            pass
        except (ValueError, TypeError) as error:
            self.error = str(error)
        except Exception as error:  # a worker must hand every failure to write_back.finish(), not just die
            traceback.print_exc()
            self.error = f"semcollapse failed: {type(error).__name__}: {error}"
        self.seconds = time.monotonic() - self.started

    def _progress(self, fraction, phase):
        self.fraction, self.phase = fraction, phase
        step = (phase, int(fraction * 10))
        if self._echo and step != self._printed:
            self._printed = step
            print(f"semcollapse: {phase} {fraction:.0%}", flush=True)

    @property
    def elapsed(self):
        """Seconds since run() started (0 before)."""
        return time.monotonic() - self.started if self.started else 0.0

    @property
    def eta(self):
        """Estimated seconds left, from the progress so far (None while too early to tell)."""
        return self.elapsed * (1 - self.fraction) / self.fraction if self.fraction >= 0.02 else None

    def start(self):
        self.thread = threading.Thread(target=self.run, name="semcollapse job", daemon=True)
        self.thread.start()

    @property
    def running(self):
        return self.thread is not None and self.thread.is_alive()

    def cancel(self):
        """Stops the run (within about 100 ms) and makes sure write_back.finish() applies nothing."""
        self.cancelled = True
        self.token.cancel()
