// The team's figures of merit, see abstraction/team/team_summary.h.

#include "abstraction/team/team_summary.h"

#include <nlohmann/json.hpp>

namespace abstraction {

bool TeamSummary::succeeded() const {
  return status == status_name(SimulationStatus::completed) && formation_kept && !entered_forbidden &&
         min_separation >= separation;
}

TeamSummary summarize_team(const TeamModel& model, const TeamSupervision& supervision,
                           const TeamSimulationResult& smoothed, const TeamSimulationResult& unsmoothed) {
  TeamSummary summary;
  summary.status = std::string(status_name(smoothed.status));
  summary.formation_kept = true;
  for (std::size_t i = 0; i < model.size(); ++i) {
    summary.names.push_back(model.follower(i).name);
    summary.followers.push_back(
        summarize_run(model.follower(i).model, smoothed.followers[i], unsmoothed.followers[i]));
    summary.formation_kept = summary.formation_kept && summary.followers.back().formation_kept &&
                             summary.followers.back().reach_time.has_value();
    summary.entered_forbidden = summary.entered_forbidden || summary.followers.back().entered_forbidden;
  }
  summary.separation = model.scenario().separation;
  summary.min_separation = smoothed.min_separation;
  summary.synthesis = team_route_name(supervision.route);
  summary.supervisor_states = supervision.states;
  if (supervision.route == TeamRoute::prioritised) {
    // The plan is the closed loop from the run's joint start: one path, whose states are
    // the initial one, one per start and detection, then one per step of the plan.
    const std::size_t before_plan = smoothed.trace.size() - smoothed.abstract_steps;
    summary.supervisor_states =
        std::to_string(smoothed.initial_rank ? 1 + before_plan + *smoothed.initial_rank : 0);
  }
  summary.progress_bound = smoothed.initial_rank;
  summary.abstract_steps = smoothed.abstract_steps;
  summary.waits = smoothed.waits.size();
  return summary;
}

nlohmann::ordered_json to_json(const TeamSummary& summary) {
  using json = nlohmann::ordered_json;
  json out;
  out["status"] = summary.status;
  json followers = json::array();
  for (std::size_t i = 0; i < summary.followers.size(); ++i) {
    json one;
    one["name"] = summary.names[i];
    const json single = to_json(summary.followers[i]);
    for (const auto& item : single.items()) one[item.key()] = item.value();
    followers.push_back(std::move(one));
  }
  out["followers"] = std::move(followers);
  out["separation_m"] = summary.separation;
  out["min_separation_m"] = summary.min_separation;
  out["formation_kept"] = summary.formation_kept;
  out["entered_forbidden"] = summary.entered_forbidden;
  out["synthesis"] = summary.synthesis;
  // Exact either way: JSON readers hold numbers as doubles, exact up to 2^53.
  const std::string& states = summary.supervisor_states;
  if (states.size() < 16)
    out["supervisor_states"] = std::stoull(states);
  else
    out["supervisor_states"] = states;
  out["progress_bound"] = summary.progress_bound ? json(*summary.progress_bound) : json(nullptr);
  out["abstract_steps"] = summary.abstract_steps;
  out["waits"] = summary.waits;
  return out;
}

}  // namespace abstraction
