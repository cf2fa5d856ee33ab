// des_bench_team: times a team of followers on the prioritised route. For N = 2..8
// followers on a ring of 12 m around the leader (the team_two_crossing parameters): the
// models, the planner and the plans, refined where needed, from 1000 keyed joint starts
// (for two, against the starts the monolithic supervisor admits). Then, on
// specs/uav/team_four_diamond.json: a 60 s flight at 100 Hz and verify_team's 1000
// flights. Prints one JSON line each.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <map>
#include <memory>
#include <numeric>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "abstraction/simulation/closed_loop_starts.h"
#include "abstraction/team/team_controller.h"
#include "abstraction/team/team_model.h"
#include "abstraction/team/team_plan.h"
#include "abstraction/team/team_refinement.h"
#include "abstraction/team/team_simulation.h"
#include "abstraction/team/team_synthesis.h"
#include "abstraction/team/team_verifier.h"
#include "des/support/splitmix64.h"

namespace {

using abstraction::Vec2;

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// What kind of refusal a plan's reason is, for the counts by kind.
std::string refusal_kind(const std::string& reason) {
  for (const char* kind : {"start in conflict", "starts where the leader forbids", "can neither wait nor fly",
                           "no turn can be forced", "beyond its horizon"})
    if (reason.find(kind) != std::string::npos) return kind;
  return reason;
}

// N followers evenly on a ring of 12 m, each starting 20 m further out and 0.6 rad on.
abstraction::TeamScenario ring_team(std::size_t n) {
  nlohmann::json root = {{"name", "ring_" + std::to_string(n)},
                         {"Rm", 50}, {"nr", 10}, {"ntheta", 20}, {"vertex_speed", 1.3},
                         {"safety_radius_m", 3}, {"separation_m", 4}, {"duration_s", 300},
                         {"transition_time_s", 0.5}, {"sample_rate_hz", 100}, {"target_ring", 1},
                         {"leader_path", {{"type", "line"}, {"start", {0, 0}}, {"velocity", {1.0, 0.5}}}}};
  nlohmann::json followers = nlohmann::json::array();
  const double pi = std::acos(-1.0);
  for (std::size_t k = 0; k < n; ++k) {
    const double phi = pi / 2 + 2 * pi * static_cast<double>(k) / static_cast<double>(n);
    followers.push_back({{"name", "f" + std::to_string(k)},
                         {"offset", {12 * std::cos(phi), 12 * std::sin(phi)}},
                         {"start", {32 * std::cos(phi + 0.6), 32 * std::sin(phi + 0.6)}}});
  }
  root["followers"] = followers;
  return abstraction::read_team_scenario(root, root["name"].get<std::string>() + ".json");
}

}  // namespace

