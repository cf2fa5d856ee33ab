#pragma once
// Test helper: a fresh directory per test case under the system's temporary directory,
// named after the test and the process, removed afterwards.

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace des::test {

struct ScratchDir {
  std::filesystem::path path;
  ScratchDir(const std::string& test, const std::string& tag)
      : path(std::filesystem::temp_directory_path() /
             (test + "_" + std::to_string(::getpid()) + "_" + tag)) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
  /// The names of the files in the directory, in directory order.
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(path))
      names.push_back(entry.path().filename().string());
    return names;
  }
};

}  // namespace des::test
