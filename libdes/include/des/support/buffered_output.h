#pragma once
// The one buffered text writer of the file formats: pieces go straight into the atomic
// writer's file buffer when the stream writes to one, else into a private buffer in front
// of the stream; no stream call per piece. O(1) amortised per piece.

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <string_view>
#include <memory>

#include "des/support/file_buffer.h"

namespace des::platform {

class BufferedOutput {
 public:
  /// The most that room() may ask for.
  static constexpr std::size_t kMaxRoom = std::size_t{1} << 20;
  static_assert(kMaxRoom <= FileBuffer::kSize, "room() must fit in a file buffer");

  explicit BufferedOutput(std::ostream& out)
      : out_(out), file_(dynamic_cast<FileBuffer*>(out.rdbuf())) {
    // Left uninitialised, so that a small output touches only the pages it writes.
    if (!file_) buffer_.reset(new char[kMaxRoom]);
  }
  BufferedOutput(const BufferedOutput&) = delete;
  BufferedOutput& operator=(const BufferedOutput&) = delete;

  void text(std::string_view s) {
    if (s.size() > kMaxRoom) {
      flush();
      out_.write(s.data(), static_cast<std::streamsize>(s.size()));
      return;
    }
    char* p = room(s.size());
    std::memcpy(p, s.data(), s.size());
    commit(p + s.size());
  }

  void number(std::uint64_t value) {
    constexpr std::size_t kDigits = 20;
    char* p = room(kDigits);
    commit(std::to_chars(p, p + kDigits, value).ptr);
  }

  /// Space for `size` (at most kMaxRoom) more bytes to be written directly; commit(end)
  /// keeps those before `end`.
  char* room(std::size_t size) {
    if (file_) return file_->room(size);
    if (kMaxRoom - used_ < size) flush();
    return buffer_.get() + used_;
  }
  void commit(const char* end) {
    if (file_)
      file_->commit(end);
    else
      used_ = static_cast<std::size_t>(end - buffer_.get());
  }

  /// Hands everything written so far to the stream (for the file buffer, it is there).
  void flush() {
    if (file_ || used_ == 0) return;
    out_.write(buffer_.get(), static_cast<std::streamsize>(used_));
    used_ = 0;
  }

 private:
  std::ostream& out_;
  FileBuffer* file_;
  std::unique_ptr<char[]> buffer_;  // when the stream is not a file buffer
  std::size_t used_ = 0;
};

}  // namespace des::platform
