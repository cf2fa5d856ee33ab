#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "abstraction/certification/certification.h"
#include "abstraction/control/actuator.h"
#include "abstraction/control/controller.h"
#include "abstraction/model/formation_model.h"
#include "abstraction/model/scenario.h"
#include "abstraction/simulation/simulation.h"
#include "des/support/constants.h"
#include "des/synthesis/supcon.h"

using namespace abstraction;

namespace {

using des::kPi;

Vec2 polar(double r, double theta) { return {r * std::cos(theta), r * std::sin(theta)}; }

Scenario spec(const std::string& name) {
  return read_scenario_file(std::string(DES_SOURCE_DIR) + "/specs/uav/" + name + ".json");
}

// The closed loop of the paper: the abstraction of `scenario`, its maximally permissive
// supervisor under the formation spec, and the ranked policy.
struct Loop {
  FormationModel model;
  const Abstraction& abstraction;
  des::Automaton supervisor;
  Controller controller;
  explicit Loop(const Scenario& s)
      : model(s),
        abstraction(model.abstraction()),
        supervisor(des::supcon(abstraction.plant, abstraction.spec)),
        controller(abstraction.plant, supervisor) {}
  // From the scenario's follower start.
  SimulationResult run(const SimulationOptions& options) {
    return simulate(model, controller, model.scenario().follower_start, options);
  }
  std::string name(const TimedEvent& event) const { return model.event_name(event.event); }
};

// The largest change of V_rel between consecutive samples.
double largest_jump(const SimulationResult& result) {
  double largest = 0;
  for (std::size_t k = 1; k < result.samples.size(); ++k)
    largest = std::max(largest, (result.samples[k].u - result.samples[k - 1].u).norm());
  return largest;
}

bool has_event(const Loop& loop, const SimulationResult& result, const std::string& name) {
  return std::any_of(result.events.begin(), result.events.end(),
                     [&](const TimedEvent& e) { return loop.name(e) == name; });
}

// Checks the properties the supervisor guarantees: the run completes in the target
// ring under C0, never enters a forbidden region and keeps out of the safety disc.
void require_formation(const Scenario& s, const Loop& loop, const SimulationResult& result) {
  REQUIRE(result.status == SimulationStatus::completed);
  REQUIRE(result.samples.size() == 6001);
  const Sample& last = result.samples.back();
  REQUIRE(last.region);
  CHECK(s.partition.index(*last.region).ring == 0);
  CHECK(last.label == Label::C0);
  CHECK(last.t == Approx(60));
  for (const Sample& sample : result.samples) {
    REQUIRE(sample.region);
    CHECK_FALSE(loop.abstraction.forbidden[*sample.region]);
    CHECK((sample.relative - s.leader).norm() > s.safety_radius);
  }
  for (const LabelSwitch& w : result.switches) CHECK_FALSE(loop.abstraction.forbidden[w.region]);
  CHECK_FALSE(has_event(loop, result, "d_out"));
}

}  // namespace

TEST_CASE("the paper's flight test reaches ring 1 and keeps the formation") {
  const Scenario s = spec("paper_flight_test");
  Loop loop(s);
  const SimulationResult result = loop.run(simulation_options(s));
  require_formation(s, loop, result);
  CHECK_FALSE(has_event(loop, result, "Ob"));
  // Straight in under Cr-: d_4_8, d_3_8, d_2_8, d_1_8, then C0 for good.
  REQUIRE(result.events.size() == 4);
  CHECK(loop.name(result.events.front()) == "d_4_8");
  CHECK(loop.name(result.events.back()) == "d_1_8");
  CHECK(result.switches.back().label == Label::C0);
  // The paper's helicopter got there after 17 s.
  CHECK(result.events.back().t > 10);
  CHECK(result.events.back().t < 20);
  // Cr- and C0 agree at the vertices they share, so even the first switch is smooth.
  CHECK(largest_jump(result) < 0.05);
  // The follower's velocity is the leader's plus V_rel, its position the desired one
  // (leader less its offset) plus x.
  const Sample& sample = result.samples[1234];
  CHECK((sample.follower_velocity - (Vec2(1.0, 0.5) + sample.u)).norm() < 1e-12);
  CHECK((sample.follower - (s.leader_path.position(sample.t) - s.leader + sample.relative)).norm() <
        1e-12);
}

