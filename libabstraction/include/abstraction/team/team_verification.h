#pragma once
// des verify on a team as one library call, whatever the front end: the team's
// supervisor, each follower's region checks (verify() without its closed loop; a
// follower whose checks read what an earlier one's read shares that result,
// same_region_checks), then the team's flights (verify_team), with the report and the
// lines the command prints. O(distinct followers x verify() + verify_team()).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "abstraction/team/team_model.h"
#include "abstraction/team/team_synthesis.h"
#include "abstraction/team/team_verifier.h"
#include "abstraction/verification/verifier.h"

namespace abstraction {

struct TeamVerificationOptions {
  /// Each follower's region checks (closed_loop is not read: the team's flights are the
  /// closed loop); `samples`, `seed` and `threads` are also the team flights'.
  VerifyOptions checks;
  TeamRoute route = TeamRoute::automatic;
  bool assume_certified = false;  // how the model was built, for the report
};

struct TeamVerification {
  TeamRoute route = TeamRoute::automatic;  // the one used
  /// The closed loop's reachable states (decimal), empty when prioritised.
  std::string supervisor_states;
  /// The team's supervisor admits no joint start: nothing else was checked.
  bool supervisor_empty = false;
  VerifyOptions checks;  // of the followers' region checks
  bool assume_certified = false;
  std::vector<VerifyResult> followers;
  /// The earlier follower whose result a follower shares, if any.
  std::vector<std::optional<std::size_t>> shared_with;
  TeamVerifyResult team;
  double seconds = 0;  // synthesis and every check
  bool passed() const;
};

/// Throws des::InputError for a team in real air (a team flies the nominal path only),
/// and what synthesise_team, verify and verify_team throw.
TeamVerification verify_team_formation(const TeamModel& model, const TeamVerificationOptions& options);

/// {"followers": [verify_report() with "name" and "shared_with"], "team":
/// team_verify_report(), "synthesis", "supervisor_states" (null when prioritised),
/// "assume_certified", "threads", "seconds"}.
nlohmann::ordered_json to_json(const TeamModel& model, const TeamVerification& verification);

/// One verdict line per follower ("NAME: ..." and its counterexamples), then "team:
/// ..." and one line per listed team counterexample, each ending in a newline.
std::string team_verification_text(const TeamModel& model, const TeamVerification& verification);

}  // namespace abstraction
