// des plot: the figures of a formation run's directory, drawn by python/plot_formation.py
// (the last step of des run, or run again on its own); their names for the run's
// manifest, and the names by which des run owns its directory.

#include <spawn.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <vector>

#include "command.h"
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

// What plot_formation.py writes (its docstring lists them); a change there must be made
// here too, or a second des run into the directory refuses the figures it does not know.
const char* const kFigures[] = {"paths.png", "follower_states.png", "control.png", "distance.png",
                                "label_map.png"};
const char* const kTeamFigures[] = {"team_paths.png", "team_separation.png", "team_labels.png"};

}  // namespace

OutputOwnership run_ownership(const std::vector<std::string>& followers) {
  // What des run wrote before its manifest; fixed, as those directories are.
  const char* const single[] = {"plant.json", "spec.json", "supervisor.json", "supervisor.dot",
                                "certification.json", "regions.json", "run.csv", "run.json",
                                "run_unsmoothed.csv", "summary.json"};
  const char* const member[] = {"plant.json", "spec.json", "certification.json", "regions.json",
                                "run.csv", "run.json", "run_unsmoothed.csv", "summary.json"};
  std::vector<std::string> names;
  const auto add = [&](const std::string& folder, const auto& files) {
    for (const char* file : files) names.push_back(folder + file);
  };
  if (followers.empty()) {
    add("", single);
    add("", kFigures);
  }
  for (std::size_t i = 0; i < followers.size(); ++i) {
    add(followers[i] + "/", member);
    add(followers[i] + "/", kFigures);
    names.push_back("supervisors/" + followers[i] + ".json");
    for (std::size_t j = i + 1; j < followers.size(); ++j)
      names.push_back("supervisors/" + followers[i] + "|" + followers[j] + ".json");
  }
  if (!followers.empty()) {
    add("", kTeamFigures);
    for (const char* file : {"guards.json", "team.json", "summary.json"}) names.push_back(file);
  }
  return OutputOwnership::manifest(kRunManifest, std::move(names));
}

void add_figures(OutputDirectory& output, const std::vector<std::string>& followers) {
  if (followers.empty()) {
    for (const char* figure : kFigures) output.add_later(figure);
    return;
  }
  for (const std::string& follower : followers)
    for (const char* figure : kFigures) output.add_later(follower + "/" + figure);
  for (const char* figure : kTeamFigures) output.add_later(figure);
}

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
  return {app, [dir] { return plot_formation(*dir) ? kSuccess : kInputError; }};
}

}  // namespace des::cli