TEST_CASE(
    "with the leader on the way the follower turns around it, and smoothing removes the jumps") {
  const Scenario s = spec("leader_on_path");
  Loop loop(s);
  SimulationOptions options = simulation_options(s);
  const SimulationResult smooth = loop.run(options);
  require_formation(s, loop, smooth);
  CHECK(has_event(loop, smooth, "Ob"));
  CHECK(std::any_of(smooth.switches.begin(), smooth.switches.end(),
                    [](const LabelSwitch& w) { return w.label == Label::Ctheta_plus; }));
  options.smoothing = false;
  const SimulationResult jumping = loop.run(options);
  require_formation(s, loop, jumping);
  CHECK(largest_jump(jumping) > 0.5);
  CHECK(largest_jump(smooth) < 0.1);
}

TEST_CASE("in real air the first belief is the take-off region, however close its edge") {
  const Scenario s = spec("paper_flight_test_windy");
  Loop loop(s);
  const PolarPartition& p = s.partition;
  // 5 cm inside R_3_19 from its ray shared with R_3_18, and 5 cm inside the horizon: a
  // first fix with 0.3 m of noise would name the region beyond about half the time.
  const double r = p.radius(2) + 0.5 * p.ring_width();
  const std::vector<Vec2> starts{polar(r, p.angle(18) + 0.05 / r),
                                 polar(p.horizon() - 0.05, 0.97)};
  for (const Vec2& start : starts) {
    const std::optional<RegionId> region = p.locate(start);
    REQUIRE(region);
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      INFO("start in " << p.region_name(*region) << ", noise seed " << seed);
      SimulationOptions options = simulation_options(s);
      options.noise_seed = seed;
      options.realisation_seed = seed;
      const SimulationResult result = simulate(loop.model, loop.controller, start, options);
      CHECK(result.status == SimulationStatus::completed);
      REQUIRE_FALSE(result.switches.empty());
      CHECK(result.switches.front().region == *region);
    }
  }
}

TEST_CASE("crossing times agree with the analytic crossing of a constant field") {
  const PolarPartition partition(50, 10, 20);
  ControlTables tables(partition, 1.5);
  const RegionId start = partition.id({3, 7});
  const double middle = partition.angle(7) + partition.sector_width() / 2;
  const Vec2 x0 = polar(20, middle);
  // From x0 in steps of 10 ms until one crosses a facet: the time before that step, and it.
  const auto fly_to_crossing = [&](Actuator& actuator) {
    Vec2 x = x0;
    double t = 0;
    Rk4Step step;
    while (!(step = rk4_step(partition, actuator, x, t, 0.01, 1e-9)).crossed) {
      x = step.x;
      t += step.length;
    }
    return std::make_pair(t, step);
  };
  SECTION("radially inward: through E_r- after (20 - r_4) / 1.5 s") {
    const Vec2 u = -1.5 * polar(1, middle);
    for (Label label : kLabels) tables.set_table(start, label, {u, u, u, u});
    Actuator actuator(partition, tables);
    actuator.start(start, Label::Cr_minus, 0);
    const auto [t, step] = fly_to_crossing(actuator);
    CHECK(std::abs(t + step.length - (20 - partition.radius(3)) / 1.5) < 2e-9);
    CHECK(step.region == partition.id({2, 7}));
  }
  SECTION("sideways: through the ray at theta_9") {
    // Along the tangent at the sector's middle, which stays within the ring.
    const Vec2 u = polar(1.5, middle + kPi / 2);
    for (Label label : kLabels) tables.set_table(start, label, {u, u, u, u});
    Actuator actuator(partition, tables);
    actuator.start(start, Label::Ctheta_plus, 0);
    const Vec2 e = polar(1, partition.angle(8));
    const auto cross = [](const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); };
    const double analytic = -cross(e, x0) / cross(e, u);
    const auto [t, step] = fly_to_crossing(actuator);
    CHECK(std::abs(t + step.length - analytic) < 2e-9);
    CHECK(step.region == partition.id({3, 8}));
  }
}

TEST_CASE("under C0 a trajectory stays in its region") {
  const PolarPartition partition(50, 10, 20);
  const ControlTables tables(partition, 1.5);
  for (RegionIndex at :
       {RegionIndex{0, 0}, RegionIndex{0, 18}, RegionIndex{4, 9}, RegionIndex{8, 18}}) {
    const RegionId id = partition.id(at);
    const double dr = partition.ring_width(), dtheta = partition.sector_width();
    for (double lr : {0.05, 0.5, 0.95})
      for (double lt : {0.05, 0.5, 0.95}) {
        Actuator actuator(partition, tables);
        actuator.start(id, Label::C0, 0);
        Vec2 x =
            polar(partition.radius(at.ring) + lr * dr, partition.angle(at.sector) + lt * dtheta);
        bool stayed = true;
        for (int k = 0; k < 6000 && stayed; ++k) {
          const Rk4Step step = rk4_step(partition, actuator, x, 0.01 * k, 0.01, 1e-9);
          stayed = !step.crossed;
          x = step.x;
        }
        CHECK(stayed);
      }
  }
}

