#pragma once
// One parallel loop for libdes and its users: indices handed out one at a time from an
// atomic counter to a few threads, the caller's among them (a work queue without a
// queue). O(count) calls of the body plus O(threads) thread starts.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "des/support/interrupt.h"

namespace des {

/// How many workers parallel_for(count, threads, ...) uses: `threads` (0: one per
/// hardware thread), at most one per index, at least one. Workers are numbered from 0.
inline unsigned parallel_workers(std::size_t count, unsigned threads) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  return static_cast<unsigned>(std::max<std::size_t>(1, std::min<std::size_t>(threads, count)));
}

/// Calls body(worker, k) once for every k < count, on parallel_workers(count, threads)
/// threads, of which the calling thread is worker 0; with one worker everything runs
/// inline, in index order. After a body throws, no further indices are started; once
/// all threads have stopped, the first exception caught is rethrown here. Results that
/// must not depend on the thread count are the body's business (write by index, merge
/// in index order). The caller's stop flag (des/support/interrupt.h) is watched by every worker
/// before each index.
template <class Body>
void parallel_for(std::size_t count, unsigned threads, const Body& body) {
  const unsigned workers = parallel_workers(count, threads);
  if (workers == 1) {
    for (std::size_t k = 0; k < count; ++k) {
      throw_if_stop_requested();
      body(0u, k);
    }
    return;
  }
  const std::atomic<bool>* const stop = current_stop_flag();
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto work = [&](unsigned worker) {
    std::optional<StopScope> scope;
    if (stop && worker != 0) scope.emplace(*stop);
    for (;;) {
      const std::size_t k = next.fetch_add(1, std::memory_order_relaxed);
      if (k >= count) return;
      try {
        throw_if_stop_requested();
        body(worker, k);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next.store(count, std::memory_order_relaxed);
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  try {
    pool.reserve(workers - 1);
    for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work, w);
  } catch (...) {
    // Threads already started finish what they took; nothing new is handed out.
    next.store(count, std::memory_order_relaxed);
    for (std::thread& thread : pool) thread.join();
    throw;
  }
  work(0);
  for (std::thread& thread : pool) thread.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace des
