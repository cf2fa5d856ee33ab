#pragma once
// Test helper: every entry under a directory with each file's bytes, by which a test shows
// that a refused command left a directory exactly as it was. O(size of the tree).

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

namespace des::test {

/// The entries under `root` (hidden ones included), relative and sorted, with a file's
/// bytes; a folder's name ends in '/' and maps to "".
inline std::map<std::string, std::string> directory_snapshot(const std::filesystem::path& root) {
  std::map<std::string, std::string> entries;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    const std::string name = entry.path().lexically_relative(root).generic_string();
    if (entry.is_directory()) {
      entries[name + "/"] = "";
    } else {
      std::ifstream in(entry.path(), std::ios::binary);
      entries[name] = std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
  }
  return entries;
}

}  // namespace des::test
