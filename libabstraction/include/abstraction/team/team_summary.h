#pragma once
// The figures of merit of a team's run: each follower's (abstraction/simulation/run_summary.h) and
// the team's own, the least distance between two followers against the separation, the
// synthesis route and the supervisor's size. O(samples x followers).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "abstraction/simulation/run_summary.h"
#include "abstraction/team/team_model.h"
#include "abstraction/team/team_simulation.h"
#include "abstraction/team/team_synthesis.h"

namespace abstraction {

struct TeamSummary {
  std::string status;  // status_name() of the smoothed run
  std::vector<std::string> names;
  std::vector<RunSummary> followers;
  double separation = 0;      // m, the scenario's
  double min_separation = 0;  // m, over the smoothed run's samples
  bool formation_kept = false;     // every follower reached and kept its target ring
  bool entered_forbidden = false;  // some follower entered a forbidden region
  std::string synthesis;           // "modular", "monolithic" or "prioritised"
  /// Exact decimal: the closed loop's reachable states; prioritised, those of the plan
  /// from the run's joint start (0 when not admitted).
  std::string supervisor_states;
  std::optional<std::size_t> progress_bound;  // the joint start's rank
  std::size_t abstract_steps = 0;
  std::size_t waits = 0;
  /// Completed, formed and kept by all, nothing forbidden, separation kept.
  bool succeeded() const;
};

TeamSummary summarize_team(const TeamModel& model, const TeamSupervision& supervision,
                           const TeamSimulationResult& smoothed, const TeamSimulationResult& unsmoothed);

/// The team summary.json: status, followers ([{name, reach_time_s, final_distance_m,
/// min_leader_distance_m, max_control_step, ...the rest of a single summary}]),
/// separation_m, min_separation_m, formation_kept, entered_forbidden, synthesis,
/// supervisor_states (a number up to 2^53, else its decimal string), progress_bound
/// (null when unranked), abstract_steps, waits.
nlohmann::ordered_json to_json(const TeamSummary& summary);

}  // namespace abstraction
