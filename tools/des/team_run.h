#pragma once
// des run on a team scenario: synthesise the team's supervisor, fly the team with and
// without smoothing, write each follower's artefacts and the team's summary.

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "abstraction/model/scenario.h"
#include "abstraction/team/team_synthesis.h"

namespace des::cli {

struct TeamRunArgs {
  std::string out;
  std::string synthesis = "automatic";  // automatic, modular or monolithic
  bool assume_certified = false;
  std::optional<double> duration;  // s, in place of duration_s
};

struct TeamRunOutcome {
  int code = 0;
  nlohmann::ordered_json summary;  // null when nothing was flown
};

/// Writes into args.out, all or nothing, under the run's manifest (kRunManifest):
/// summary.json (the team's), team.json (the trace, the waits and the modules),
/// supervisors/<module>.json (modular) or guards.json (monolithic), and per follower
/// <name>/ with what a single des run writes.
TeamRunOutcome run_team(abstraction::TeamScenario team, const TeamRunArgs& args);

}  // namespace des::cli