TEST_CASE("a closed loop that cannot force the formation stops and says why") {
  const Scenario s = spec("paper_flight_test");
  SECTION("an empty supervisor: no rank at the start") {
    Loop loop(s);
    Controller empty(loop.abstraction.plant, des::Automaton());
    const SimulationResult result =
        simulate(loop.model, empty, s.follower_start, simulation_options(s));
    CHECK(result.status == SimulationStatus::no_rank_at_start);
    CHECK(result.samples.empty());
    CHECK(result.stop_time == 0);
    CHECK_THAT(result.stop_reason, Catch::Contains("empty"));
  }
  SECTION("a supervisor for another leader: the Ob it did not expect is rejected") {
    // Synthesised for the flight test, run with the leader on the follower's path.
    Loop loop(s);
    const FormationModel other(spec("leader_on_path"));
    const SimulationResult result =
        simulate(other, loop.controller, other.scenario().follower_start, simulation_options(s));
    CHECK(result.status == SimulationStatus::event_rejected);
    CHECK(result.stop_event == "Ob");
    CHECK(result.stop_time == 0);
    CHECK_THAT(result.stop_reason, Catch::Contains("Ob"));
    CHECK(result.samples.empty());
  }
  SECTION("a follower starting in a forbidden region") {
    Scenario inside = s;
    inside.follower_start = s.leader + Vec2(1, 0);
    Loop loop(inside);
    const SimulationResult result = loop.run(simulation_options(inside));
    CHECK(result.status == SimulationStatus::event_rejected);
    CHECK(result.stop_event ==
          detection_event(inside.partition, *inside.partition.locate(inside.follower_start)));
  }
}

TEST_CASE("the writers give one row or object per sample and the logs") {
  const Scenario s = spec("paper_flight_test");
  Loop loop(s);
  SimulationOptions options = simulation_options(s);
  options.duration = 5;
  const SimulationResult result = loop.run(options);
  REQUIRE(result.samples.size() == 501);

  std::ostringstream csv;
  write_simulation_csv(csv, s.partition, result);
  std::istringstream lines(csv.str());
  std::string line;
  std::getline(lines, line);
  CHECK(line ==
        "t,leader_x,leader_y,follower_x,follower_y,rel_x,rel_y,r,theta,region,label,u_x,u_y,vf_x,"
        "vf_y");
  std::getline(lines, line);
  CHECK(line.rfind("0,0,0,-12.8,26.4,-17.8,11.4,", 0) == 0);
  CHECK(line.find(",R_4_8,Cr-,") != std::string::npos);
  std::size_t rows = 1;
  while (std::getline(lines, line)) {
    ++rows;
    CHECK(std::count(line.begin(), line.end(), ',') == 14);
  }
  CHECK(rows == 501);

  std::ostringstream out;
  write_simulation_json(out, loop.model, result);
  const nlohmann::json root = nlohmann::json::parse(out.str());
  CHECK(root["status"] == "completed");
  CHECK(root["stop"].is_null());
  REQUIRE(root["samples"].size() == 501);
  CHECK(root["samples"][0]["region"] == "R_4_8");
  CHECK(root["samples"][0]["rel_x"] == -17.8);
  CHECK(root["samples"][500]["t"] == Approx(5));
  REQUIRE(root["events"].size() == result.events.size());
  CHECK(root["events"][1]["event"] == "d_3_8");
  CHECK(root["events"][1]["t"] == result.events[1].t);
  CHECK(root["switches"][0]["label"] == "Cr-");
  CHECK(root["switches"][0]["region"] == "R_4_8");
}

TEST_CASE("simulation options are checked") {
  const Scenario s = spec("paper_flight_test");
  Loop loop(s);
  SimulationOptions options = simulation_options(s);
  CHECK(options.dt == Approx(0.01));
  CHECK(options.transition_time == 0.5);
  options.dt = 0;
  CHECK_THROWS_AS(loop.run(options), std::invalid_argument);
  options.dt = 0.01;
  options.duration = -1;
  CHECK_THROWS_AS(loop.run(options), std::invalid_argument);
}
