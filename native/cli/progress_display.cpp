// The run's progress on stderr and its cancellation by Ctrl-C: see progress_display.hpp.

#include "progress_display.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <future>
#include <iomanip>
#include <iostream>
#include <thread>

namespace semcollapse_cli {

sc::Progress g_progress;

namespace {

extern "C" void on_interrupt(int) { g_progress.cancel(); }

/// The run's progress on stderr: redrawn in place on a terminal; otherwise (logs)
/// one line per phase change and per 10 %.
class ProgressDisplay {
 public:
  explicit ProgressDisplay(bool enabled) : enabled_(enabled), terminal_(isatty(STDERR_FILENO)) {}

  void update(const sc::Progress& progress) {
    const sc::Phase phase = progress.phase();
    if (!enabled_ || phase == sc::Phase::Idle) return;
    const int percent = std::clamp(static_cast<int>(progress.fraction() * 100), 0, 100);
    if (terminal_) {
      std::cerr << "\r" << sc::phase_name(phase) << " " << std::setw(3) << percent << "%\x1b[K" << std::flush;
      drawn_ = true;
    } else if (phase != phase_ || percent / 10 != decile_) {
      std::cerr << sc::phase_name(phase) << " " << percent << "%" << std::endl;
      phase_ = phase;
      decile_ = percent / 10;
    }
  }
  /// Clears the redrawn line so that what follows starts on a clean one.
  void finish() {
    if (drawn_) std::cerr << "\r\x1b[K" << std::flush;
  }

 private:
  bool enabled_, terminal_, drawn_ = false;
  sc::Phase phase_ = sc::Phase::Idle;
  int decile_ = -1;
};

}  // namespace

void cancel_on_interrupt() {
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  action.sa_flags = SA_RESETHAND;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
}

sc::Result run_with_progress(const sc::Mesh& mesh, const sc::PointCloud& cloud, const sc::Params& params,
                             bool show_progress) {
  std::packaged_task<sc::Result()> task([&] { return sc::simplify(mesh, cloud, params, &g_progress); });
  std::future<sc::Result> result = task.get_future();
  std::thread worker(std::move(task));
  ProgressDisplay display(show_progress);
  while (result.wait_for(std::chrono::milliseconds(100)) != std::future_status::ready) display.update(g_progress);
  worker.join();
  display.finish();
  g_progress.check();  // even when the run ended meanwhile: the user asked not to write
  return result.get();
}

}  // namespace semcollapse_cli
