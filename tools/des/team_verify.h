#pragma once
// des verify on a team scenario: each follower's region checks, then the team's
// closed-loop flights from sampled joint starts.

#include <cstdint>
#include <string>

#include "abstraction/model/scenario.h"

namespace des::cli {

struct TeamVerifyArgs {
  std::string report, synthesis = "automatic";
  std::size_t samples = 1000, wind_directions = 8, air_samples = 16;
  unsigned threads = 1;
  std::uint64_t seed = 1;
  bool assume_certified = false;
};

/// Prints each follower's verdict and counterexamples, then the team's; writes the
/// report ({"followers": [{"name", ...des verify's report}], "team": ..., "synthesis",
/// "threads", "seconds"}) when asked. kSuccess when everything is clean, else
/// kPropertyFails.
int verify_team_command(abstraction::TeamScenario team, const TeamVerifyArgs& args);

}  // namespace des::cli
