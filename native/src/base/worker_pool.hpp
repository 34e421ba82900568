// Threads for the collapse loop's costings, which come in a burst after every
// collapse. An OpenMP team waits for its next loop by spinning (libgomp's default
// when OMP_WAIT_POLICY is unset, which only the environment of the process can
// change): with a loop every millisecond its workers never sleep, a two-thread
// run took twice the CPU time of a one-thread run and, on a busy machine, more
// wall time. These workers sleep on a condition variable between bursts.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace semcollapse {

class WorkerPool {
 public:
  /// `threads` threads in all, the caller of run() one of them: threads - 1 workers.
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  /// Calls body(i, thread) for every i in [0, n), handing out `chunk` indices at a
  /// time; thread is 0 for the caller, 1... for the workers (an index into
  /// per-thread scratch). On the caller alone when `parallel` is false. Returns
  /// when every call has returned; then rethrows the first exception a call threw.
  void run(int n, int chunk, bool parallel, const std::function<void(int, int)>& body);

 private:
  void work(int thread);
  /// Takes chunks of the current burst until none is left.
  void drain(int thread);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::uint64_t burst_ = 0;  ///< counts the bursts: a worker joins each new one once
  bool stop_ = false;
  int busy_ = 0;             ///< workers inside the current burst
  // The current burst, set under mutex_ before the workers wake.
  const std::function<void(int, int)>* body_ = nullptr;
  int n_ = 0, chunk_ = 1;
  std::atomic<int> next_{0};
  std::exception_ptr error_;
};

}  // namespace semcollapse