int main(int argc, char** argv) try {
  const std::size_t max_followers = argc > 1 ? std::stoul(argv[1]) : 8;
  constexpr std::size_t kStarts = 1000;
  for (std::size_t n = 2; n <= max_followers; ++n) {
    auto start = std::chrono::steady_clock::now();
    const abstraction::TeamModel model(ring_team(n));
    const double model_ms = ms_since(start);
    abstraction::TeamSynthesisOptions options;
    options.route = abstraction::TeamRoute::prioritised;
    start = std::chrono::steady_clock::now();
    const abstraction::TeamSupervision supervision = abstraction::synthesise_team(model, options);
    const double planner_ms = ms_since(start);
    // Two followers: the joint starts the monolithic supervisor admits, for comparison.
    abstraction::TeamSupervision monolithic;
    if (n == 2) {
      abstraction::TeamSynthesisOptions exact;
      exact.route = abstraction::TeamRoute::monolithic;
      monolithic = abstraction::synthesise_team(model, exact);
    }
    // The measure of a start that real geometry allows: every pair of followers
    // further apart than the separation (plus both detector bands, none here) plus 0.5 m,
    // every follower outside the leader's safety disc.
    const double separation = model.scenario().separation;
    const double safety = model.follower(0).model.scenario().safety_radius;
    abstraction::TeamRefiner refiner(model);
    std::size_t admitted = 0, refined = 0, longest = 0, separable = 0, supervisor_admits = 0;
    std::size_t separable_flown = 0;
    std::map<std::string, std::size_t> refusals;  // of separable starts, by kind
    std::vector<double> plan_ms;
    for (std::size_t k = 0; k < kStarts; ++k) {
      std::vector<Vec2> starts, in_leader_frame;
      std::vector<abstraction::RegionId> regions;
      for (std::size_t i = 0; i < n; ++i) {
        const abstraction::PolarPartition& partition = model.follower(i).model.partition();
        starts.push_back(abstraction::disc_start(partition, des::splitmix64(k * n + i)));
        in_leader_frame.push_back(starts.back() + model.follower(i).offset);
        regions.push_back(partition.locate(starts.back()).value_or(0));
      }
      bool apart = true;
      for (std::size_t i = 0; i < n; ++i) {
        apart = apart && in_leader_frame[i].norm() > safety;
        for (std::size_t j = i + 1; j < n; ++j)
          apart = apart && (in_leader_frame[i] - in_leader_frame[j]).norm() > separation + 0.5;
      }
      separable += apart;
      if (n == 2) {
        const std::unique_ptr<abstraction::TeamController> c = abstraction::make_team_controller(model, monolithic);
        supervisor_admits += c->admit(0, regions[0]) && c->admit(1, regions[1]);
      }
      const auto one = std::chrono::steady_clock::now();
      const abstraction::RefinedStart planned = refiner.plan_start(starts);
      plan_ms.push_back(ms_since(one));
      if (!planned.planned.plan) {
        if (apart) ++refusals[refusal_kind(planned.planned.refusal)];
        continue;
      }
      ++admitted;
      refined += planned.refined();
      separable_flown += apart;
      longest = std::max(longest, planned.planned.plan->steps.size());
    }
    const double mean_ms = std::accumulate(plan_ms.begin(), plan_ms.end(), 0.0) / kStarts;
    std::sort(plan_ms.begin(), plan_ms.end());
    std::cout << nlohmann::ordered_json{{"bench", "team_plan"},
                                        {"followers", n},
                                        {"model_ms", model_ms},
                                        {"planner_ms", planner_ms},
                                        {"starts", kStarts},
                                        {"separable", separable},
                                        {"admitted", admitted},
                                        {"refined", refined},
                                        {"separable_admitted", separable_flown},
                                        {"separable_refused", refusals},
                                        {"monolithic_admits", n == 2 ? nlohmann::json(supervisor_admits) : nlohmann::json(nullptr)},
                                        {"plan_ms_mean", mean_ms},
                                        {"plan_ms_median", plan_ms[kStarts / 2]},
                                        {"plan_ms_max", plan_ms.back()},
                                        {"longest_plan", longest}}
                     .dump()
              << std::endl;
  }

  const std::string file = std::string(DES_SOURCE_DIR) + "/specs/uav/team_four_diamond.json";
  abstraction::TeamScenario scenario = abstraction::read_team_scenario_file(file);
  std::vector<Vec2> starts;
  for (const abstraction::TeamMember& member : scenario.followers) starts.push_back(member.scenario.follower_start);
  const abstraction::TeamModel model(std::move(scenario));
  abstraction::TeamSynthesisOptions options;
  options.route = abstraction::TeamRoute::prioritised;
  const abstraction::TeamSupervision supervision = abstraction::synthesise_team(model, options);
  abstraction::SimulationOptions simulation = abstraction::simulation_options(model.follower(0).model.scenario());
  simulation.duration = 60;
  std::vector<double> flights;
  for (int k = 0; k < 5; ++k) {
    const auto start = std::chrono::steady_clock::now();
    const abstraction::TeamSimulationResult run = abstraction::simulate_team(model, supervision, starts, simulation);
    flights.push_back(ms_since(start));
    if (run.status != abstraction::SimulationStatus::completed) throw std::runtime_error(run.stop_reason);
  }
  std::sort(flights.begin(), flights.end());
  std::cout << nlohmann::ordered_json{{"bench", "team_flight"}, {"scenario", model.scenario().name},
                                      {"followers", model.size()}, {"simulated_s", 60}, {"rate_hz", 100},
                                      {"median_ms", flights[2]}}
                   .dump()
            << std::endl;
  for (const unsigned threads : {1u, 2u}) {
    abstraction::TeamVerifyOptions verify;
    verify.threads = threads;
    const auto start = std::chrono::steady_clock::now();
    const abstraction::TeamVerifyResult result = abstraction::verify_team(model, supervision, verify);
    std::cout << nlohmann::ordered_json{{"bench", "team_verify"}, {"scenario", model.scenario().name},
                                        {"threads", threads}, {"runs", result.runs},
                                        {"failures", result.failures}, {"draws", result.draws},
                                        {"flown_s", model.follower(0).model.scenario().duration},
                                        {"seconds", ms_since(start) / 1000}}
                     .dump()
              << std::endl;
  }
  return 0;
} catch (const std::exception& error) {
  std::cerr << "des_bench_team: " << error.what() << '\n';
  return 1;
}
