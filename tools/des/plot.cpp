// des plot: the figures of a formation run's directory, drawn by python/plot_formation.py
// (the last step of des run, or run again on its own; the run's manifest names them,
// abstraction/simulation/run_directory.h).

#include <spawn.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <vector>

#include "abstraction/simulation/run_directory.h"
#include "command.h"
#include "des/support/output_directory.h"
#include "formation_files.h"

extern char** environ;

namespace des::cli {

namespace {

std::string plot_script() {
  if (const char* path = std::getenv("DES_PLOT_SCRIPT")) return path;
  for (const char* candidate : {DES_SOURCE_PLOT_SCRIPT, DES_INSTALLED_PLOT_SCRIPT})
    if (std::filesystem::exists(candidate)) return candidate;
  return {};
}

}  // namespace

bool plot_formation(const std::string& dir) {
  const std::string script = plot_script();
  if (script.empty()) {
    std::cerr << "des: warning: plot_formation.py not found (set DES_PLOT_SCRIPT); no figures\n";
    return false;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, 2, 1);
  // The system interpreter is the one Debian's python3-matplotlib belongs to; a python3
  // earlier on PATH (a virtual environment, pyenv) may lack it.
  std::string python = "python3";
  if (const char* chosen = std::getenv("DES_PYTHON"))
    python = chosen;
  else if (std::filesystem::exists("/usr/bin/python3"))
    python = "/usr/bin/python3";
  std::vector<char*> argv{python.data(), const_cast<char*>(script.c_str()),
                          const_cast<char*>(dir.c_str()), nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, python.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  if (spawned != 0 || waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) ||
      WEXITSTATUS(status) != 0) {
    std::cerr << "des: warning: " << script << " failed; no figures\n";
    return false;
  }
  return true;
}

Subcommand add_plot(CLI::App& parent) {
  auto dir = std::make_shared<std::string>();
  CLI::App* app = parent.add_subcommand(
      "plot", "Draw the figures of a des run output directory (exit 2 when they cannot be drawn)");
  app->add_option("dir", *dir, "Directory written by des run")
      ->required()
      ->check(CLI::ExistingDirectory);
  return {app, [dir] {
            // Figures go only into a directory des run owns: its manifest's, nothing foreign.
            const OutputDirectory owned(*dir, abstraction::run_ownership({}));
            return plot_formation(*dir) ? kSuccess : kInputError;
          }};
}

}  // namespace des::cli
