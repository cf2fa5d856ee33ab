// des verify: the sampled bisimulation check of a scenario's abstraction against its
// continuous dynamics, region by region, across smooth transitions and in closed loop;
// under mpirun spread over its processes, of which the first reports.

#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>

#include "abstraction/verification/verification.h"
#include "command.h"
#include "des/support/error.h"
#include "des/support/json_input.h"
#include "des/support/process_group.h"
#include "formation_files.h"
#include "team_verify.h"

namespace des::cli {

namespace {
struct VerifyArgs {
  std::string scenario, supervisor, plant, report, synthesis = "automatic";
  std::int64_t samples = 1000, threads = 1, wind_directions = 8, air_samples = 16;
  std::uint64_t seed = 1;
  bool assume_certified = false;
};

// The verification on every process of `world`. A failure of one process alone
// (memory, an interrupt) would leave the others waiting in an all-gather, so it ends them
// all, with the message and exit code guarded() gives it.
abstraction::Verification verify_everywhere(const ProcessWorld& world,
                                            const abstraction::FormationModel& model,
                                            const Automaton& supervisor,
                                            const abstraction::VerificationOptions& options) {
  try {
    return abstraction::verify_formation(model, supervisor, options);
  } catch (...) {
    if (world.size() == 1) throw;
    world.abort(guarded([]() -> int { throw; }));
  }
}

// The report, and the verdict and counterexamples on stdout.
int write_outputs(const VerifyArgs& args, const abstraction::FormationModel& model,
                  const abstraction::Verification& verification) {
  if (!args.report.empty()) write_json(args.report, abstraction::to_json(model, verification));
  std::cout << abstraction::verification_text(model, verification.result);
  // Out before MPI is finalised: once all have finalised, mpirun ends the job at the
  // first non-zero exit, and with it what this process had not yet written.
  std::cout.flush();
  return verification.passed() ? kSuccess : kPropertyFails;
}

// The checks' options of the command's flags.
abstraction::VerifyOptions checks_of(const VerifyArgs& args) {
  abstraction::VerifyOptions checks;
  checks.samples = static_cast<std::size_t>(args.samples);
  checks.threads = static_cast<unsigned>(args.threads);
  checks.seed = args.seed;
  checks.wind_directions = static_cast<std::size_t>(args.wind_directions);
  checks.air_samples = static_cast<std::size_t>(args.air_samples);
  return checks;
}

int run_team_verify(const nlohmann::json& document, const VerifyArgs& args) {
  if (!args.supervisor.empty()) throw InputError("--supervisor", "", "verifies one follower; the scenario is a team");
  if (!args.plant.empty()) throw InputError("--plant", "", "verifies one follower; the scenario is a team");
  abstraction::TeamVerificationOptions options;
  options.route = abstraction::team_route(args.synthesis, "--synthesis");
  options.assume_certified = args.assume_certified;
  options.checks = checks_of(args);
  return verify_team_command(abstraction::read_team_scenario(document, args.scenario), options, args.report);
}

int run_verify(const VerifyArgs& args) {
  const nlohmann::json document = read_json_file(args.scenario);
  if (abstraction::is_team_scenario(document)) return run_team_verify(document, args);
  if (!args.plant.empty() && args.supervisor.empty())
    throw InputError("--plant", "", "a given plant needs the supervisor made for it (--supervisor)");
  abstraction::ModelOptions model_options;
  model_options.assume_certified = args.assume_certified;
  const abstraction::FormationModel model =
      read_formation_model(args.scenario, args.plant, model_options, true);
  std::optional<Automaton> given;
  if (!args.supervisor.empty()) given = read_automata({args.supervisor}).front();
  const Automaton supervisor =
      abstraction::supervisor_to_verify(model, given ? &*given : nullptr, args.supervisor);
  abstraction::VerificationOptions options;
  options.assume_certified = args.assume_certified;
  options.checks = checks_of(args);
  // Every process has read the same files and built the same model by now, so an input
  // error has ended them all alike, before any joined MPI.
  const ProcessWorld world;
  options.checks.processes = &world;
  const abstraction::Verification verification =
      verify_everywhere(world, model, supervisor, options);
  if (world.size() == 1) return write_outputs(args, model, verification);
  // The others hold the same result. The first process writes it, and all exit with its
  // code, which also says whether the outputs could be written.
  const std::string code =
      world.rank() == 0
          ? std::string(1, static_cast<char>(guarded([&] { return write_outputs(args, model, verification); })))
          : std::string();
  return world.all_gather(code).front().at(0);
}
}  // namespace

Subcommand add_verify(CLI::App& parent) {
  auto args = std::make_shared<VerifyArgs>();
  CLI::App* app = parent.add_subcommand(
      "verify", "Check a scenario's abstraction against sampled trajectories (exit 1 on a "
                "counterexample)");
  add_scenario_argument(*app, args->scenario);
  app->add_option("--supervisor", args->supervisor,
                  "Supervisor automaton for the closed loop (default: synthesised)")
      ->check(CLI::ExistingFile);
  add_plant_option(*app, args->plant);
  app->add_option("--samples", args->samples,
                  "Trajectories per region and label, and closed-loop runs")
      ->check(CLI::PositiveNumber);
  app->add_option("--seed", args->seed, "Seed of the sample keys");
  app->add_option("--threads", args->threads, "Worker threads (per process under mpirun)")
      ->check(CLI::PositiveNumber);
  app->add_option("--wind-directions", args->wind_directions,
                  "Real air: angles of the constant winds of the bound (0: none)")
      ->check(CLI::NonNegativeNumber);
  app->add_option("--air-samples", args->air_samples,
                  "Real air: flights per region and label through the detector, the noise "
                  "and the lag (0: none)")
      ->check(CLI::NonNegativeNumber);
  app->add_option("--report", args->report, "Report (.json)");
  add_assume_certified_flag(*app, args->assume_certified);
  app->add_option("--synthesis", args->synthesis,
                  "A team's route: modular, monolithic, prioritised or automatic (as for des run)")
      ->check(CLI::IsMember({"automatic", "modular", "monolithic", "prioritised"}));
  return {app, [args] { return run_verify(*args); }};
}

}  // namespace des::cli
