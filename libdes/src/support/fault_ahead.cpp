// Background population of arrays filled front to back (see fault_ahead.h).
// O(bytes populated); the filling thread pays one comparison per call of filled().

#include "des/support/fault_ahead.h"

#include <sys/mman.h>

#include <algorithm>
#include <cerrno>
#include <limits>

#include "des/support/platform.h"

namespace des::detail {

namespace {

constexpr std::uintptr_t kPage = 4096;
// Chunks end on huge-page boundaries, so that each fault can take a whole huge page.
constexpr std::uintptr_t kChunk = std::uintptr_t{2} << 20;
// Far enough ahead that the filling thread never catches up, since populating runs faster
// than filling (docs/benchmarks.md, where a 10 M-state run spends its time), near enough
// to cost little memory.
constexpr std::size_t kWindow = std::size_t{32} << 20;
constexpr std::size_t kSmallest = std::size_t{8} << 20;
constexpr std::size_t kNever = std::numeric_limits<std::size_t>::max();

std::uintptr_t page_up(std::uintptr_t a) { return (a + kPage - 1) & ~(kPage - 1); }
std::uintptr_t page_down(std::uintptr_t a) { return a & ~(kPage - 1); }

}  // namespace

FaultAhead::FaultAhead(std::size_t arrays)
    : wake_(arrays, kNever), ranges_(arrays), unsupported_(!platform::tuning_enabled()) {
#ifndef MADV_POPULATE_WRITE
  unsupported_ = true;
#endif
}

void FaultAhead::track(std::size_t array, const void* data, std::size_t capacity,
                       std::size_t filled) {
  forget(array);
  if (capacity < kSmallest) return;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (unsupported_) return;
    Range& range = ranges_[array];
    range.data = begin;
    range.next = page_up(begin + filled);
    range.end = page_down(begin + capacity);
    range.target = std::min(range.end, page_down(begin + filled + kWindow));
    if (!thread_.joinable()) thread_ = std::thread([this] { run(); });
  }
  changed_.notify_all();
  wake_[array] = filled + kWindow / 2;
}

void FaultAhead::forget(std::size_t array) {
  wake_[array] = kNever;
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return !ranges_[array].busy; });
  ranges_[array] = Range{};
}

void FaultAhead::advance(std::size_t array, std::size_t filled) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    Range& range = ranges_[array];
    range.target = std::min(range.end, page_down(range.data + filled + kWindow));
  }
  changed_.notify_all();
  wake_[array] = filled + kWindow / 2;
}

void FaultAhead::populate_whole(std::size_t array) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ranges_[array].target = ranges_[array].end;
  }
  changed_.notify_all();
  wake_[array] = kNever;
}

void FaultAhead::stop() {
  std::fill(wake_.begin(), wake_.end(), kNever);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  std::fill(ranges_.begin(), ranges_.end(), Range{});
  stopping_ = false;
}

void FaultAhead::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    Range* range = nullptr;
    for (std::size_t i = 0; i < ranges_.size() && !range; ++i) {
      Range& candidate = ranges_[(turn_ + i) % ranges_.size()];
      if (candidate.next < candidate.target) range = &candidate;
    }
    if (!range || unsupported_) {
      changed_.wait(lock);
      continue;
    }
    turn_ = (turn_ + 1) % ranges_.size();
    const std::uintptr_t begin = range->next;
    const std::uintptr_t end = std::min(range->target, (begin + kChunk) & ~(kChunk - 1));
    range->busy = true;
    lock.unlock();
    bool done = true;
#ifdef MADV_POPULATE_WRITE
    done = ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_WRITE) == 0;
    const bool unsupported = !done && errno == EINVAL;
#else
    const bool unsupported = true;
#endif
    lock.lock();
    range->busy = false;
    // Out of memory, or a kernel without the request: the filling thread faults the
    // pages itself, as it would without this class.
    if (done)
      range->next = end;
    else
      range->next = range->end;
    unsupported_ = unsupported_ || unsupported;
    changed_.notify_all();
  }
}

}  // namespace des::detail
