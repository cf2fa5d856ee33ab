// The team's closed-loop check, see abstraction/team/team_verifier.h.

#include "abstraction/team/team_verifier.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "abstraction/simulation/closed_loop_starts.h"
#include "abstraction/simulation/run_summary.h"
#include "abstraction/verification/sample_key.h"
#include "des/support/error.h"
#include "des/support/parallel_for.h"
#include "des/support/splitmix64.h"

namespace abstraction {

namespace {

// Keys of the team's runs use this region, which no partition reaches (des verify's
// closed loop and the campaign use the two above it).
constexpr RegionId kTeamKey = 0xFFFFFFFDu;

struct Flight {
  std::size_t draws = 0;
  bool admitted = false;
  std::vector<Vec2> starts;
  std::string failure;  // empty when the flight passes
  std::vector<std::string> trace;
  double min_separation = 0;
  std::size_t steps = 0, bound = 0;
  std::optional<double> reach;  // the last follower's reach time
};

Flight fly(const TeamModel& model, const TeamSupervision& supervision, const TeamVerifyOptions& options,
           const SimulationOptions& simulation, std::size_t k) {
  const std::size_t n = model.size();
  const std::uint64_t run_key = sample_key(options.seed, kTeamKey, Label::C0, k);
  Flight flight;
  TeamSimulationResult run;
  for (std::size_t draw = 0; draw < options.max_draws && !flight.admitted; ++draw) {
    flight.starts.clear();
    for (std::size_t i = 0; i < n; ++i)
      flight.starts.push_back(disc_start(model.follower(i).model.partition(), des::splitmix64(run_key ^ (draw * n + i))));
    ++flight.draws;
    SimulationOptions flown = simulation;
    std::optional<PlannedStart> planned;
    if (supervision.planner) {
      // A start without a plan is not admitted; a plan fixes its flight's time bound
      // before the run: fly at least that long.
      planned = supervision.planner->plan_start(flight.starts);
      if (!planned->plan) continue;
      if (std::isfinite(planned->time_bound))
        flown.duration = run_duration(simulation.duration, simulation.transition_time, planned->time_bound);
    }
    run = simulate_team(model, supervision, flight.starts, flown, planned ? &*planned : nullptr);
    flight.admitted = run.status != SimulationStatus::no_rank_at_start;
  }
  if (!flight.admitted) return flight;
  flight.min_separation = run.min_separation;
  flight.steps = run.abstract_steps;
  flight.bound = run.initial_rank.value_or(0);
  std::ostringstream failure;
  if (run.status != SimulationStatus::completed) {
    failure << status_name(run.status) << " at " << run.stop_time << " s: " << run.stop_reason;
  } else if (run.min_separation < model.scenario().separation) {
    failure << model.follower(run.closest_first).name << " and " << model.follower(run.closest_second).name
            << " came " << run.min_separation << " m apart at " << run.min_separation_time
            << " s, closer than the separation " << model.scenario().separation << " m";
  } else if (run.abstract_steps > flight.bound) {
    failure << run.abstract_steps << " abstract steps, beyond the start's rank " << flight.bound;
  } else {
    for (std::size_t i = 0; i < n && failure.tellp() == 0; ++i) {
      const FormationModel& m = model.follower(i).model;
      const FormationReach reach = formation_reach(m, run.followers[i]);
      const std::string why = formation_failure(m, run.followers[i], reach);
      if (!why.empty()) failure << model.follower(i).name << " " << why;
      if (reach.time) flight.reach = std::max(flight.reach.value_or(0), *reach.time);
    }
  }
  flight.failure = failure.str();
  if (!flight.failure.empty())
    for (const TeamStep& step : run.trace) flight.trace.push_back(step.event);
  return flight;
}

}  // namespace

TeamVerifyResult verify_team(const TeamModel& model, const TeamSupervision& supervision,
                             const TeamVerifyOptions& options) {
  if (options.runs == 0) throw des::InputError("samples", "", "at least one team flight is needed");
  if (options.threads == 0) throw des::InputError("threads", "", "must be positive");
  const SimulationOptions simulation = simulation_options(model.follower(0).model.scenario());
  std::vector<Flight> flights(options.runs);
  des::parallel_for(options.runs, options.threads, [&](unsigned, std::size_t k) {
    flights[k] = fly(model, supervision, options, simulation, k);
  });
  TeamVerifyResult result;
  result.min_separation = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < flights.size(); ++k) {
    Flight& flight = flights[k];
    result.draws += flight.draws;
    if (!flight.admitted) {
      ++result.unadmitted;
      continue;
    }
    ++result.runs;
    result.min_separation = std::min(result.min_separation, flight.min_separation);
    result.max_abstract_steps = std::max(result.max_abstract_steps, flight.steps);
    result.max_progress_bound = std::max(result.max_progress_bound, flight.bound);
    if (flight.reach) result.max_reach_time = std::max(result.max_reach_time.value_or(0), *flight.reach);
    if (flight.failure.empty()) continue;
    ++result.failures;
    if (result.counterexamples.size() < options.max_counterexamples)
      result.counterexamples.push_back({k, std::move(flight.starts), std::move(flight.trace), std::move(flight.failure)});
  }
  return result;
}

std::string team_verdict(const TeamVerifyResult& result) {
  std::ostringstream text;
  if (result.clean())
    text << "no counterexample in " << result.runs << " team flights";
  else if (result.failures == 0)
    text << "no counterexample in " << result.runs << " team flights, but " << result.unadmitted
         << " runs found no admitted start";
  else
    text << result.failures << " of " << result.runs << " team flights fail"
         << (result.unadmitted ? ", " + std::to_string(result.unadmitted) + " runs found no admitted start" : "");
  return text.str();
}

nlohmann::ordered_json team_verify_report(const TeamModel& model, const TeamVerifyResult& result) {
  using json = nlohmann::ordered_json;
  json report;
  report["verdict"] = team_verdict(result);
  report["runs"] = result.runs;
  report["failures"] = result.failures;
  report["draws"] = result.draws;
  report["unadmitted"] = result.unadmitted;
  report["min_separation_m"] = result.runs ? json(result.min_separation) : json(nullptr);
  report["max_reach_time_s"] = result.max_reach_time ? json(*result.max_reach_time) : json(nullptr);
  report["max_abstract_steps"] = result.max_abstract_steps;
  report["max_progress_bound"] = result.max_progress_bound;
  json examples = json::array();
  for (const TeamCounterexample& c : result.counterexamples) {
    json starts = json::array();
    for (std::size_t i = 0; i < c.starts.size(); ++i) {
      const Vec2 frame = c.starts[i] + model.follower(i).offset;
      starts.push_back({{"name", model.follower(i).name},
                        {"relative", {c.starts[i].x(), c.starts[i].y()}},
                        {"leader_frame", {frame.x(), frame.y()}}});
    }
    examples.push_back({{"index", c.index}, {"starts", std::move(starts)}, {"reason", c.reason}, {"trace", c.trace}});
  }
  report["counterexamples"] = std::move(examples);
  return report;
}

}  // namespace abstraction
