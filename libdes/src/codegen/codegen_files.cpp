// Writing generated files into a directory (see des/codegen/codegen.h): all of them or none into
// a new directory, by a temporary sibling renamed into place; over an earlier
// generation's files only, each atomically. O(total size) plus one line per old file.

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <system_error>

#include "des/codegen/codegen.h"
#include "des/support/atomic_write.h"
#include "des/support/error.h"

namespace des {

namespace {

namespace fs = std::filesystem;

bool is_generated(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string first;
  return in && std::getline(in, first) && first.find(kGeneratedMarker) != std::string::npos;
}

void write_all(const fs::path& directory, const std::vector<GeneratedFile>& files) {
  for (const GeneratedFile& file : files)
    write_file_atomically((directory / file.name).string(),
                          [&](std::ostream& out) { out << file.text; });
}

// Removes the temporary directory unless it was renamed into place.
class TemporaryDirectory {
 public:
  explicit TemporaryDirectory(const fs::path& target) {
    static std::atomic<unsigned> counter{0};
    const fs::path parent = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    const std::string prefix =
        "." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-";
    std::error_code error;
    for (int attempt = 0; attempt < 100; ++attempt) {
      path_ = parent / (prefix + std::to_string(counter++));
      if (fs::create_directory(path_, error)) return;
      if (error) break;
    }
    throw InputError(target.string(), "", "cannot create a temporary directory beside it: " +
                                              (error ? error.message() : "name taken"));
  }
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  ~TemporaryDirectory() {
    std::error_code ignored;
    if (!kept_) fs::remove_all(path_, ignored);
  }
  const fs::path& path() const { return path_; }
  void keep() { kept_ = true; }

 private:
  fs::path path_;
  bool kept_ = false;
};

}  // namespace

void write_generated_files(const std::string& directory, const std::vector<GeneratedFile>& files) {
  fs::path target(directory);
  if (!target.has_filename()) target = target.parent_path();  // "out/" is "out"
  std::error_code error;
  const fs::file_status status = fs::status(target, error);
  if (error && status.type() != fs::file_type::not_found)
    throw InputError(directory, "", "cannot inspect: " + error.message());

  if (status.type() == fs::file_type::not_found) {
    error.clear();
    if (!target.parent_path().empty()) fs::create_directories(target.parent_path(), error);
    if (error) throw InputError(directory, "", "cannot create its parent: " + error.message());
    TemporaryDirectory temporary(target);
    write_all(temporary.path(), files);
    fs::rename(temporary.path(), target, error);
    if (error) throw InputError(directory, "", "cannot create: " + error.message());
    temporary.keep();
    return;
  }
  if (status.type() != fs::file_type::directory)
    throw InputError(directory, "", "exists and is not a directory");
  // Everything is checked before the first write, so a refusal leaves the directory as it was.
  for (const fs::directory_entry& entry : fs::directory_iterator(target, error)) {
    const std::string name = entry.path().filename().string();
    const bool ours = std::any_of(files.begin(), files.end(),
                                  [&](const GeneratedFile& f) { return f.name == name; });
    if (!ours || !entry.is_regular_file() || !is_generated(entry.path()))
      throw InputError(directory, "",
                       "holds '" + name +
                           "', not a file this generation writes; give a new or empty directory");
  }
  if (error) throw InputError(directory, "", "cannot list: " + error.message());
  write_all(target, files);
}

}  // namespace des
