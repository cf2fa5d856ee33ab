// Atomic file output by write-to-temporary, fsync and rename (see des/support/atomic_write.h),
// through the platform module's file buffer and system calls, so that tests can make
// each step fail. O(file size).

#include "des/support/atomic_write.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <ostream>

#include "des/support/error.h"
#include "des/support/file_buffer.h"
#include "des/support/platform.h"

namespace des {

namespace {

std::string system_error(const std::string& what) { return what + ": " + std::strerror(errno); }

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
      const int fd =
          platform::open_new(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
      if (fd >= 0) {
        path_ = candidate.string();
        buffer_ = std::make_unique<platform::FileBuffer>(fd);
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

  platform::FileBuffer& buffer() { return *buffer_; }

  void commit() {
    if (const int error = buffer_->finish(); error != 0) {
      errno = error;
      throw InputError(target_, "", system_error("cannot write file"));
    }
    // Without fsync a crash right after the rename could leave an empty target.
    if (platform::fsync(buffer_->fd()) != 0) throw InputError(target_, "", system_error("cannot flush file"));
    buffer_.reset();
    if (platform::rename(path_.c_str(), target_.c_str()) != 0)
      throw InputError(target_, "", system_error("cannot replace file"));
    path_.clear();
  }

 private:
  std::string target_;
  std::string path_;
  std::unique_ptr<platform::FileBuffer> buffer_;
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
