#pragma once
// Closed-loop flight of a team: every follower's relative dynamics x_i' = u_i(x_i, t)
// by the fixed-step RK4 of abstraction/simulation/simulation.h, each with its own detector and
// actuator (Theorem 3 smoothing), one TeamController for all. Within a sampling step the
// earliest crossing of any follower is taken first (the others flown to its time), so
// the team's events reach the controller in the order they happen. A follower whose
// labels the supervisor holds back waits under C0. O(steps x followers + crossings x
// followers x log(dt / tolerance)).

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "abstraction/simulation/simulation.h"
#include "abstraction/team/team_controller.h"
#include "abstraction/team/team_model.h"

namespace abstraction {

/// One step of the team's abstract run: a start, event or label of one follower.
struct TeamStep {
  double t = 0;
  std::size_t follower = 0;
  std::string event;  // the team plant's event name, "<follower>.<event>"
};

/// A follower holding under C0 because the supervisor holds its labels back.
struct TeamWait {
  double t = 0;
  std::size_t follower = 0;
  RegionId region = 0;
};

struct TeamSimulationResult {
  SimulationStatus status = SimulationStatus::completed;
  double stop_time = 0;
  std::string stop_reason;  // empty when completed
  /// Per follower, as a single run gives them (status and stop are the team's).
  std::vector<SimulationResult> followers;
  std::vector<TeamStep> trace;
  /// Every wait, when it began (not in the followers' switches).
  std::vector<TeamWait> waits;
  /// The joint state's rank once every start is admitted: the bound on abstract steps.
  std::optional<std::size_t> initial_rank;
  std::size_t abstract_steps = 0;  // events and labels after the starts
  /// Least distance between two followers over the samples, and where.
  double min_separation = std::numeric_limits<double>::infinity();
  double min_separation_time = 0;
  std::size_t closest_first = 0, closest_second = 0;
};

/// Flies the team from `starts` (follower i's position relative to its desired one) on
/// the nominal path. Stops early, without throwing, when the supervisor does not admit
/// the joint start (no_rank_at_start), rejects an event (event_rejected) or makes a
/// follower wait where C0 is not offered (no_label). Prioritised, `planned` (made from
/// these starts by TeamPlanner::plan_start) spares planning the start again. Throws
/// std::invalid_argument for options simulate() refuses and a start count other than
/// the team's, des::InputError for a scenario in real air (require_nominal_team).
TeamSimulationResult simulate_team(const TeamModel& model, const TeamSupervision& supervision,
                                   const std::vector<Vec2>& starts, const SimulationOptions& options,
                                   const PlannedStart* planned = nullptr);

}  // namespace abstraction
