#include <catch2/catch.hpp>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "abstraction/model/formation_design.h"
#include "abstraction/model/scenario.h"
#include "abstraction/verification/verifier.h"
#include "des/support/constants.h"
#include "des/support/error.h"

using namespace abstraction;

namespace {
using des::kPi;

Scenario load(const std::string& name) {
  return read_scenario_file(std::string(DES_SOURCE_DIR) + "/specs/uav/" + name);
}

struct Checked {
  FormationModel model;
  des::Automaton supervisor;
  VerifyResult result;
};

// Two flights through the detector per region and label: each flies the scenario's
// sample rate for up to eight crossing times, the costliest sample of all.
Checked check(const Scenario& scenario, bool assume_certified, std::size_t samples,
              unsigned threads = 2, bool closed_loop = false, std::size_t air_samples = 2) {
  ModelOptions model_options;
  model_options.assume_certified = assume_certified;
  Checked out{FormationModel(scenario, model_options), {}, {}};
  out.supervisor = design_supervisor(out.model).supervisor;
  VerifyOptions options;
  options.samples = samples;
  options.threads = threads;
  options.seed = 7;
  options.closed_loop = closed_loop;
  options.air_samples = air_samples;
  out.result = verify(out.model, &out.supervisor, options);
  return out;
}

bool reports(const VerifyResult& result, RegionId region, Label label) {
  for (const Counterexample& c : result.counterexamples)
    if (c.region == region && c.label == label) return true;
  return false;
}
}  // namespace

TEST_CASE("splitmix64 matches the reference sequence", "[verifier]") {
  CHECK(splitmix64(0) == 0xE220A8397B1DCDAFull);
  CHECK(sample_key(1, 2, Label::Cr_plus, 3) != sample_key(1, 2, Label::Cr_plus, 4));
  CHECK(sample_key(1, 2, Label::Cr_plus, 3) != sample_key(1, 3, Label::Cr_plus, 3));
}

TEST_CASE("the certified paper partition gives no counterexample", "[verifier]") {
  const Checked checked = check(load("paper_flight_test.json"), false, 24, 2, true);
  const VerifyResult& result = checked.result;
  INFO(verdict(result));
  CHECK(result.clean());
  CHECK(result.bisimilar);
  CHECK(result.region_trajectories == 24 * (171 * 5 - 19));
  CHECK(result.transition_trajectories > 0);
  CHECK(result.closed_loop_runs > 0);
  CHECK(verdict(result).rfind("no counterexample in ", 0) == 0);
  for (Label label : kLabels) {
    const LabelSummary& s = result.labels[static_cast<int>(label)];
    CHECK(s.worst_margin > 0);
    if (label != Label::C0) {
      CHECK(s.largest_exit_time > 0);
      CHECK(s.largest_bound_ratio <= 1);
    }
  }
  CHECK(result.largest_reach_time <= result.largest_reach_bound);
  CHECK(result.largest_step_ratio <= 1);
}

TEST_CASE("the verdict does not depend on the thread count", "[verifier]") {
  const Scenario scenario = load("broken_flipped_sign.json");
  const Checked one = check(scenario, true, 12, 1);
  const Checked two = check(scenario, true, 12, 2);
  CHECK(verify_report(one.model, {}, one.result).dump() ==
        verify_report(two.model, {}, two.result).dump());
}

TEST_CASE("a flipped sign is found", "[verifier]") {
  const Scenario scenario = load("broken_flipped_sign.json");
  const Checked checked = check(scenario, true, 16);
  const RegionId region = scenario.partition.id({3, 6});
  CHECK_FALSE(checked.model.certification().at(region, Label::Cr_minus).margin > 0);
  CHECK_FALSE(checked.result.clean());
  CHECK_FALSE(checked.result.bisimilar);
  CHECK(reports(checked.result, region, Label::Cr_minus));
  // Without --assume-certified the label is not offered, and nothing is wrong.
  CHECK(check(scenario, false, 8).result.clean());
}

TEST_CASE("a rotated vertex is found", "[verifier]") {
  const Scenario scenario = load("broken_rotated_vertex.json");
  const Checked checked = check(scenario, true, 64);
  CHECK_FALSE(checked.result.clean());
  CHECK(reports(checked.result, scenario.partition.id({4, 1}), Label::Ctheta_plus));
}

TEST_CASE("sectors too coarse make trajectories leave wrongly or stay", "[verifier]") {
  const Scenario scenario = load("broken_coarse_sectors.json");
  const Checked checked = check(scenario, true, 32);
  CHECK_FALSE(checked.result.clean());
  bool theta_label = false;
  for (const Counterexample& c : checked.result.counterexamples)
    theta_label |= c.label == Label::Ctheta_plus || c.label == Label::Ctheta_minus;
  CHECK(theta_label);
}

