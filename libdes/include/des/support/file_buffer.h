#pragma once
// The atomic writer's output buffer onto a file descriptor, part of the platform module:
// two 4 MiB buffers, a second thread that writes one while the other fills, and direct
// I/O for full buffers at aligned offsets when the tuning switch allows it. O(bytes).

#include <sys/types.h>

#include <condition_variable>
#include <cstddef>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <streambuf>
#include <thread>

namespace des::platform {

/// An output buffer onto a file descriptor, which it owns. Past the first buffer's worth
/// a second thread makes the write calls, so that the write overlaps with producing the
/// next buffer; writes stay in order, one buffer in flight at a time. That thread writes
/// full buffers at aligned offsets with O_DIRECT, and anything else through the page
/// cache (after which the offset stays unaligned, so the rest goes that way too).
class FileBuffer : public std::streambuf {
 public:
  /// The most that room() may ask for.
  static constexpr std::size_t kSize = std::size_t{4} << 20;

  explicit FileBuffer(int fd);
  FileBuffer(const FileBuffer&) = delete;
  FileBuffer& operator=(const FileBuffer&) = delete;
  ~FileBuffer() override;

  int fd() const { return fd_; }
  /// Writes out everything buffered and waits for it; errno of the first failed write,
  /// or 0.
  int finish();

  /// Space for `size` (at most kSize) more bytes to be written in place; commit(end)
  /// keeps those before `end`. After a failed write the space is scratch that is never
  /// written out, and finish() reports the failure.
  char* room(std::size_t size) {
    if (static_cast<std::size_t>(epptr() - pptr()) < size && !drain()) setp(pbase(), epptr());
    return pptr();
  }
  void commit(const char* end) { pbump(static_cast<int>(end - pptr())); }

 protected:
  int_type overflow(int_type ch) override;
  std::streamsize xsputn(const char* data, std::streamsize size) override;
  int sync() override { return finish() == 0 ? 0 : -1; }

 private:
  // Direct I/O wants offsets, sizes and memory aligned to the logical block size;
  // 4 KiB is a multiple of every common one.
  static constexpr std::size_t kAlignment = 4096;
  static constexpr off_t kWritebackStep = off_t{64} << 20;

  bool drain();
  void write_in_background();
  void stop_writer();
  int error();
  bool write_all(const char* data, std::size_t size);

  struct Free {
    void operator()(char* p) const { std::free(p); }
  };
  int fd_;
  std::unique_ptr<char[], Free> buffers_[2];
  int current_ = 0;
  bool large_ = false;
  bool direct_tried_ = false, direct_ = false;
  off_t written_ = 0, started_ = 0;
  std::thread writer_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::size_t pending_ = 0;  // bytes of buffers_[pending_buffer_] the writer is to write
  int pending_buffer_ = 0;
  bool stopping_ = false;
  int error_ = 0;
};

}  // namespace des::platform
