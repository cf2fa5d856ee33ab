// Atomic file output by write-to-temporary, fsync and rename (see des/atomic_write.h).
// A large file goes to disk by direct I/O where the file system allows it: copying into
// the page cache costs more CPU than the disk takes to write, and the fsync before the
// rename would wait for the disk anyway. Otherwise writeback of each 64 MiB written is
// started at once, so that the final fsync waits for little more than the last stretch.

#include "des/atomic_write.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <mutex>
#include <new>
#include <ostream>
#include <streambuf>
#include <thread>

#include "des/error.h"

namespace des {

namespace {

std::string system_error(const std::string& what) { return what + ": " + std::strerror(errno); }

// An output buffer onto a file descriptor, which it owns. Past the first buffer's worth a
// second thread makes the write calls, so that the write overlaps with producing the
// next buffer; writes stay in order, one buffer in flight at a time. That thread writes
// full buffers at aligned offsets with O_DIRECT, and anything else through the page
// cache (after which the offset stays unaligned, so the rest goes that way too).
class FileBuffer : public std::streambuf {
 public:
  explicit FileBuffer(int fd) : fd_(fd) {
    for (auto& buffer : buffers_) {
      buffer.reset(static_cast<char*>(std::aligned_alloc(kAlignment, kSize)));
      if (!buffer) throw std::bad_alloc();
    }
    setp(buffers_[0].get(), buffers_[0].get() + kSize);
  }
  FileBuffer(const FileBuffer&) = delete;
  FileBuffer& operator=(const FileBuffer&) = delete;
  ~FileBuffer() override {
    stop_writer();
    ::close(fd_);
  }

  int fd() const { return fd_; }
  /// Writes out everything buffered and waits for it; errno of the first failed write,
  /// or 0.
  int finish() {
    drain();
    stop_writer();
    return error_;
  }

 protected:
  int_type overflow(int_type ch) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(ch, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(ch);
      pbump(1);
    }
    return traits_type::not_eof(ch);
  }
  std::streamsize xsputn(const char* data, std::streamsize size) override {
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
  int sync() override { return finish() == 0 ? 0 : -1; }

 private:
  static constexpr std::size_t kSize = std::size_t{4} << 20;
  // Direct I/O wants offsets, sizes and memory aligned to the logical block size;
  // 4 KiB is a multiple of every common one.
  static constexpr std::size_t kAlignment = 4096;
  static constexpr off_t kWritebackStep = off_t{64} << 20;

  // Hands the filled buffer over (or writes it here while the file is small) and
  // continues in the other one.
  bool drain() {
    const auto used = static_cast<std::size_t>(pptr() - pbase());
    if (used == 0) return error() == 0;
    if (!writer_.joinable() && written_ == 0 && !large_) {
      large_ = true;  // a second full buffer makes the file worth a thread
      if (!write_all(buffers_[current_].get(), used)) return false;
      setp(buffers_[current_].get(), buffers_[current_].get() + kSize);
      return true;
    }
    if (!writer_.joinable()) {
      if (!direct_tried_) direct_ = direct_tried_ = set_direct(true);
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

  void write_in_background() {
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

  void stop_writer() {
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

  int error() {
    std::lock_guard<std::mutex> lock(mutex_);
    return error_;
  }

  bool set_direct(bool on) {
#ifdef O_DIRECT
    const int flags = ::fcntl(fd_, F_GETFL);
    return flags != -1 && ::fcntl(fd_, F_SETFL, on ? flags | O_DIRECT : flags & ~O_DIRECT) == 0;
#else
    (void)on;
    return false;
#endif
  }

  // Runs on one thread at a time: here before the writer starts, there afterwards.
  bool write_all(const char* data, std::size_t size) {
    int failure = 0;
    while (size > 0) {
      if (direct_ && (written_ % kAlignment != 0 || size % kAlignment != 0)) {
        direct_ = false;
        set_direct(false);
      }
      const ssize_t done = ::write(fd_, data, size);
      if (done < 0) {
        if (errno == EINTR) continue;
        if (errno == EINVAL && direct_) {
          // The file system accepted the flag but not this write: the page cache takes it.
          direct_ = false;
          if (set_direct(false)) continue;
        }
        failure = errno;
        break;
      }
      data += done;
      size -= static_cast<std::size_t>(done);
      written_ += done;
    }
#ifdef SYNC_FILE_RANGE_WRITE
    // Only a hint: where the file system declines, fsync does all the work.
    if (!direct_ && written_ - started_ >= kWritebackStep) {
      ::sync_file_range(fd_, started_, written_ - started_, SYNC_FILE_RANGE_WRITE);
      started_ = written_;
    }
#endif
    std::lock_guard<std::mutex> lock(mutex_);
    if (failure != 0 && error_ == 0) error_ = failure;
    return error_ == 0;
  }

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

// Removes the temporary file unless the rename succeeded.
class TemporaryFile {
 public:
  explicit TemporaryFile(const std::string& target) : target_(target) {
    namespace fs = std::filesystem;
    static std::atomic<unsigned> counter{0};
    const fs::path target_path(target);
    const std::string prefix =
        "." + target_path.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-";
    // O_EXCL makes the name ours even if another writer races for the same target;
    // mode 0666 lets the umask decide, as for any newly created file.
    for (int attempt = 0; attempt < 100; ++attempt) {
      fs::path candidate = target_path.parent_path() / (prefix + std::to_string(counter++));
      const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
      if (fd >= 0) {
        path_ = candidate.string();
        buffer_ = std::make_unique<FileBuffer>(fd);
        return;
      }
      if (errno != EEXIST) throw InputError(target, "", system_error("cannot create file"));
    }
    throw InputError(target, "", "cannot create a temporary file next to it");
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  ~TemporaryFile() {
    buffer_.reset();
    if (!path_.empty()) std::remove(path_.c_str());
  }

  FileBuffer& buffer() { return *buffer_; }

  void commit() {
    if (const int error = buffer_->finish(); error != 0) {
      errno = error;
      throw InputError(target_, "", system_error("cannot write file"));
    }
    // Without fsync a crash right after the rename could leave an empty target.
    if (::fsync(buffer_->fd()) != 0) throw InputError(target_, "", system_error("cannot flush file"));
    buffer_.reset();
    if (std::rename(path_.c_str(), target_.c_str()) != 0)
      throw InputError(target_, "", system_error("cannot replace file"));
    path_.clear();
  }

 private:
  std::string target_;
  std::string path_;
  std::unique_ptr<FileBuffer> buffer_;
};

}  // namespace

void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write) {
  TemporaryFile temporary(path);
  std::ostream out(&temporary.buffer());
  write(out);
  out.flush();
  temporary.commit();
}

}  // namespace des
