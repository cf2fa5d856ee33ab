// Atomic file output by write-to-temporary, fsync and rename (see des/atomic_write.h).
// Writeback of each 64 MiB written is started at once, so that the disk works while the
// rest is produced and the final fsync waits for little more than the last stretch.

#include "des/atomic_write.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <ostream>
#include <streambuf>
#include <vector>

#include "des/error.h"

namespace des {

namespace {

std::string system_error(const std::string& what) { return what + ": " + std::strerror(errno); }

// An output buffer straight onto a file descriptor, which it owns.
class FileBuffer : public std::streambuf {
 public:
  explicit FileBuffer(int fd) : fd_(fd), buffer_(kSize) { setp(buffer_.data(), buffer_.data() + kSize); }
  FileBuffer(const FileBuffer&) = delete;
  FileBuffer& operator=(const FileBuffer&) = delete;
  ~FileBuffer() override { ::close(fd_); }

  int fd() const { return fd_; }
  /// errno of the first failed write, 0 if none.
  int error() const { return error_; }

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
    if (size <= epptr() - pptr()) {
      std::memcpy(pptr(), data, static_cast<std::size_t>(size));
      pbump(static_cast<int>(size));
      return size;
    }
    if (!drain() || !write_all(data, static_cast<std::size_t>(size))) return 0;
    return size;
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  static constexpr std::size_t kSize = std::size_t{1} << 20;
  static constexpr off_t kWritebackStep = off_t{64} << 20;

  bool drain() {
    const auto used = static_cast<std::size_t>(pptr() - pbase());
    setp(buffer_.data(), buffer_.data() + kSize);
    return write_all(buffer_.data(), used);
  }
  bool write_all(const char* data, std::size_t size) {
    while (size > 0 && error_ == 0) {
      const ssize_t done = ::write(fd_, data, size);
      if (done < 0) {
        if (errno != EINTR) error_ = errno;
        continue;
      }
      data += done;
      size -= static_cast<std::size_t>(done);
      written_ += done;
    }
#ifdef SYNC_FILE_RANGE_WRITE
    // Only a hint: where the file system declines, fsync does all the work.
    if (written_ - started_ >= kWritebackStep) {
      ::sync_file_range(fd_, started_, written_ - started_, SYNC_FILE_RANGE_WRITE);
      started_ = written_;
    }
#endif
    return error_ == 0;
  }

  int fd_;
  std::vector<char> buffer_;
  int error_ = 0;
  off_t written_ = 0, started_ = 0;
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
    if (buffer_->pubsync() != 0 || buffer_->error() != 0) {
      errno = buffer_->error();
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
