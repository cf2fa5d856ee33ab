#pragma once
// Atomic file output: the content goes to a fresh temporary file in the target's
// directory (same file system), is flushed to disk, and is renamed over the target, so a
// reader sees either the old file or the whole new one. O(file size).

#include <functional>
#include <iosfwd>
#include <string>

namespace des {

/// Calls `write` on a stream to a temporary file next to `path`, then renames it over
/// `path`. If `write` throws or any file-system step fails, nothing appears under `path`
/// and the temporary file is removed. File-system failures throw InputError(path, "",
/// reason); exceptions of `write` pass through.
void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write);

}  // namespace des
