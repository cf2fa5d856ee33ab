// des simulate: the closed loop of a scenario under a given supervisor.

#include <iostream>
#include <memory>

#include "abstraction/control/controller.h"
#include "abstraction/simulation/run_directory.h"
#include "abstraction/simulation/run_summary.h"
#include "command.h"
#include "formation_files.h"

namespace des::cli {

namespace {
struct SimulateArgs {
  std::string scenario, supervisor, plant, output;
  bool no_smoothing = false, assume_certified = false;
  FlightArgs flight;
};

int run_simulate(const SimulateArgs& args) {
  abstraction::ModelOptions model_options;
  model_options.assume_certified = args.assume_certified;
  const abstraction::FormationModel model =
      read_formation_model(args.scenario, args.plant, model_options);
  abstraction::SimulationOptions options = abstraction::simulation_options(model.scenario());
  options.smoothing = !args.no_smoothing;
  const abstraction::Vec2 start = abstraction::flight_start(flight_request(args.flight), model, options);
  const Automaton supervisor = read_automata({args.supervisor}).front();
  abstraction::Controller controller(model.plant(), supervisor);
  const abstraction::SimulationResult result =
      abstraction::simulate(model, controller, start, options);
  abstraction::write_simulation_file(args.output, model, result);

  std::cout << abstraction::simulation_line(model, result).dump() << '\n';
  if (result.status != abstraction::SimulationStatus::completed) {
    std::cerr << "des: the closed loop stopped at t = " << result.stop_time << " s: "
              << result.stop_reason << '\n';
    return kPropertyFails;
  }
  return kSuccess;
}
}  // namespace

Subcommand add_simulate(CLI::App& parent) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* app = parent.add_subcommand(
      "simulate", "Simulate the leader-follower closed loop under a supervisor");
  add_scenario_argument(*app, args->scenario);
  app->add_option("--supervisor", args->supervisor, "Supervisor automaton (.json, .gen, .ads or .fsm)")
      ->required()
      ->check(CLI::ExistingFile);
  app->add_option("-o,--output", args->output, "Trajectory (.csv or .json)")->required();
  app->add_flag("--no-smoothing", args->no_smoothing,
                "Switch all vertex values at once (no Theorem 3 rotation)");
  add_plant_option(*app, args->plant);
  add_assume_certified_flag(*app, args->assume_certified);
  add_flight_options(*app, args->flight);
  return {app, [args] { return run_simulate(*args); }};
}

}  // namespace des::cli
