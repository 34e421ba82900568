// The collapse loop's threads: every index once, on the threads asked for, errors carried back.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <set>
#include <stdexcept>
#include <vector>

#include "base/worker_pool.hpp"

using namespace semcollapse;

TEST(WorkerPool, CallsEveryIndexOnceInEachOfManyBursts) {
  WorkerPool pool(3);
  ASSERT_EQ(pool.threads(), 3);
  for (int burst = 0; burst < 2000; ++burst) {  // the loop's pattern: a burst after every collapse
    const int n = burst % 7 + 1;
    std::vector<std::atomic<int>> calls(n);
    std::atomic<int> bad_thread{0};
    pool.run(n, 1, true, [&](int i, int thread) {
      ++calls[i];
      if (thread < 0 || thread >= 3) ++bad_thread;
    });
    for (int i = 0; i < n; ++i) ASSERT_EQ(calls[i], 1) << "burst " << burst << " index " << i;
    ASSERT_EQ(bad_thread, 0);
  }
}

TEST(WorkerPool, HandsOutChunks) {
  WorkerPool pool(2);
  std::vector<std::atomic<int>> calls(1000);
  pool.run(1000, 64, true, [&](int i, int) { ++calls[i]; });
  for (const auto& c : calls) EXPECT_EQ(c, 1);
}

TEST(WorkerPool, RunsOnTheCallerAloneWhenNotParallel) {
  WorkerPool pool(2);
  std::set<int> threads;
  pool.run(50, 1, false, [&](int, int thread) { threads.insert(thread); });  // unguarded: one thread only
  EXPECT_EQ(threads, std::set<int>{0});
}

TEST(WorkerPool, RunsTwoCallsAtOnceOnTwoThreads) {
  // Each call waits for the other to start: on one thread the first would wait for ever.
  WorkerPool pool(2);
  std::mutex m;
  std::condition_variable cv;
  int started = 0;
  std::set<int> threads;
  bool met = true;
  pool.run(2, 1, true, [&](int, int thread) {
    std::unique_lock<std::mutex> lock(m);
    threads.insert(thread);
    ++started;
    cv.notify_all();
    if (!cv.wait_for(lock, std::chrono::seconds(30), [&] { return started == 2; })) met = false;
  });
  EXPECT_TRUE(met);
  EXPECT_EQ(threads, (std::set<int>{0, 1}));
}

TEST(WorkerPool, RethrowsAnErrorAfterTheOtherCallsFinished) {
  WorkerPool pool(2);
  std::atomic<int> finished{0};
  EXPECT_THROW(pool.run(100, 1, true,
                        [&](int i, int) {
                          if (i == 10) throw std::runtime_error("bad edge");
                          ++finished;
                        }),
               std::runtime_error);
  EXPECT_EQ(finished, 99);
  std::atomic<int> again{0};  // and the pool still works
  pool.run(10, 1, true, [&](int, int) { ++again; });
  EXPECT_EQ(again, 10);
}

TEST(WorkerPool, OneThreadHasNoWorkers) {
  WorkerPool pool(1);
  EXPECT_EQ(pool.threads(), 1);
  int sum = 0;
  pool.run(4, 1, true, [&](int i, int thread) { sum += i + 10 * thread; });
  EXPECT_EQ(sum, 6);
}
