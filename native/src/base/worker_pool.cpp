#include "base/worker_pool.hpp"

#include <algorithm>
#include <utility>

namespace semcollapse {

WorkerPool::WorkerPool(int threads) {
  for (int t = 1; t < threads; ++t) workers_.emplace_back([this, t] { work(t); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& w : workers_) w.join();
}

void WorkerPool::run(int n, int chunk, bool parallel, const std::function<void(int, int)>& body) {
  if (!parallel || workers_.empty()) {
    for (int i = 0; i < n; ++i) body(i, 0);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    body_ = &body;
    n_ = n;
    chunk_ = std::max(chunk, 1);
    next_ = 0;
    busy_ = static_cast<int>(workers_.size());
    ++burst_;
  }
  wake_.notify_all();
  drain(0);
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return busy_ == 0; });  // no worker still reads this burst
  body_ = nullptr;
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void WorkerPool::work(int thread) {
  std::uint64_t seen = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stop_ || burst_ != seen; });
    if (stop_) return;
    seen = burst_;
    lock.unlock();
    drain(thread);
    lock.lock();
    if (--busy_ == 0) done_.notify_one();
  }
}

void WorkerPool::drain(int thread) {
  for (int begin; (begin = next_.fetch_add(chunk_)) < n_;) {
    for (int i = begin, end = std::min(n_, begin + chunk_); i < end; ++i) {
      try {
        (*body_)(i, thread);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!error_) error_ = std::current_exception();
      }
    }
  }
}

}  // namespace semcollapse
