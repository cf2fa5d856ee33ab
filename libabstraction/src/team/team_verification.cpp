// des verify on a team, see abstraction/team/team_verification.h.

#include "abstraction/team/team_verification.h"

#include <chrono>
#include <sstream>

#include <nlohmann/json.hpp>

#include "abstraction/verification/verification.h"
#include "des/support/error.h"

namespace abstraction {

bool TeamVerification::passed() const {
  if (supervisor_empty || !team.clean()) return false;
  for (const VerifyResult& result : followers)
    if (!result.clean()) return false;
  return true;
}

TeamVerification verify_team_formation(const TeamModel& model, const TeamVerificationOptions& options) {
  require_nominal_team(model.scenario(), "verified");
  const auto start = std::chrono::steady_clock::now();
  TeamVerification verification;
  verification.assume_certified = options.assume_certified;
  verification.checks = options.checks;
  verification.checks.closed_loop = false;
  TeamSynthesisOptions synthesis;
  synthesis.route = options.route;
  const TeamSupervision supervision = synthesise_team(model, synthesis);
  verification.route = supervision.route;
  verification.supervisor_states = supervision.states;
  const auto finish = [&] {
    verification.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return verification;
  };
  if (supervision.empty()) {
    verification.supervisor_empty = true;
    return finish();
  }
  for (std::size_t i = 0; i < model.size(); ++i) {
    const FormationModel& follower = model.follower(i).model;
    std::optional<std::size_t> same;
    for (std::size_t j = 0; j < i && !same; ++j)
      if (same_region_checks(model.follower(j).model, follower)) same = j;
    verification.followers.push_back(same ? verification.followers[*same]
                                          : verify(follower, nullptr, verification.checks));
    verification.shared_with.push_back(same);
  }
  TeamVerifyOptions flights;
  flights.runs = options.checks.samples;
  flights.seed = options.checks.seed;
  flights.threads = options.checks.threads;
  verification.team = verify_team(model, supervision, flights);
  return finish();
}

nlohmann::ordered_json to_json(const TeamModel& model, const TeamVerification& verification) {
  using json = nlohmann::ordered_json;
  json followers = json::array();
  for (std::size_t i = 0; i < verification.followers.size(); ++i) {
    const TeamFollower& f = model.follower(i);
    json one = verify_report(f.model, verification.checks, verification.followers[i]);
    one["name"] = f.name;
    const std::optional<std::size_t> same = verification.shared_with[i];
    one["shared_with"] = same ? json(model.follower(*same).name) : json(nullptr);
    followers.push_back(std::move(one));
  }
  json report;
  report["followers"] = std::move(followers);
  report["team"] = team_verify_report(model, verification.team);
  report["synthesis"] = team_route_name(verification.route);
  // Not counted when prioritised: each joint start has its own plan.
  report["supervisor_states"] =
      verification.supervisor_states.empty() ? json(nullptr) : json(verification.supervisor_states);
  report["assume_certified"] = verification.assume_certified;
  report["threads"] = verification.checks.threads;
  report["seconds"] = verification.seconds;
  return report;
}

std::string team_verification_text(const TeamModel& model, const TeamVerification& verification) {
  std::ostringstream text;
  for (std::size_t i = 0; i < verification.followers.size(); ++i) {
    const std::optional<std::size_t> same = verification.shared_with[i];
    const std::string lines = verification_text(model.follower(i).model, verification.followers[i]);
    const std::size_t end = lines.find('\n');
    text << model.follower(i).name << ": " << lines.substr(0, end)
         << (same ? " (the checks of " + model.follower(*same).name + ", which read the same)" : "")
         << lines.substr(end);
  }
  text << "team: " << team_verdict(verification.team) << '\n';
  for (const TeamCounterexample& c : verification.team.counterexamples) {
    text << "  run #" << c.index << " from";
    for (std::size_t i = 0; i < c.starts.size(); ++i)
      text << (i ? ", " : " ") << model.follower(i).name << " (" << c.starts[i].x() << ", "
           << c.starts[i].y() << ")";
    text << ": " << c.reason << '\n';
  }
  return text.str();
}

}  // namespace abstraction
