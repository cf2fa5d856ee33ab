// des verify on a team: the library's team verification, printed.

#include "team_verify.h"

#include <iostream>

#include "abstraction/team/team_model.h"
#include "abstraction/team/team_verification.h"
#include "command.h"
#include "formation_files.h"

namespace des::cli {

int verify_team_command(abstraction::TeamScenario team, const abstraction::TeamVerificationOptions& options,
                        const std::string& report) {
  abstraction::ModelOptions model_options;
  model_options.assume_certified = options.assume_certified;
  abstraction::require_nominal_team(team, "verified");
  const abstraction::TeamModel model(std::move(team), model_options);
  const abstraction::TeamVerification verification = abstraction::verify_team_formation(model, options);
  if (verification.supervisor_empty) {
    std::cerr << "des: error: " << abstraction::empty_team_supervisor_reason() << '\n';
    return kPropertyFails;
  }
  std::cout << abstraction::team_verification_text(model, verification);
  std::cout.flush();
  if (!report.empty()) write_json(report, abstraction::to_json(model, verification));
  return verification.passed() ? kSuccess : kPropertyFails;
}

}  // namespace des::cli
