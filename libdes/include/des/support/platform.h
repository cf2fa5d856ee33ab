#pragma once
// Where libdes adapts to the machine: the switch DES_PLATFORM_TUNING (docs/install.md)
// and the atomic writer's file system calls, through which tests inject failures. O(1)
// per call on top of the system call.

#include <sys/types.h>

#include <cstddef>
#include <cstdint>

namespace des::platform {

/// Whether the measured machine-specific tuning is on: DES_PLATFORM_TUNING=0 turns it
/// off, any other value or none leaves it on. Read at each call, so that every large
/// array or file follows the environment of the moment; the callers are far from any
/// hot loop.
bool tuning_enabled();

/// open(2) of a new file for writing; -1 and errno on failure.
int open_new(const char* path, int flags, mode_t mode);
/// One write(2); -1 and errno on failure, else the bytes written (possibly fewer).
ssize_t write(int fd, const void* data, std::size_t size);
/// fsync(2); 0 or -1 and errno.
int fsync(int fd);
/// rename(2); 0 or -1 and errno.
int rename(const char* from, const char* to);
/// Turns direct I/O on or off for `fd`; whether the file is now in that mode. Turning it
/// on needs the tuning switch and a file system that accepts it.
bool set_direct_io(int fd, bool on);
/// Starts writeback of [from, to) without waiting for it, when the tuning switch is on;
/// a hint only.
void start_writeback(int fd, off_t from, off_t to);

/// The calls above through which a failure can be injected.
enum class SystemCall : std::uint8_t { open = 1, write, fsync, rename };

/// For tests: the `nth` call of `call` from now (1 = the next one) fails with `error`,
/// without reaching the system; for a write, `error` 0 instead writes only the first
/// half of its bytes (a short write). Replaces any injection not yet triggered. Normal
/// runs pay one relaxed load of a counter that stays zero.
void inject_failure(SystemCall call, std::uint64_t nth, int error);
/// Whether an injected failure is still waiting for its call.
bool injected_failure_pending();
/// Withdraws an injection that has not been triggered.
void clear_injected_failure();

}  // namespace des::platform
