#pragma once
// The one owner of output directories: a command stages every file of its output and
// commits once; the files go into a fresh temporary sibling that then replaces the
// directory, which therefore holds all of them or stays as it was. Checking ownership is
// O(entries of the old directory); writing is O(total size of the files).

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace des {

/// By what a directory is known as earlier output of the same command, which may be
/// replaced. A directory that does not exist or is empty is always owned.
class OutputOwnership {
 public:
  /// The directory holds the JSON manifest `file` ({"files": [...], "later": [...], ...},
  /// which each commit writes) and nothing but the files its "files" and "later" name,
  /// with the folders on their way. Without the manifest, only files named in
  /// `unlisted`: what the command wrote before it wrote a manifest.
  static OutputOwnership manifest(std::string file, std::vector<std::string> unlisted = {});
  /// The directory holds only regular files named in `names` whose first line contains
  /// `marker` (generated code says so in a comment); no manifest.
  static OutputOwnership marked(std::string marker, std::vector<std::string> names);

  bool has_manifest() const { return !manifest_.empty(); }
  const std::string& manifest_file() const { return manifest_; }
  const std::string& marker() const { return marker_; }
  /// The marker rule's names, or the names the manifest rule owns without a manifest.
  const std::vector<std::string>& names() const { return names_; }

 private:
  OutputOwnership() = default;
  std::string manifest_, marker_;
  std::vector<std::string> names_;
};

/// A directory's next content, staged beside it. Names are relative to the directory,
/// '/'-separated, and may name subdirectories ("left/run.csv"); "." and ".." parts and
/// absolute names are refused. Every refusal and file-system failure throws
/// InputError(directory, "", reason), and leaves the directory as it was and no
/// temporary behind.
class OutputDirectory {
 public:
  /// Checks that `directory` may be replaced under `ownership` (it does not exist, is
  /// empty or is owned; it is neither a file nor the working directory or one above it)
  /// before the caller's work begins. Creates nothing.
  OutputDirectory(std::string directory, OutputOwnership ownership);
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;
  /// Removes the staged files unless they were committed.
  ~OutputDirectory();

  /// Where the caller writes `name`, inside the temporary sibling: creates that (and
  /// the directory's missing parents) on first use, and the folders of `name`.
  std::string stage(const std::string& name);
  /// Stages `name` and writes it through `write` (des/support/atomic_write.h).
  void write(const std::string& name, const std::function<void(std::ostream&)>& write);
  /// A file that a later step adds to the committed directory (the figures of a run):
  /// the manifest lists it under "later", so that it counts as owned. Manifest only.
  void add_later(const std::string& name);

  /// Checks ownership again (the directory may have changed during the caller's work),
  /// writes the manifest (`manifest_keys` and "files", the staged names in order, and
  /// "later" when any) and puts the staged directory in the place of the old one, which
  /// is then removed. Keys are for the manifest rule only.
  void commit(const nlohmann::json& manifest_keys);
  void commit();

  /// The directory as the caller named it.
  const std::string& directory() const { return directory_; }

 private:
  void check_owned() const;
  // The temporary sibling, created (with the directory's missing parents) on first use.
  const std::string& staging();
  void require_new_name(const std::string& name) const;

  std::string directory_;
  std::string target_;   // absolute, without "." or ".." parts, a link to a directory resolved
  std::string staging_;  // the temporary sibling, once created; empty after the commit
  OutputOwnership ownership_;
  std::vector<std::string> staged_, later_;
};

}  // namespace des
