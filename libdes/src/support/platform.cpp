// The tuning switch and the injectable file system calls (see platform.h). The pending
// injection lives in one atomic word (countdown, call, errno), so an uninjected call
// costs one relaxed load. O(1) per call.

#include "des/support/platform.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace des::platform {

namespace {

// Bits 0-15 errno, 16-23 the call, 24-63 how many calls of it until the injected one.
std::atomic<std::uint64_t> injection{0};
constexpr std::uint64_t kErrorBits = 0xffff;
constexpr unsigned kCallShift = 16, kCountShift = 24;

enum class Injected { none, failure, short_write };

// Whether this call of `call` is the injected one; sets errno for a failure.
Injected injected(SystemCall call) {
  std::uint64_t word = injection.load(std::memory_order_relaxed);
  while (word != 0) {
    if (((word >> kCallShift) & 0xff) != static_cast<std::uint64_t>(call)) return Injected::none;
    const std::uint64_t count = word >> kCountShift;
    const std::uint64_t next = count > 1 ? word - (std::uint64_t{1} << kCountShift) : 0;
    if (injection.compare_exchange_weak(word, next, std::memory_order_relaxed)) {
      if (count > 1) return Injected::none;
      const int error = static_cast<int>(word & kErrorBits);
      if (error == 0) return Injected::short_write;
      errno = error;
      return Injected::failure;
    }
  }
  return Injected::none;
}

}  // namespace

bool tuning_enabled() {
  const char* value = std::getenv("DES_PLATFORM_TUNING");
  return value == nullptr || std::strcmp(value, "0") != 0;
}

int open_new(const char* path, int flags, mode_t mode) {
  if (injected(SystemCall::open) == Injected::failure) return -1;
  return ::open(path, flags, mode);
}

ssize_t write(int fd, const void* data, std::size_t size) {
  switch (injected(SystemCall::write)) {
    case Injected::failure: return -1;
    case Injected::short_write: return ::write(fd, data, size / 2);
    case Injected::none: break;
  }
  return ::write(fd, data, size);
}

int fsync(int fd) {
  if (injected(SystemCall::fsync) == Injected::failure) return -1;
  return ::fsync(fd);
}

int rename(const char* from, const char* to) {
  if (injected(SystemCall::rename) == Injected::failure) return -1;
  return std::rename(from, to);
}

bool set_direct_io(int fd, bool on) {
#ifdef O_DIRECT
  if (on && !tuning_enabled()) return false;
  const int flags = ::fcntl(fd, F_GETFL);
  return flags != -1 && ::fcntl(fd, F_SETFL, on ? flags | O_DIRECT : flags & ~O_DIRECT) == 0;
#else
  (void)fd;
  (void)on;
  return false;
#endif
}

void start_writeback(int fd, off_t from, off_t to) {
#ifdef SYNC_FILE_RANGE_WRITE
  // Where the file system declines, fsync does all the work.
  if (tuning_enabled()) ::sync_file_range(fd, from, to - from, SYNC_FILE_RANGE_WRITE);
#else
  (void)fd;
  (void)from;
  (void)to;
#endif
}

void inject_failure(SystemCall call, std::uint64_t nth, int error) {
  const std::uint64_t count = nth == 0 ? 1 : nth;
  injection.store((count << kCountShift) |
                      (std::uint64_t{static_cast<std::uint8_t>(call)} << kCallShift) |
                      (static_cast<std::uint64_t>(error) & kErrorBits),
                  std::memory_order_relaxed);
}

bool injected_failure_pending() { return injection.load(std::memory_order_relaxed) != 0; }

void clear_injected_failure() { injection.store(0, std::memory_order_relaxed); }

}  // namespace des::platform
