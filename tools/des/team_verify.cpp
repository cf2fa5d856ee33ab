// des verify on a team: the library's team verification, printed.

#include "team_verify.h"

#include <iostream>

#include "abstraction/team/team_model.h"
#include "abstraction/team/team_verification.h"
#include "command.h"
#include "formation_files.h"

namespace des::cli {

int verify_team_command(abstraction::TeamScenario team, const TeamVerifyArgs& args) {
  abstraction::ModelOptions model_options;
  model_options.assume_certified = args.assume_certified;
  abstraction::require_nominal_team(team, "verified");
  const abstraction::TeamModel model(std::move(team), model_options);
  abstraction::TeamVerificationOptions options;
  options.route = abstraction::team_route(args.synthesis, "--synthesis");
  options.assume_certified = args.assume_certified;
  options.checks.samples = args.samples;
  options.checks.seed = args.seed;
  options.checks.threads = args.threads;
  options.checks.wind_directions = args.wind_directions;
  options.checks.air_samples = args.air_samples;
  const abstraction::TeamVerification verification = abstraction::verify_team_formation(model, options);
  if (verification.supervisor_empty) {
    std::cerr << "des: error: " << abstraction::empty_team_supervisor_reason() << '\n';
    return kPropertyFails;
  }
  std::cout << abstraction::team_verification_text(model, verification);
  std::cout.flush();
  if (!args.report.empty()) write_json(args.report, abstraction::to_json(model, verification));
  return verification.passed() ? kSuccess : kPropertyFails;
}

}  // namespace des::cli
