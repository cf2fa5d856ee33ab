#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "abstraction/model/formation_design.h"
#include "abstraction/model/scenario.h"
#include "abstraction/simulation/closed_loop_starts.h"
#include "abstraction/simulation/run_summary.h"
#include "abstraction/thread_world.h"
#include "abstraction/verification/campaign.h"
#include "des/support/error.h"

using namespace abstraction;

namespace {
Scenario load(const std::string& name) {
  return read_scenario_file(std::string(DES_SOURCE_DIR) + "/specs/uav/" + name);
}

struct Designed {
  FormationModel model;
  des::Automaton supervisor;
};

Designed design(Scenario scenario, bool assume_certified = false) {
  ModelOptions options;
  options.assume_certified = assume_certified;
  Designed out{FormationModel(std::move(scenario), options), {}};
  out.supervisor = design_supervisor(out.model).supervisor;
  return out;
}

CampaignOptions flights(std::size_t count, unsigned threads, std::uint64_t seed = 1) {
  CampaignOptions options;
  options.flights = count;
  options.threads = threads;
  options.seed = seed;
  return options;
}

void check_same(const FlightRecord& a, const FlightRecord& b) {
  INFO("flight " << a.index);
  CHECK(a.index == b.index);
  CHECK(a.start == b.start);
  CHECK(a.start_region == b.start_region);
  CHECK(a.draws == b.draws);
  CHECK(a.realisation_seed == b.realisation_seed);
  CHECK(a.noise_seed == b.noise_seed);
  CHECK(a.duration == b.duration);
  CHECK(a.reach_bound == b.reach_bound);
  CHECK(a.status == b.status);
  CHECK(a.reached == b.reached);
  CHECK(a.reach_time == b.reach_time);
  CHECK(a.min_leader_distance == b.min_leader_distance);
  CHECK(a.max_control_step == b.max_control_step);
  CHECK(a.entered_forbidden == b.entered_forbidden);
  CHECK(a.failure == b.failure);
}
}  // namespace

TEST_CASE("a campaign does not depend on the thread count, and a flight not on the others",
          "[campaign]") {
  const Designed d = design(load("paper_flight_test_windy.json"));
  const std::vector<FlightRecord> one = run_campaign(d.model, d.supervisor, flights(4, 1));
  const std::vector<FlightRecord> two = run_campaign(d.model, d.supervisor, flights(4, 2));
  REQUIRE(one.size() == 4);
  REQUIRE(two.size() == 4);
  for (std::size_t k = 0; k < 4; ++k) {
    CHECK(one[k].index == k);
    check_same(one[k], two[k]);
  }
  // Flights 2 and 3 alone, as one process of a split campaign would fly them.
  CampaignOptions tail = flights(2, 2);
  tail.first = 2;
  const std::vector<FlightRecord> part = run_campaign(d.model, d.supervisor, tail);
  REQUIRE(part.size() == 2);
  check_same(part[0], one[2]);
  check_same(part[1], one[3]);
  // Another seed, other starts and realisations.
  const std::vector<FlightRecord> other = run_campaign(d.model, d.supervisor, flights(1, 1, 2));
  CHECK(other[0].start != one[0].start);
  CHECK(other[0].realisation_seed != one[0].realisation_seed);
  CHECK(other[0].noise_seed != one[0].noise_seed);
}

TEST_CASE("each flight is the simulate() run of its start and seeds", "[campaign]") {
  const Designed d = design(load("paper_flight_test_windy.json"));
  const std::vector<FlightRecord> records = run_campaign(d.model, d.supervisor, flights(3, 2));
  Controller controller(d.model.plant(), d.supervisor);
  for (const FlightRecord& r : records) {
    INFO("flight " << r.index);
    REQUIRE(r.realisation_seed);
    REQUIRE(r.noise_seed);
    CHECK(r.realisation_seed != r.noise_seed);
    SimulationOptions options = simulation_options(d.model.scenario());
    options.duration = r.duration;
    options.realisation_seed = r.realisation_seed;
    options.noise_seed = r.noise_seed;
    const SimulationResult run = simulate(d.model, controller, r.start, options);
    const RunSummary summary = summarize_run(d.model, run, run);
    CHECK(r.status == run.status);
    CHECK(r.reach_time == summary.reach_time);
    CHECK(r.reached == (run.status == SimulationStatus::completed && summary.formation_kept));
    CHECK(r.min_leader_distance == summary.min_leader_distance);
    CHECK(r.max_control_step == summary.max_control_step);
    CHECK(r.entered_forbidden == summary.entered_forbidden);
    CHECK(r.failure.empty() == (r.reached && !r.entered_forbidden));
    CHECK(r.duration >= d.model.scenario().duration);
    CHECK(r.duration >= r.reach_bound);
  }
  // The windy flight test's controller forms from these starts.
  for (const FlightRecord& r : records) CHECK(r.reached);
}

