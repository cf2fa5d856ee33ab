#pragma once
// des run on a team as one library call, whatever the front end: the team's supervisor
// by its route, the joint start planned once (prioritised), the team flown with and
// without smoothing (Theorem 3), its summary and the record of team.json. O(synthesis +
// two team flights).

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "abstraction/team/team_model.h"
#include "abstraction/team/team_plan.h"
#include "abstraction/team/team_simulation.h"
#include "abstraction/team/team_summary.h"
#include "abstraction/team/team_synthesis.h"
#include "des/support/output_directory.h"

namespace abstraction {

struct TeamRunOptions {
  TeamRoute route = TeamRoute::automatic;
  std::optional<double> duration;  // s, in place of duration_s
};

struct TeamRun {
  TeamSupervision supervision;
  /// The team's supervisor admits no joint start: nothing was flown.
  bool supervisor_empty() const { return supervision.empty(); }
  std::optional<PlannedStart> planned;  // prioritised: the plan from the file's starts
  /// Prioritised: the team that flew when its start needed finer partitions
  /// (abstraction/team/team_refinement.h), `supervision` then being its own; null when
  /// the file's flew. Per follower, the refusal that refined it (empty: not refined).
  std::shared_ptr<const TeamModel> refined;
  std::vector<std::string> refined_reasons;
  const TeamModel& flown(const TeamModel& file) const { return refined ? *refined : file; }
  double duration = 0;                  // s, flown
  TeamSimulationResult smoothed, unsmoothed;
  TeamSummary summary;
  /// Why the run does not pass (stopped, too close, forbidden, not formed); empty when
  /// it does.
  std::string failure;
  /// A plan longer than the flight: what may cut it short; empty otherwise.
  std::string note;
};

/// Each follower starts at its scenario's follower_start; on the prioritised route, with
/// its partition refined where the file's cannot separate the start. Throws des::InputError for a
/// team in real air (require_nominal_team), and what synthesise_team throws.
TeamRun run_team_formation(const TeamModel& model, const TeamRunOptions& options);

/// The team summary.json: to_json(TeamSummary) and "scenario".
nlohmann::ordered_json to_json(const TeamModel& model, const TeamRun& run);

/// Follower i's summary.json: its RunSummary and "name".
nlohmann::ordered_json follower_summary(const TeamModel& model, const TeamRun& run, std::size_t i);

/// team.json: "plan" (prioritised: to_json of the planned start, else null), "followers"
/// (name, offset, start, start_region, the partition that flew and why it was refined),
/// "modules"
/// ({"name", "states", "transitions"}), "seconds" per stage, "ranks", "nonconflict"
/// (modular), "interacting_pairs", "trace" ({"t", "event"}), "waits" ({"t", "follower",
/// "region"}) and "stop" (null, or {"t", "reason"}).
nlohmann::ordered_json team_record(const TeamModel& model, const TeamRun& run);

/// Stages a team's run (abstraction/simulation/run_directory.h) and declares its
/// figures; the caller commits.
void stage_team_run(des::OutputDirectory& output, const TeamModel& model, const TeamRun& run);

}  // namespace abstraction
