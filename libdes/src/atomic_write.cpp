// Atomic file output by write-to-temporary, fsync and rename (see des/atomic_write.h).

#include "des/atomic_write.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "des/error.h"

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
      int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
      if (fd >= 0) {
        ::close(fd);
        path_ = candidate.string();
        return;
      }
      if (errno != EEXIST) throw InputError(target, "", system_error("cannot create file"));
    }
    throw InputError(target, "", "cannot create a temporary file next to it");
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  ~TemporaryFile() {
    if (!path_.empty()) std::remove(path_.c_str());
  }

  const std::string& path() const { return path_; }

  void commit() {
    // Without fsync a crash right after the rename could leave an empty target.
    int fd = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0 || ::fsync(fd) != 0) {
      if (fd >= 0) ::close(fd);
      throw InputError(target_, "", system_error("cannot flush file"));
    }
    ::close(fd);
    if (std::rename(path_.c_str(), target_.c_str()) != 0)
      throw InputError(target_, "", system_error("cannot replace file"));
    path_.clear();
  }

 private:
  std::string target_;
  std::string path_;
};

}  // namespace

void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write) {
  TemporaryFile temporary(path);
  {
    std::ofstream out(temporary.path(), std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path, "", system_error("cannot open file"));
    write(out);
    out.close();
    if (!out) throw InputError(path, "", "cannot write file");
  }
  temporary.commit();
}

}  // namespace des