TEST_CASE("a table failing certification marginally is no violation", "[verifier]") {
  // u(v0) of Cr+ in R_3_5 turned 1 mrad past the tangent of the inner arc: the
  // condition against E_r+ fails at the arc's end, yet every trajectory from inside
  // still leaves outwards.
  Scenario scenario = load("paper_flight_test.json");
  const PolarPartition& partition = scenario.partition;
  const RegionId region = partition.id({2, 4});
  VertexTable table = scenario.tables.table(region, Label::Cr_plus);
  const double angle = partition.angle(4) + kPi / 2 + 1e-3;
  table[0] = scenario.vertex_speed * Vec2(std::cos(angle), std::sin(angle));
  scenario.tables.set_table(region, Label::Cr_plus, table);
  const Checked checked = check(scenario, true, 100);
  const LabelCertificate& certificate = checked.model.certification().at(region, Label::Cr_plus);
  CHECK(certificate.margin < 0);
  CHECK(certificate.margin > -0.01);
  INFO(verdict(checked.result));
  CHECK(checked.result.clean());
}

TEST_CASE("bad options are refused", "[verifier]") {
  const FormationModel model(load("paper_flight_test.json"));
  VerifyOptions options;
  options.samples = 0;
  CHECK_THROWS_AS(verify(model, nullptr, options), des::InputError);
  options.samples = 1;
  options.threads = 0;
  CHECK_THROWS_AS(verify(model, nullptr, options), des::InputError);
}

TEST_CASE("in real air, the constant winds of the bound find no counterexample", "[verifier]") {
  const Checked checked = check(load("paper_flight_test_windy.json"), false, 16);
  const VerifyResult& result = checked.result;
  INFO(verdict(result));
  CHECK(result.clean());
  // Two points per direction (16 samples over 8 directions) for every region and label.
  CHECK(result.wind_trajectories == 8 * 2 * (result.region_trajectories / 16));
  CHECK(result.largest_wind_bound_ratio > 0);
  CHECK(result.largest_wind_bound_ratio <= 1);
  const nlohmann::ordered_json report = verify_report(checked.model, {}, result);
  CHECK(report["real_air"]["wind_trajectories"] == result.wind_trajectories);
}

TEST_CASE("a verification that sampled nothing is not clean and says why", "[verifier]") {
  // Certified as it is, broken_too_windy keeps no label: no region-level sample, an
  // empty supervisor, no closed-loop run.
  const Checked empty = check(load("broken_too_windy.json"), false, 4, 1, true, 2);
  CHECK(empty.result.trajectories() == 0);
  CHECK(empty.result.violations == 0);
  CHECK_FALSE(empty.result.clean());
  REQUIRE(empty.result.empty_checks.size() == 2);
  CHECK(empty.result.empty_checks[0].check == Check::region);
  CHECK(empty.result.empty_checks[1].check == Check::closed_loop);
  CHECK(empty.supervisor.num_states() == 0);
  CHECK_THAT(verdict(empty.result), Catch::Contains("the closed_loop check had nothing to sample"));
  CHECK(verify_report(empty.model, {}, empty.result)["empty_checks"].size() == 2);
  // The same scenario with its labels kept samples every check.
  const Checked kept = check(load("broken_too_windy.json"), true, 2, 1, false, 0);
  CHECK(kept.result.region_trajectories > 0);
  CHECK(kept.result.empty_checks.empty());
}

TEST_CASE("a wind above a label's robust bound is a counterexample naming it", "[verifier]") {
  // W = 0.8 m/s, kept with --assume-certified for labels whose bound is lower.
  const Checked checked = check(load("broken_too_windy.json"), true, 8);
  const Certification& certification = checked.model.certification();
  bool named = false;
  for (const Counterexample& c : checked.result.counterexamples) {
    if (!c.wind) continue;
    named = true;
    CHECK((c.check == Check::region || c.check == Check::air));
    CHECK(c.wind->norm() == Approx(0.8));
    CHECK(c.wind_direction < 8);
    CHECK(certification.max_disturbance(c.region, c.label) < 0.8);
  }
  CHECK(named);
}

TEST_CASE("in real air, flights through the detector and the lag declare the predicted region",
          "[verifier]") {
  Scenario scenario = load("paper_flight_test_windy.json");
  const Checked checked = check(scenario, false, 8, 2, false, 5);
  INFO(verdict(checked.result));
  CHECK(checked.result.clean());
  // 5 flights for each label offered, against 8 samples each in the region check.
  CHECK(checked.result.air_trajectories == 5 * checked.result.region_trajectories / 8);
  // Without hysteresis the noise declares the neighbour of a start near an edge, and
  // C0 does not expect it: the flights name the noise seed that shows it.
  scenario.real_air.hysteresis = 0;
  const Checked plain = check(scenario, false, 8, 2, false, 5);
  bool declared = false;
  for (const Counterexample& c : plain.result.counterexamples) {
    if (c.check != Check::air) continue;
    declared = true;
    CHECK(c.noise_seed.has_value());
    CHECK(c.trace.size() == 3);
  }
  CHECK(declared);
}

TEST_CASE("a nominal scenario flies no wind", "[verifier]") {
  const Checked checked = check(load("broken_flipped_sign.json"), true, 8);
  CHECK(checked.result.wind_trajectories == 0);
  CHECK(checked.result.air_trajectories == 0);
  const nlohmann::ordered_json report = verify_report(checked.model, {}, checked.result);
  CHECK_FALSE(report.contains("real_air"));
  REQUIRE_FALSE(report["counterexamples"].empty());
  for (const auto& c : report["counterexamples"]) {
    CHECK_FALSE(c.contains("wind"));
    CHECK_FALSE(c.contains("realisation_seed"));
  }
}
