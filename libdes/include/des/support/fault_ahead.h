#pragma once
// Faulting in the pages of arrays that are filled front to back, a window ahead of the
// fill, on a background thread. Backing fresh memory is the kernel's (and on a virtual
// machine the hypervisor's) work, about a second per GiB on the machines this was
// measured on, and it otherwise stalls the thread that fills the array; here it runs on
// another core. Populating changes no content, so the two threads never disagree on
// what the array holds. Part of the platform module: with the tuning switch off
// (platform.h) nothing is followed. O(bytes populated), at most one window beyond the
// fill.

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace des::detail {

class FaultAhead {
 public:
  explicit FaultAhead(std::size_t arrays);
  FaultAhead(const FaultAhead&) = delete;
  FaultAhead& operator=(const FaultAhead&) = delete;
  ~FaultAhead() { stop(); }

  /// Array `array` now lives at [data, data + capacity), of which the first `filled`
  /// bytes are in use. Arrays too small to gain are not followed.
  void track(std::size_t array, const void* data, std::size_t capacity, std::size_t filled);
  /// Before the storage of `array` is freed or moved: waits until no page of it is being
  /// populated, and stops following it.
  void forget(std::size_t array);
  /// The first `filled` bytes of `array` are in use; cheap unless the window must move.
  void filled(std::size_t array, std::size_t filled) {
    if (filled >= wake_[array]) advance(array, filled);
  }
  /// Populates all of `array` (tracked), for an array about to be written in random
  /// order.
  void populate_whole(std::size_t array);
  /// Forgets every array and ends the background thread.
  void stop();

 private:
  struct Range {
    std::uintptr_t next = 0, end = 0;  // next page to populate, end of the storage
    std::uintptr_t target = 0;         // populate up to here
    std::uintptr_t data = 0;
    bool busy = false;                 // a chunk of it is being populated
  };
  void advance(std::size_t array, std::size_t filled);
  void run();

  // Main thread only: the fill at which `filled` next moves the window.
  std::vector<std::size_t> wake_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Range> ranges_;
  std::size_t turn_ = 0;  // round robin over the arrays
  bool stopping_ = false;
  bool unsupported_ = false;  // the kernel cannot populate on request, or tuning is off
  std::thread thread_;
};

}  // namespace des::detail
