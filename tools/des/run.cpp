// des run: the end-to-end formation job of the paper's flight test: certify, abstract,
// synthesise, simulate with and without smoothing, export; then, as its last step, draw
// the figures (des plot).

#include <iostream>
#include <memory>

#include "abstraction/certification/certification_report.h"
#include "abstraction/control/controller.h"
#include "abstraction/model/formation_design.h"
#include "abstraction/simulation/run_summary.h"
#include "command.h"
#include "des/support/json_input.h"
#include "des/support/output_directory.h"
#include "formation_files.h"
#include "team_run.h"

namespace des::cli {

namespace {
struct RunArgs {
  std::string scenario, out, synthesis = "automatic";
  bool fig3 = false, no_figures = false, assume_certified = false;
  FlightArgs flight;
};

// Everything but the figures; the summary line is printed after them.
struct RunOutcome {
  int code = kSuccess;
  nlohmann::ordered_json summary;
};

RunOutcome run_formation(abstraction::Scenario scenario_read, const RunArgs& args) {
  OutputDirectory output(args.out, run_ownership({}));
  abstraction::ModelOptions options;
  options.assume_certified = args.assume_certified;
  const abstraction::FormationModel model(std::move(scenario_read), options);
  abstraction::SimulationOptions simulation = abstraction::simulation_options(model.scenario());
  const abstraction::Vec2 start = abstraction::flight_start(flight_request(args.flight), model, simulation);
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

  write_result(output.stage("plant.json"), model.plant());
  write_result(output.stage("spec.json"), model.abstraction().spec);
  write_result(output.stage("supervisor.json"), design.supervisor);
  write_supervisor_dot(output.stage("supervisor.dot"), model.plant(), design.supervisor);
  write_json(output.stage("certification.json"),
             abstraction::certification_report(model.partition(), model.certification()));
  write_json(output.stage("regions.json"), region_map(model, labels));
  write_simulation(output.stage("run.csv"), model, smoothed);
  write_simulation(output.stage("run.json"), model, smoothed);
  write_simulation(output.stage("run_unsmoothed.csv"), model, unsmoothed);

  RunOutcome outcome;
  nlohmann::ordered_json& summary_json = outcome.summary = abstraction::to_json(summary);
  summary_json["scenario"] = scenario.name;
  summary_json["supervisor"] = args.fig3 ? "fig3" : "synthesis";
  summary_json["supervisor_states"] = design.supervisor.num_states();
  summary_json["supervisor_transitions"] = design.supervisor.num_transitions();
  summary_json["plant_states"] = model.plant().num_states();
  summary_json["plant_transitions"] = model.plant().num_transitions();
  write_json(output.stage("summary.json"), summary_json);
  add_figures(output, {});
  output.commit();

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
int run_team_command(const nlohmann::json& document, const RunArgs& args) {
  const FlightArgs& flight = args.flight;
  const char* single = args.fig3                  ? "--fig3"
                       : flight.realisation_seed  ? "--realisation-seed"
                       : flight.noise_seed        ? "--noise-seed"
                       : !flight.relative_start.empty() ? "--relative-start"
                                                        : nullptr;
  if (single) throw InputError(single, "", "flies one follower; the scenario is a team");
  TeamRunArgs team;
  team.out = args.out;
  team.synthesis = args.synthesis;
  team.assume_certified = args.assume_certified;
  team.duration = flight.duration;
  const TeamRunOutcome outcome = run_team(abstraction::read_team_scenario(document, args.scenario), team);
  if (outcome.summary.is_null()) return outcome.code;
  if (!args.no_figures) plot_formation(args.out);
  std::cout << outcome.summary.dump() << '\n';
  return outcome.code;
}

}  // namespace

Subcommand add_run(CLI::App& parent) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* app = parent.add_subcommand(
      "run", "End to end: certify, abstract, synthesise, simulate, export and plot a scenario");
  add_scenario_argument(*app, args->scenario);
  app->add_option("--out", args->out,
                  "Output directory (created; an existing one may hold only an earlier run's output)")
      ->required();
  app->add_flag("--fig3", args->fig3, "Use the paper's Fig. 3 supervisor instead of synthesis");
  app->add_flag("--no-figures", args->no_figures, "Do not run the plotting script (des plot)");
  add_assume_certified_flag(*app, args->assume_certified);
  add_flight_options(*app, args->flight);
  app->add_option("--synthesis", args->synthesis,
                  "A team's route: modular (local supervisors proved nonconflicting), "
                  "monolithic (symbolic), prioritised (followers fly in waves, no joint set), or "
                  "automatic (monolithic for two followers, prioritised for more)")
      ->check(CLI::IsMember({"automatic", "modular", "monolithic", "prioritised"}));
  return {app, [args] {
            const nlohmann::json document = read_json_file(args->scenario);
            if (abstraction::is_team_scenario(document)) return run_team_command(document, *args);
            const RunOutcome outcome = run_formation(abstraction::read_scenario(document, args->scenario), *args);
            if (outcome.summary.is_null()) return outcome.code;
            if (!args->no_figures) plot_formation(args->out);
            std::cout << outcome.summary.dump() << '\n';
            return outcome.code;
          }};
}

}  // namespace des::cli
