#pragma once
// Runs the built des command (DES_COMMAND), or a shell pipeline of it, as a child process
// with posix_spawn and captures its exit code, standard output and standard error; plus
// scratch directories and the small file helpers the command tests share.

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

extern char** environ;

namespace des::cli_test {

namespace fs = std::filesystem;

struct Run {
  int code = -1;  // the exit status, or 128 + signal number when the command was killed
  std::string out, err;
};

/// Runs `program` with `words` as its argv and stdin from /dev/null. Standard output is
/// captured, or goes to `stdout_file` when that is given.
inline Run run_program(const char* program, std::vector<std::string> words,
                       const std::string& stdout_file = {}) {
  int out[2], err[2];
  if (::pipe2(out, O_CLOEXEC) != 0 || ::pipe2(err, O_CLOEXEC) != 0)
    throw std::runtime_error("pipe failed");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  if (stdout_file.empty())
    posix_spawn_file_actions_adddup2(&actions, out[1], 1);
  else
    posix_spawn_file_actions_addopen(&actions, 1, stdout_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, err[1], 2);
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, program, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(out[1]);
  ::close(err[1]);
  if (spawned != 0) {
    ::close(out[0]);
    ::close(err[0]);
    throw std::runtime_error(std::string("cannot run ") + program);
  }
  // Both pipes are drained together so that a child filling one of them never stalls.
  Run run;
  pollfd fds[2] = {{out[0], POLLIN, 0}, {err[0], POLLIN, 0}};
  std::string* sinks[2] = {&run.out, &run.err};
  int open_pipes = 2;
  while (open_pipes > 0) {
    if (::poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("poll failed");
    }
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || fds[i].revents == 0) continue;
      char buffer[65536];
      const ssize_t n = ::read(fds[i].fd, buffer, sizeof buffer);
      if (n > 0) {
        sinks[i]->append(buffer, static_cast<std::size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        ::close(fds[i].fd);
        fds[i].fd = -1;
        --open_pipes;
      }
    }
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error("waitpid failed");
  run.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return run;
}

/// Runs `des ARGS...` with stdin from /dev/null. Standard output is captured, or goes to
/// `stdout_file` when that is given (to test what des does when it cannot write there).
inline Run run_des(const std::vector<std::string>& args, const std::string& stdout_file = {}) {
  std::vector<std::string> words{"des"};
  words.insert(words.end(), args.begin(), args.end());
  return run_program(DES_COMMAND, std::move(words), stdout_file);
}

/// `word` quoted for /bin/sh.
inline std::string shell_quote(const std::string& word) {
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

/// Runs `script` with /bin/sh -c, where $DES is the des command: a pipeline such as
/// "$DES compose a b -o - | $DES minimize -". Its stdin is /dev/null.
inline Run run_shell(const std::string& script) {
  return run_program("/bin/sh", {"sh", "-c", "DES=" + shell_quote(DES_COMMAND) + "; " + script});
}

/// What Catch prints when a check on a run fails.
inline std::string describe(const Run& run) {
  return "exit " + std::to_string(run.code) + "\n--- stdout:\n" + run.out + "--- stderr:\n" + run.err;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

/// The names in a directory (hidden temporaries included), sorted.
inline std::vector<std::string> directory_entries(const fs::path& path) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(path)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

/// The files under a des run directory that its manifest, run_manifest.json, neither lists
/// under "files" nor expects under "later": a second run would refuse them.
inline std::vector<std::string> undeclared_files(const fs::path& dir) {
  const nlohmann::json manifest = nlohmann::json::parse(read_text((dir / "run_manifest.json").string()));
  std::vector<std::string> declared{"run_manifest.json"};
  for (const char* key : {"files", "later"})
    for (const nlohmann::json& name : manifest.value(key, nlohmann::json::array())) declared.push_back(name);
  std::vector<std::string> undeclared;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string name = entry.path().lexically_relative(dir).generic_string();
    if (!entry.is_directory() && std::find(declared.begin(), declared.end(), name) == declared.end())
      undeclared.push_back(name);
  }
  return undeclared;
}

/// A fresh directory per test case, removed afterwards; in the system's temporary
/// directory, or under `base` (the build tree, for tests that keep within it).
struct ScratchDir {
  fs::path path;
  explicit ScratchDir(const std::string& tag, const fs::path& base = fs::temp_directory_path())
      : path(base / ("des_cli_test_" + std::to_string(::getpid()) + "_" + tag)) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
  /// Writes `text` to `name` and returns its path.
  std::string put(const std::string& name, const std::string& text) const {
    const fs::path file = path / name;
    fs::create_directories(file.parent_path());
    write_text(file.string(), text);
    return file.string();
  }
  std::vector<std::string> entries() const { return directory_entries(path); }
};

inline std::string spec_file(const std::string& relative) {
  return DES_SOURCE_DIR "/specs/des/" + relative;
}

/// Wonham's small factory, the textbook case most command tests run on.
inline const std::string kMachine1 = spec_file("small_factory/machine1.json");
inline const std::string kMachine2 = spec_file("small_factory/machine2.json");
inline const std::string kBuffer = spec_file("small_factory/buffer.json");
inline const std::string kProblem = spec_file("small_factory/problem.json");

/// The single JSON value des printed on stdout (one line or one document).
inline nlohmann::json stdout_json(const Run& run) {
  INFO(describe(run));
  REQUIRE_NOTHROW(nlohmann::json::parse(run.out));
  return nlohmann::json::parse(run.out);
}

/// `des info --json FILE`, which must succeed.
inline nlohmann::json info(const std::string& file) {
  const Run run = run_des({"info", "--json", file});
  INFO(describe(run));
  REQUIRE(run.code == 0);
  return stdout_json(run);
}

/// A run that must succeed.
inline Run run_ok(const std::vector<std::string>& args) {
  Run run = run_des(args);
  INFO(describe(run));
  REQUIRE(run.code == 0);
  return run;
}

/// An input error: exit 2, nothing on stdout, and one message on stderr that reads
/// "des: error: FILE: PLACE: reason" (or "FILE: reason" when `place` is empty), with
/// `reason` a part of the reason.
inline void require_input_error(const Run& run, const std::string& file, const std::string& place,
                                const std::string& reason) {
  INFO(describe(run));
  REQUIRE(run.code == 2);
  CHECK(run.out.empty());
  const std::string prefix = "des: error: " + file + ": " + (place.empty() ? "" : place + ": ");
  CHECK_THAT(run.err, Catch::StartsWith(prefix));
  CHECK_THAT(run.err, Catch::Contains(reason));
  CHECK(std::count(run.err.begin(), run.err.end(), '\n') == 1);
}

}  // namespace des::cli_test
