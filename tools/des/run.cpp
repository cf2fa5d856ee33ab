// des run: the end-to-end formation job of the paper's flight test: certify, abstract,
// synthesise, simulate with and without smoothing, export; then, as its last step, draw
// the figures (des plot).

#include <filesystem>
#include <iostream>
#include <memory>

#include "abstraction/certification_report.h"
#include "abstraction/controller.h"
#include "abstraction/formation_design.h"
#include "abstraction/run_summary.h"
#include "command.h"
#include "formation_files.h"

namespace des::cli {

namespace {
struct RunArgs {
  std::string scenario, out;
  bool fig3 = false, no_figures = false, assume_certified = false;
  FlightArgs flight;
};

nlohmann::ordered_json region_map(const abstraction::FormationModel& model,
                                  const std::vector<std::optional<abstraction::Label>>& labels) {
  const abstraction::PolarPartition& partition = model.partition();
  nlohmann::ordered_json regions = nlohmann::ordered_json::array();
  for (abstraction::RegionId id = 0; id < partition.num_regions(); ++id) {
    const abstraction::RegionIndex index = partition.index(id);
    regions.push_back({{"name", partition.region_name(id)},
                       {"ring", index.ring + 1},
                       {"sector", index.sector + 1},
                       {"forbidden", model.forbidden(id)},
                       {"obstacle", model.obstacle(id)},
                       {"label", labels[id] ? nlohmann::ordered_json(abstraction::label_name(*labels[id]))
                                            : nlohmann::ordered_json(nullptr)}});
  }
  nlohmann::ordered_json map;
  map["Rm"] = partition.horizon();
  map["nr"] = partition.nr();
  map["ntheta"] = partition.ntheta();
  map["target_ring"] = model.scenario().target_ring + 1;
  map["leader"] = {model.scenario().leader.x(), model.scenario().leader.y()};
  map["safety_radius_m"] = model.scenario().safety_radius;
  map["regions"] = std::move(regions);
  return map;
}

// Everything but the figures; the summary line is printed after them.
struct RunOutcome {
  int code = kSuccess;
  nlohmann::ordered_json summary;
};

RunOutcome run_formation(const RunArgs& args) {
  namespace fs = std::filesystem;
  abstraction::ModelOptions options;
  options.assume_certified = args.assume_certified;
  const abstraction::FormationModel model(abstraction::read_scenario_file(args.scenario), options);
  abstraction::SimulationOptions simulation = abstraction::simulation_options(model.scenario());
  const abstraction::Vec2 start = flight_start(args.flight, model, simulation);
  const abstraction::FormationSupervisor design = abstraction::design_supervisor(
      model, args.fig3 ? abstraction::SupervisorSource::fig3
                       : abstraction::SupervisorSource::synthesis);
  if (design.supervisor.num_states() == 0) {
    std::cerr << "des: error: the supervisor is empty: from some start region the formation "
                 "cannot be forced while avoiding the leader\n";
    return {kPropertyFails, nullptr};
  }
  abstraction::Controller controller(model.plant(), design.supervisor);
  const auto labels = abstraction::entry_labels(model, controller);

  const abstraction::Scenario& scenario = model.scenario();
  const abstraction::SimulationResult smoothed =
      abstraction::simulate(model, controller, start, simulation);
  simulation.smoothing = false;
  const abstraction::SimulationResult unsmoothed =
      abstraction::simulate(model, controller, start, simulation);
  const abstraction::RunSummary summary = abstraction::summarize_run(model, smoothed, unsmoothed);

  std::error_code error;
  fs::create_directories(args.out, error);
  if (error) throw InputError(args.out, "", "cannot create directory: " + error.message());
  const auto in_out = [&](const char* name) { return (fs::path(args.out) / name).string(); };
  write_result(in_out("plant.json"), model.plant());
  write_result(in_out("spec.json"), model.abstraction().spec);
  write_result(in_out("supervisor.json"), design.supervisor);
  write_supervisor_dot(in_out("supervisor.dot"), model.plant(), design.supervisor);
  write_json(in_out("certification.json"),
             abstraction::certification_report(model.partition(), model.certification()));
  write_json(in_out("regions.json"), region_map(model, labels));
  write_simulation(in_out("run.csv"), model, smoothed);
  write_simulation(in_out("run.json"), model, smoothed);
  write_simulation(in_out("run_unsmoothed.csv"), model, unsmoothed);

  RunOutcome outcome;
  nlohmann::ordered_json& summary_json = outcome.summary = abstraction::to_json(summary);
  summary_json["scenario"] = scenario.name;
  summary_json["supervisor"] = args.fig3 ? "fig3" : "synthesis";
  summary_json["supervisor_states"] = design.supervisor.num_states();
  summary_json["supervisor_transitions"] = design.supervisor.num_transitions();
  summary_json["plant_states"] = model.plant().num_states();
  summary_json["plant_transitions"] = model.plant().num_transitions();
  write_json(in_out("summary.json"), summary_json);

  if (smoothed.status != abstraction::SimulationStatus::completed) {
    std::cerr << "des: the closed loop stopped at t = " << smoothed.stop_time
              << " s: " << smoothed.stop_reason << '\n';
    outcome.code = kPropertyFails;
  } else if (!summary.reach_time || !summary.formation_kept || summary.entered_forbidden) {
    std::cerr << "des: the follower did not reach and keep the formation while avoiding the "
                 "leader\n";
    outcome.code = kPropertyFails;
  }
  return outcome;
}
}  // namespace

Subcommand add_run(CLI::App& parent) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* app = parent.add_subcommand(
      "run", "End to end: certify, abstract, synthesise, simulate, export and plot a scenario");
  add_scenario_argument(*app, args->scenario);
  app->add_option("--out", args->out, "Output directory (created if missing)")->required();
  app->add_flag("--fig3", args->fig3, "Use the paper's Fig. 3 supervisor instead of synthesis");
  app->add_flag("--no-figures", args->no_figures, "Do not run the plotting script (des plot)");
  add_assume_certified_flag(*app, args->assume_certified);
  add_flight_options(*app, args->flight);
  return {app, [args] {
            const RunOutcome outcome = run_formation(*args);
            if (outcome.summary.is_null()) return outcome.code;
            if (!args->no_figures) plot_formation(args->out);
            std::cout << outcome.summary.dump() << '\n';
            return outcome.code;
          }};
}

}  // namespace des::cli
