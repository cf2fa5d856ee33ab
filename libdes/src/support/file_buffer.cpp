// The atomic writer's file buffer (see file_buffer.h): direct I/O where the switch and
// the file system allow it, else writeback started every 64 MiB so that the final fsync
// waits for little more than the last stretch. O(bytes).

#include "des/support/file_buffer.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <new>

#include "des/support/platform.h"

namespace des::platform {

FileBuffer::FileBuffer(int fd) : fd_(fd) {
  for (auto& buffer : buffers_) {
    buffer.reset(static_cast<char*>(std::aligned_alloc(kAlignment, kSize)));
    if (!buffer) throw std::bad_alloc();
  }
  setp(buffers_[0].get(), buffers_[0].get() + kSize);
}

FileBuffer::~FileBuffer() {
  stop_writer();
  ::close(fd_);
}

int FileBuffer::finish() {
  drain();
  stop_writer();
  return error_;
}

FileBuffer::int_type FileBuffer::overflow(int_type ch) {
  if (!drain()) return traits_type::eof();
  if (!traits_type::eq_int_type(ch, traits_type::eof())) {
    *pptr() = traits_type::to_char_type(ch);
    pbump(1);
  }
  return traits_type::not_eof(ch);
}

std::streamsize FileBuffer::xsputn(const char* data, std::streamsize size) {
  std::streamsize done = 0;
  while (done < size) {
    if (pptr() == epptr() && !drain()) return done;
    const std::streamsize piece = std::min<std::streamsize>(size - done, epptr() - pptr());
    std::memcpy(pptr(), data + done, static_cast<std::size_t>(piece));
    pbump(static_cast<int>(piece));
    done += piece;
  }
  return size;
}

// Hands the filled buffer over (or writes it here while the file is small) and
// continues in the other one. Direct I/O, because copying into the page cache costs more
// CPU than the disk takes to write, and the fsync before the rename would wait for the
// disk anyway.
bool FileBuffer::drain() {
  const auto used = static_cast<std::size_t>(pptr() - pbase());
  if (used == 0) return error() == 0;
  if (!writer_.joinable() && written_ == 0 && !large_) {
    large_ = true;  // a second full buffer makes the file worth a thread
    if (!write_all(buffers_[current_].get(), used)) return false;
    setp(buffers_[current_].get(), buffers_[current_].get() + kSize);
    return true;
  }
  if (!writer_.joinable()) {
    if (!direct_tried_) direct_ = direct_tried_ = set_direct_io(fd_, true);
    writer_ = std::thread([this] { write_in_background(); });
  }
  {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return pending_ == 0; });
    if (error_ != 0) return false;
    pending_ = used;
    pending_buffer_ = current_;
  }
  changed_.notify_all();
  current_ = 1 - current_;
  setp(buffers_[current_].get(), buffers_[current_].get() + kSize);
  return true;
}

void FileBuffer::write_in_background() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    changed_.wait(lock, [this] { return pending_ != 0 || stopping_; });
    if (pending_ == 0) return;
    const std::size_t size = pending_;
    const char* data = buffers_[pending_buffer_].get();
    lock.unlock();
    write_all(data, size);
    lock.lock();
    pending_ = 0;
    changed_.notify_all();
  }
}

void FileBuffer::stop_writer() {
  if (!writer_.joinable()) return;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return pending_ == 0; });
    stopping_ = true;
  }
  changed_.notify_all();
  writer_.join();
  stopping_ = false;  // a later buffer may start another writer
}

int FileBuffer::error() {
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

// Runs on one thread at a time: here before the writer starts, there afterwards.
bool FileBuffer::write_all(const char* data, std::size_t size) {
  int failure = 0;
  while (size > 0) {
    if (direct_ && (written_ % kAlignment != 0 || size % kAlignment != 0)) {
      direct_ = false;
      set_direct_io(fd_, false);
    }
    const ssize_t done = platform::write(fd_, data, size);
    if (done < 0) {
      if (errno == EINTR) continue;
      if (errno == EINVAL && direct_) {
        // The file system accepted the flag but not this write: the page cache takes it.
        direct_ = false;
        if (set_direct_io(fd_, false)) continue;
      }
      failure = errno;
      break;
    }
    data += done;
    size -= static_cast<std::size_t>(done);
    written_ += done;
  }
  if (!direct_ && written_ - started_ >= kWritebackStep) {
    start_writeback(fd_, started_, written_);
    started_ = written_;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (failure != 0 && error_ == 0) error_ = failure;
  return error_ == 0;
}

}  // namespace des::platform
