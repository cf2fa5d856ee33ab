#pragma once
// The team's closed-loop check (des verify on a team): flights of the whole team from
// sampled joint starts, each follower's start uniform over its horizon disc (keyed, as
// des verify's), drawn again while the supervisor does not admit the joint start (a
// forbidden or conflicting start among them). Every flight must stay completed, keep
// the separation and the leader's disc, reach and keep every follower's target ring, and
// take at most its start's rank in abstract steps. O(runs x flight), on `threads`.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "abstraction/team/team_model.h"
#include "abstraction/team/team_simulation.h"
#include "abstraction/team/team_synthesis.h"

namespace abstraction {

struct TeamVerifyOptions {
  std::size_t runs = 1000;
  std::uint64_t seed = 1;
  unsigned threads = 1;
  std::size_t max_counterexamples = 3;
  /// Draws of one run's joint start before it counts as never admitted.
  std::size_t max_draws = 10000;
};

struct TeamCounterexample {
  std::size_t index = 0;        // the run
  std::vector<Vec2> starts;     // per follower, relative to its desired position
  std::vector<std::string> trace;
  std::string reason;
};

struct TeamVerifyResult {
  std::size_t runs = 0, failures = 0;
  std::size_t draws = 0;      // joint starts drawn, admitted or not
  std::size_t unadmitted = 0;  // runs whose every draw was refused
  double min_separation = 0;  // m, over every flight
  std::size_t max_abstract_steps = 0, max_progress_bound = 0;
  std::optional<double> max_reach_time;  // s: the last follower's, worst over the flights
  std::vector<TeamCounterexample> counterexamples;  // the first, by run index
  bool clean() const { return failures == 0 && unadmitted == 0; }
};

/// Deterministic for a seed whatever the thread count. Throws des::InputError naming
/// "samples" (the runs) or "threads" when it is 0.
TeamVerifyResult verify_team(const TeamModel& model, const TeamSupervision& supervision,
                             const TeamVerifyOptions& options);

/// "no counterexample in N team flights", or "F of N team flights fail".
std::string team_verdict(const TeamVerifyResult& result);

/// {"runs", "failures", "draws", "unadmitted", "min_separation_m", "max_reach_time_s",
/// "max_abstract_steps", "max_progress_bound", "counterexamples": [{"index", "starts":
/// [{"name", "relative": [x, y], "leader_frame": [x, y]}], "reason", "trace"}]}.
nlohmann::ordered_json team_verify_report(const TeamModel& model, const TeamVerifyResult& result);

}  // namespace abstraction
