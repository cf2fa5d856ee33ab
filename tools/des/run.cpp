// des run: the end-to-end formation job of the paper's flight test: certify, abstract,
// synthesise, simulate with and without smoothing, export; then, as its last step, draw
// the figures (des plot).

#include <iostream>
#include <memory>

#include "abstraction/simulation/formation_run.h"
#include "abstraction/simulation/run_directory.h"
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

RunOutcome run_single(abstraction::Scenario scenario_read, const RunArgs& args) {
  OutputDirectory output(args.out, abstraction::run_ownership({}));
  abstraction::ModelOptions options;
  options.assume_certified = args.assume_certified;
  const abstraction::FormationModel model(std::move(scenario_read), options);
  abstraction::FormationRunOptions run_options;
  run_options.source = args.fig3 ? abstraction::SupervisorSource::fig3 : abstraction::SupervisorSource::synthesis;
  run_options.flight = flight_request(args.flight);
  const abstraction::FormationRun run = abstraction::run_formation(model, run_options);
  if (run.supervisor_empty()) {
    std::cerr << "des: error: " << abstraction::empty_supervisor_reason() << '\n';
    return {kPropertyFails, nullptr};
  }
  RunOutcome outcome{run.failure.empty() ? kSuccess : kPropertyFails, abstraction::to_json(model, run)};
  abstraction::stage_run(output, model, run);
  output.commit();
  if (!run.failure.empty()) std::cerr << "des: " << run.failure << '\n';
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
            const RunOutcome outcome = run_single(abstraction::read_scenario(document, args->scenario), *args);
            if (outcome.summary.is_null()) return outcome.code;
            if (!args->no_figures) plot_formation(args->out);
            std::cout << outcome.summary.dump() << '\n';
            return outcome.code;
          }};
}

}  // namespace des::cli
