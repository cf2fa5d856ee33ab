// des run: the end-to-end formation job of the paper's flight test: certify, abstract,
// synthesise, simulate with and without smoothing, export, plot.

#include <spawn.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

#include "abstraction/certification_report.h"
#include "abstraction/controller.h"
#include "abstraction/run_summary.h"
#include "abstraction/scenario.h"
#include "command.h"
#include "formation_files.h"

extern char** environ;

namespace des::cli {

namespace {
struct RunArgs {
  std::string scenario, out;
  bool fig3 = false, no_figures = false, assume_certified = false;
};

std::string plot_script() {
  if (const char* path = std::getenv("DES_PLOT_SCRIPT")) return path;
  for (const char* candidate : {DES_SOURCE_PLOT_SCRIPT, DES_INSTALLED_PLOT_SCRIPT})
    if (std::filesystem::exists(candidate)) return candidate;
  return {};
}

/// Runs the plotting script on `dir` with its output sent to stderr; false on failure.
bool plot(const std::string& dir) {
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

nlohmann::ordered_json region_map(const abstraction::Scenario& scenario,
                                  const abstraction::FormationDesign& design,
                                  const std::vector<std::optional<abstraction::Label>>& labels) {
  const abstraction::PolarPartition& partition = scenario.partition;
  nlohmann::ordered_json regions = nlohmann::ordered_json::array();
  for (abstraction::RegionId id = 0; id < partition.num_regions(); ++id) {
    const abstraction::RegionIndex index = partition.index(id);
    regions.push_back({{"name", partition.region_name(id)},
                       {"ring", index.ring + 1},
                       {"sector", index.sector + 1},
                       {"forbidden", design.abstraction.forbidden[id] != 0},
                       {"obstacle", design.abstraction.obstacle[id] != 0},
                       {"label", labels[id] ? nlohmann::ordered_json(abstraction::label_name(*labels[id]))
                                            : nlohmann::ordered_json(nullptr)}});
  }
  nlohmann::ordered_json map;
  map["Rm"] = partition.horizon();
  map["nr"] = partition.nr();
  map["ntheta"] = partition.ntheta();
  map["target_ring"] = scenario.target_ring + 1;
  map["leader"] = {scenario.leader.x(), scenario.leader.y()};
  map["safety_radius_m"] = scenario.safety_radius;
  map["regions"] = std::move(regions);
  return map;
}

int run_formation(const RunArgs& args) {
  namespace fs = std::filesystem;
  const abstraction::Scenario scenario = abstraction::read_scenario_file(args.scenario);
  abstraction::DesignOptions options;
  options.assume_certified = args.assume_certified;
  options.source = args.fig3 ? abstraction::SupervisorSource::fig3
                             : abstraction::SupervisorSource::synthesis;
  const abstraction::FormationDesign design = abstraction::design_formation(scenario, options);
  if (design.supervisor.num_states() == 0) {
    std::cerr << "des: error: the supervisor is empty: from some start region the formation "
                 "cannot be forced while avoiding the leader\n";
    return kPropertyFails;
  }
  abstraction::Controller controller(design.abstraction.plant, design.supervisor);
  const auto labels = abstraction::entry_labels(design.abstraction, scenario.partition, controller);

  abstraction::SimulationOptions simulation = abstraction::simulation_options(scenario);
  const abstraction::SimulationResult smoothed =
      abstraction::simulate(scenario, controller, simulation);
  simulation.smoothing = false;
  const abstraction::SimulationResult unsmoothed =
      abstraction::simulate(scenario, controller, simulation);
  const abstraction::RunSummary summary =
      abstraction::summarize_run(scenario, design.abstraction.forbidden, smoothed, unsmoothed);

  std::error_code error;
  fs::create_directories(args.out, error);
  if (error) throw InputError(args.out, "", "cannot create directory: " + error.message());
  const auto in_out = [&](const char* name) { return (fs::path(args.out) / name).string(); };
  write_result(in_out("plant.json"), design.abstraction.plant);
  write_result(in_out("spec.json"), design.abstraction.spec);
  write_result(in_out("supervisor.json"), design.supervisor);
  write_supervisor_dot(in_out("supervisor.dot"), design);
  write_json(in_out("certification.json"),
             abstraction::certification_report(scenario.partition, design.certification));
  write_json(in_out("regions.json"), region_map(scenario, design, labels));
  write_simulation(in_out("run.csv"), scenario, smoothed);
  write_simulation(in_out("run.json"), scenario, smoothed);
  write_simulation(in_out("run_unsmoothed.csv"), scenario, unsmoothed);

  nlohmann::ordered_json summary_json = abstraction::to_json(summary);
  summary_json["scenario"] = scenario.name;
  summary_json["supervisor"] = args.fig3 ? "fig3" : "synthesis";
  summary_json["supervisor_states"] = design.supervisor.num_states();
  summary_json["supervisor_transitions"] = design.supervisor.num_transitions();
  summary_json["plant_states"] = design.abstraction.plant.num_states();
  summary_json["plant_transitions"] = design.abstraction.plant.num_transitions();
  write_json(in_out("summary.json"), summary_json);
  if (!args.no_figures) plot(args.out);
  std::cout << summary_json.dump() << '\n';

  if (smoothed.status != abstraction::SimulationStatus::completed) {
    std::cerr << "des: the closed loop stopped at t = " << smoothed.stop_time
              << " s: " << smoothed.stop_reason << '\n';
    return kPropertyFails;
  }
  if (!summary.reach_time || !summary.formation_kept || summary.entered_forbidden) {
    std::cerr << "des: the follower did not reach and keep the formation while avoiding the "
                 "leader\n";
    return kPropertyFails;
  }
  return kSuccess;
}
}  // namespace

Subcommand add_run(CLI::App& parent) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* app = parent.add_subcommand(
      "run", "End to end: certify, abstract, synthesise, simulate, export and plot a scenario");
  add_scenario_argument(*app, args->scenario);
  app->add_option("--out", args->out, "Output directory (created if missing)")->required();
  app->add_flag("--fig3", args->fig3, "Use the paper's Fig. 3 supervisor instead of synthesis");
  app->add_flag("--no-figures", args->no_figures, "Do not run the plotting script");
  add_assume_certified_flag(*app, args->assume_certified);
  return {app, [args] { return run_formation(*args); }};
}

}  // namespace des::cli
