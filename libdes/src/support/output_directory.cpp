// Output directories written all or nothing (see des/support/output_directory.h): staged
// in a temporary sibling, which replaces the directory by rename once ownership is
// checked again. O(entries of the old directory x owned names) to check, plus the files.

#include "des/support/output_directory.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <stdexcept>
#include <system_error>

#include <nlohmann/json.hpp>

#include "des/support/atomic_write.h"
#include "des/support/error.h"
#include "des/support/platform.h"

namespace des {

namespace {

namespace fs = std::filesystem;

// A name that stays inside the directory: no absolute path, no "." or ".." part, no
// empty part. A manifest's other names are ignored, so that no manifest can make a later
// run replace or remove anything outside.
bool is_relative_name(const std::string& name) {
  if (name.empty() || name.front() == '/' || name.back() == '/') return false;
  std::size_t start = 0;
  while (start <= name.size()) {
    const std::size_t end = std::min(name.find('/', start), name.size());
    const std::string part = name.substr(start, end - start);
    if (part.empty() || part == "." || part == "..") return false;
    start = end + 1;
  }
  return true;
}

bool first_line_holds(const fs::path& file, const std::string& marker) {
  std::ifstream in(file, std::ios::binary);
  std::string first;
  return in && std::getline(in, first) && first.find(marker) != std::string::npos;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// A new, empty directory ".NAME.KIND-PID-N" beside `target`: the name is ours once
// create_directory succeeds, even against a concurrent writer.
fs::path fresh_sibling(const fs::path& target, const std::string& directory, const char* kind) {
  static std::atomic<unsigned> counter{0};
  const std::string prefix = "." + target.filename().string() + "." + kind + "-" +
                             std::to_string(::getpid()) + "-";
  std::error_code error;
  for (int attempt = 0; attempt < 100; ++attempt) {
    const fs::path candidate = target.parent_path() / (prefix + std::to_string(counter++));
    if (fs::create_directory(candidate, error)) return candidate;
    if (error) break;
  }
  throw InputError(directory, "", "cannot create a temporary directory beside it: " +
                                      (error ? error.message() : "every name is taken"));
}

}  // namespace

OutputOwnership OutputOwnership::manifest(std::string file, std::vector<std::string> unlisted) {
  OutputOwnership ownership;
  ownership.manifest_ = std::move(file);
  ownership.names_ = std::move(unlisted);
  return ownership;
}

OutputOwnership OutputOwnership::marked(std::string marker, std::vector<std::string> names) {
  OutputOwnership ownership;
  ownership.marker_ = std::move(marker);
  ownership.names_ = std::move(names);
  return ownership;
}

OutputDirectory::OutputDirectory(std::string directory, OutputOwnership ownership)
    : directory_(std::move(directory)), ownership_(std::move(ownership)) {
  // Absolute and without "." or "..", so that the sibling lies beside the directory
  // itself; "out/" is "out".
  fs::path target = fs::absolute(fs::path(directory_)).lexically_normal();
  if (!target.has_filename()) target = target.parent_path();
  std::error_code error;
  // A link to a directory stays a link: the directory it names is the one replaced.
  if (fs::is_symlink(fs::symlink_status(target, error)) && fs::is_directory(fs::status(target, error))) {
    target = fs::canonical(target, error);
    if (error) throw InputError(directory_, "", "cannot resolve the link: " + error.message());
  }
  target_ = target.string();
  check_owned();
}

OutputDirectory::~OutputDirectory() {
  std::error_code ignored;
  if (!staging_.empty()) fs::remove_all(staging_, ignored);
}

void OutputDirectory::check_owned() const {
  const fs::path target(target_);
  std::error_code error;
  const fs::file_status status = fs::symlink_status(target, error);
  if (status.type() == fs::file_type::not_found) return;
  if (error) throw InputError(directory_, "", "cannot inspect: " + error.message());
  if (status.type() != fs::file_type::directory)
    throw InputError(directory_, "", "exists and is not a directory");
  // Replacing the working directory would leave this process, and the shell that
  // started it, in a deleted one.
  for (fs::path here = fs::current_path(error); !error && !here.empty(); here = here.parent_path()) {
    if (fs::equivalent(here, target, error))
      throw InputError(directory_, "", "is the working directory or one above it; give another directory");
    if (here == here.root_path()) break;
  }

  std::vector<std::string> owned = ownership_.names();
  if (ownership_.has_manifest()) {
    const fs::path manifest = target / ownership_.manifest_file();
    if (fs::is_regular_file(fs::symlink_status(manifest, error))) {
      std::ifstream in(manifest);
      const nlohmann::json old = nlohmann::json::parse(in, nullptr, false);
      if (!old.is_object() || !old.contains("files") || !old["files"].is_array())
        throw InputError(directory_, "", "its " + ownership_.manifest_file() +
                                             " is not a manifest of this command; not overwriting");
      owned.clear();  // the manifest says what the last run wrote
      for (const char* key : {"files", "later"})
        if (old.contains(key) && old[key].is_array())
          for (const nlohmann::json& name : old[key])
            if (name.is_string() && is_relative_name(name.get<std::string>()))
              owned.push_back(name.get<std::string>());
    }
  }
  const auto refuse = [&](const std::string& name) {
    throw InputError(directory_, "",
                     "holds '" + name + "', " +
                         (ownership_.has_manifest()
                              ? "which no earlier run wrote (" + ownership_.manifest_file() +
                                    " does not list it)"
                              : "not a file this generation writes") +
                         "; give a new or empty directory");
  };
  const auto owned_file = [&](const std::string& name, const fs::path& path) {
    if (ownership_.has_manifest()) return name == ownership_.manifest_file() || contains(owned, name);
    return contains(owned, name) && first_line_holds(path, ownership_.marker());
  };
  // Everything is checked before the first write, so a refusal leaves the directory as it was.
  for (fs::recursive_directory_iterator entry(target, error), end; !error && entry != end;
       entry.increment(error)) {
    const std::string name = entry->path().lexically_relative(target).generic_string();
    const fs::file_type type = entry->symlink_status(error).type();
    if (type == fs::file_type::directory) {
      const bool on_the_way = std::any_of(owned.begin(), owned.end(), [&](const std::string& file) {
        return file.size() > name.size() && file.compare(0, name.size(), name) == 0 &&
               file[name.size()] == '/';
      });
      if (!on_the_way) refuse(name);
    } else if (type != fs::file_type::regular || !owned_file(name, entry->path())) {
      refuse(name);
    }
  }
  if (error) throw InputError(directory_, "", "cannot list: " + error.message());
}

void OutputDirectory::require_new_name(const std::string& name) const {
  if (!is_relative_name(name))
    throw InputError(directory_, "", "'" + name + "' is not a name inside the directory");
  if (contains(staged_, name) || contains(later_, name) ||
      (ownership_.has_manifest() && name == ownership_.manifest_file()))
    throw InputError(directory_, "", "'" + name + "' would be written twice");
}

const std::string& OutputDirectory::staging() {
  if (staging_.empty()) {
    const fs::path target(target_);
    std::error_code error;
    fs::create_directories(target.parent_path(), error);
    if (error) throw InputError(directory_, "", "cannot create its parent: " + error.message());
    staging_ = fresh_sibling(target, directory_, "tmp").string();
  }
  return staging_;
}

std::string OutputDirectory::stage(const std::string& name) {
  require_new_name(name);
  const fs::path file = fs::path(staging()) / name;
  std::error_code error;
  fs::create_directories(file.parent_path(), error);
  if (error) throw InputError(directory_, "", "cannot create a folder for '" + name + "': " + error.message());
  staged_.push_back(name);
  return file.string();
}

void OutputDirectory::write(const std::string& name, const std::function<void(std::ostream&)>& write) {
  write_file_atomically(stage(name), write);
}

void OutputDirectory::add_later(const std::string& name) {
  if (!ownership_.has_manifest()) throw std::logic_error("add_later needs a manifest");
  require_new_name(name);
  later_.push_back(name);
}

void OutputDirectory::commit() { commit(nlohmann::json::object()); }

void OutputDirectory::commit(const nlohmann::json& manifest_keys) {
  if (!ownership_.has_manifest() && !manifest_keys.empty())
    throw std::logic_error("manifest keys need a manifest");
  check_owned();
  if (ownership_.has_manifest()) {
    nlohmann::json manifest = manifest_keys;
    manifest["files"] = staged_;
    if (!later_.empty()) manifest["later"] = later_;
    write_file_atomically((fs::path(staging()) / ownership_.manifest_file()).string(),
                          [&](std::ostream& out) { out << manifest.dump(2) << '\n'; });
  }
  staging();  // a commit of no files still makes the directory

  const fs::path target(target_);
  std::error_code error;
  const fs::file_status old_status = fs::symlink_status(target, error);
  if (old_status.type() == fs::file_type::not_found) {
    if (platform::rename(staging_.c_str(), target_.c_str()) != 0)
      throw InputError(directory_, "", std::string("cannot create it: ") + std::strerror(errno));
    staging_.clear();
    return;
  }
  // The new directory keeps the old one's permissions. Renaming over the reserved empty
  // sibling moves the old directory aside; the new one then takes its name.
  fs::permissions(staging_, old_status.permissions(), error);
  const fs::path old = fresh_sibling(target, directory_, "old");
  if (platform::rename(target_.c_str(), old.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    fs::remove(old, error);
    throw InputError(directory_, "", "cannot move it aside: " + reason);
  }
  if (platform::rename(staging_.c_str(), target_.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    if (platform::rename(old.c_str(), target_.c_str()) != 0)
      throw InputError(directory_, "", "cannot replace it (" + reason + "); its previous files are in " +
                                           old.string());
    throw InputError(directory_, "", "cannot replace it: " + reason);
  }
  staging_.clear();
  fs::remove_all(old, error);
}

}  // namespace des
