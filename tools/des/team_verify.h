#pragma once
// des verify on a team scenario: each follower's region checks, then the team's
// closed-loop flights from sampled joint starts.

#include <string>

#include "abstraction/model/scenario.h"
#include "abstraction/team/team_verification.h"

namespace des::cli {

/// Prints each follower's verdict and counterexamples, then the team's; writes the
/// report (abstraction/team/team_verification.h) to `report` when it is not empty.
/// kSuccess when everything is clean, else kPropertyFails.
int verify_team_command(abstraction::TeamScenario team, const abstraction::TeamVerificationOptions& options,
                        const std::string& report);

}  // namespace des::cli