TEST_CASE("campaign starts lie in the horizon and in admissible regions", "[campaign]") {
  // A safety radius of 12 m forbids a large part of the disc, so that starts are rejected.
  Scenario scenario = load("paper_flight_test.json");
  scenario.safety_radius = 12;
  const Designed d = design(std::move(scenario));
  const std::vector<FlightRecord> records = run_campaign(d.model, d.supervisor, flights(40, 2));
  Controller planner(d.model.plant(), d.supervisor);
  const std::vector<double> bounds = reach_bounds(d.model, planner);
  std::size_t rejected = 0;
  for (const FlightRecord& r : records) {
    INFO("flight " << r.index << " from (" << r.start.x() << ", " << r.start.y() << ")");
    CHECK(r.start.norm() < d.model.partition().horizon());
    REQUIRE(d.model.partition().locate(r.start) == r.start_region);
    CHECK_FALSE(d.model.forbidden(r.start_region));
    CHECK(std::isfinite(bounds[r.start_region]));
    CHECK(r.reach_bound == bounds[r.start_region]);
    // A nominal scenario flies no realisation.
    CHECK_FALSE(r.realisation_seed);
    CHECK_FALSE(r.noise_seed);
    CHECK(r.min_leader_distance > d.model.scenario().safety_radius);
    rejected += r.draws - 1;
  }
  // With seed 1 some of the 40 flights had a start rejected before theirs.
  CHECK(rejected > 0);
  CHECK(summarize_campaign(records, 10).draws == records.size() + rejected);
}

TEST_CASE("a follower that cannot reach the ring fails its flights, with the reason",
          "[campaign]") {
  // Gusts of up to 0.8 m/s, above every label's robust bound: offered anyway, the labels
  // do not bring every follower in against the wind (with seed 1, flights 2 and 3 hover
  // short of ring 1 until the end).
  const Designed d = design(load("broken_too_windy.json"), true);
  const std::vector<FlightRecord> records = run_campaign(d.model, d.supervisor, flights(4, 2));
  const CampaignSummary summary = summarize_campaign(records, 5);
  REQUIRE_FALSE(summary.failures.empty());
  CHECK(summary.reached + summary.failures.size() >= records.size());
  for (const std::size_t i : summary.failures) {
    const FlightRecord& r = records[i];
    INFO("flight " << r.index << ": " << r.failure);
    CHECK_FALSE(r.failure.empty());
    CHECK((!r.reached || r.entered_forbidden));
  }
  const nlohmann::ordered_json report = campaign_report(d.model, flights(4, 2), records);
  CHECK(report["failures"].size() == summary.failures.size());
  CHECK(report["failures"][0]["reason"] == records[summary.failures[0]].failure);
  CHECK(report["failures"][0]["realisation_seed"].is_number_unsigned());
  CHECK(report["records"].size() == 4);
  CHECK(report["reached_fraction"].get<double>() < 1);
}

TEST_CASE("spread over processes, every rank ends with the records of one process",
          "[campaign]") {
  // Failing flights too, so that their reasons travel between the ranks.
  const Designed d = design(load("broken_too_windy.json"), true);
  const std::vector<FlightRecord> alone = run_campaign(d.model, d.supervisor, flights(5, 1));
  REQUIRE(std::any_of(alone.begin(), alone.end(),
                      [](const FlightRecord& r) { return !r.failure.empty(); }));
  for (unsigned size : {2u, 3u}) {
    ThreadWorld world(size);
    const std::vector<std::vector<FlightRecord>> ranks =
        world.on_all([&](const des::ProcessGroup& rank) {
          CampaignOptions options = flights(5, 1);
          options.processes = &rank;
          return run_campaign(d.model, d.supervisor, options);
        });
    for (unsigned r = 0; r < size; ++r) {
      INFO("rank " << r << " of " << size);
      REQUIRE(ranks[r].size() == alone.size());
      for (std::size_t k = 0; k < alone.size(); ++k) check_same(ranks[r][k], alone[k]);
    }
  }
  // A gather that loses a rank's records is refused.
  ThreadWorld lossy(2, 1u);
  CHECK_THROWS(lossy.on_all([&](const des::ProcessGroup& rank) {
    CampaignOptions options = flights(5, 1);
    options.processes = &rank;
    return run_campaign(d.model, d.supervisor, options);
  }));
}

TEST_CASE("a campaign without an admissible start, or without threads, is refused",
          "[campaign]") {
  const Designed d = design(load("paper_flight_test.json"));
  CHECK_THROWS_AS(run_campaign(d.model, d.supervisor, flights(1, 0)), des::InputError);
  // A supervisor without states admits no start.
  des::AutomatonBuilder empty("empty");
  CHECK_THROWS_AS(run_campaign(d.model, std::move(empty).build(), flights(1, 1)),
                  des::ModelError);
}

TEST_CASE("distributions: nearest-rank quantiles and equal bins over [min, max]",
          "[campaign]") {
  std::vector<double> values;
  for (int i = 100; i >= 1; --i) values.push_back(i);
  const Distribution d = distribution(values, 4);
  CHECK(d.count == 100);
  CHECK(d.min == 1);
  CHECK(d.max == 100);
  CHECK(d.median == 50);
  CHECK(d.p90 == 90);
  CHECK(d.p99 == 99);
  // Bins of width 99 / 4 = 24.75: [1, 25.75), [25.75, 50.5), [50.5, 75.25), [75.25, 100].
  CHECK(d.histogram == std::vector<std::size_t>{25, 25, 25, 25});
  const Distribution one = distribution({3.5}, 3);
  CHECK(one.median == 3.5);
  CHECK(one.p99 == 3.5);
  CHECK(one.histogram == std::vector<std::size_t>{1, 0, 0});
  const Distribution none = distribution({}, 2);
  CHECK(none.count == 0);
  CHECK(none.histogram == std::vector<std::size_t>{0, 0});
}
