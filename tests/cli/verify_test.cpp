// des verify on the paper's flight test and on fault-injected variants: exit 0 with "no
// counterexample", exit 1 with counterexamples, exit 2 for bad arguments.

#include <algorithm>
#include <cmath>

#include "cli/run_des.h"

using namespace des::cli_test;
using nlohmann::json;

namespace {
// The sanitizer build runs the command many times slower; fewer samples keep it short.
#if defined(__SANITIZE_ADDRESS__)
const std::string kSamples = "6";
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
const std::string kSamples = "6";
#else
const std::string kSamples = "40";
#endif
#else
const std::string kSamples = "40";
#endif

std::string uav(const std::string& name) { return DES_SOURCE_DIR "/specs/uav/" + name; }
}  // namespace

TEST_CASE("des verify: the paper's partition has no counterexample") {
  ScratchDir dir("verify_paper");
  const Run run = run_ok({"verify", uav("paper_flight_test.json"), "--samples", kSamples,
                          "--threads", "2", "--report", dir / "report.json"});
  CHECK_THAT(run.out, Catch::StartsWith("no counterexample in "));
  const json report = json::parse(read_text(dir / "report.json"));
  CHECK(report["violations"] == 0);
  CHECK(report["counterexamples"].empty());
  CHECK(report["bisimulation"]["bisimilar"] == true);
  CHECK_THAT(report["verdict"].get<std::string>(), Catch::StartsWith("no counterexample in "));
  CHECK(report["labels"]["Cr-"]["largest_exit_time_bound_s"].is_number());
  CHECK(report["step_control"].contains("exit_label_cap"));
}

TEST_CASE("des verify: a flipped sign is a violation with its trace") {
  ScratchDir dir("verify_flipped");
  const Run run = run_des({"verify", uav("broken_flipped_sign.json"), "--assume-certified",
                           "--samples", kSamples, "--report", dir / "report.json"});
  INFO(describe(run));
  REQUIRE(run.code == 1);
  const json report = json::parse(read_text(dir / "report.json"));
  REQUIRE_FALSE(report["counterexamples"].empty());
  const json& first = report["counterexamples"][0];
  CHECK(first["region"] == "R_4_7");
  CHECK(first["label"] == "Cr-");
  CHECK(first["trace"][0] == "d_4_7");
  CHECK(first["initial"].size() == 2);
}

TEST_CASE("des verify: coarse sectors and a rotated vertex are violations") {
  for (const char* name : {"broken_coarse_sectors.json", "broken_rotated_vertex.json"}) {
    const Run run =
        run_des({"verify", uav(name), "--assume-certified", "--samples", kSamples});
    INFO(name << '\n' << describe(run));
    CHECK(run.code == 1);
  }
}

TEST_CASE("des verify: the report does not depend on the thread count") {
  ScratchDir dir("verify_threads");
  for (const char* threads : {"1", "2"})
    run_des({"verify", uav("broken_flipped_sign.json"), "--assume-certified", "--samples", "6",
             "--seed", "11", "--threads", threads, "--report", dir / (std::string(threads) + ".json")});
  json one = json::parse(read_text(dir / "1.json"));
  json two = json::parse(read_text(dir / "2.json"));
  for (json* report : {&one, &two}) {
    report->erase("seconds");
    report->erase("threads");
  }
  CHECK(one == two);
}

TEST_CASE("des verify: a nominal report has the nominal keys only") {
  ScratchDir dir("verify_nominal_keys");
  run_ok({"verify", uav("paper_flight_test.json"), "--samples", "4", "--report",
          dir / "report.json"});
  const json report = json::parse(read_text(dir / "report.json"));
  std::vector<std::string> keys;
  for (const auto& item : report.items()) keys.push_back(item.key());
  std::sort(keys.begin(), keys.end());
  CHECK(keys == std::vector<std::string>{
                    "assume_certified", "bisimulation", "closed_loop", "counterexamples",
                    "empty_checks", "equilibria_checked", "labels", "processes", "region_trajectories",
                    "samples", "scenario", "seconds", "seed", "step_control", "threads",
                    "trajectories", "transition_trajectories", "verdict", "violations"});
}

TEST_CASE("des verify: a verification that sampled nothing does not pass") {
  // Certification removes every label of broken_too_windy: nothing is flown, and the
  // report says which checks were empty and why.
  ScratchDir dir("verify_empty");
  const Run run = run_des({"verify", uav("broken_too_windy.json"), "--samples", "4", "--report",
                           dir / "report.json"});
  INFO(describe(run));
  CHECK(run.code == 1);
  CHECK_THAT(run.out, Catch::Contains("the region check had nothing to sample: no region has a "
                                      "certified label"));
  const json report = json::parse(read_text(dir / "report.json"));
  CHECK(report["trajectories"] == 0);
  REQUIRE(report["empty_checks"].size() == 2);
  CHECK(report["empty_checks"][0]["check"] == "region");
  CHECK(report["empty_checks"][1]["check"] == "closed_loop");
  CHECK(report["empty_checks"][1]["reason"] == "the supervisor is empty");
  // The paper's flight test samples every check: none is empty.
  run_ok({"verify", uav("paper_flight_test.json"), "--samples", "4", "--report", dir / "paper.json"});
  CHECK(json::parse(read_text(dir / "paper.json"))["empty_checks"].empty());
}

TEST_CASE("des verify: in real air, no wind of the bound is a counterexample") {
  ScratchDir dir("verify_windy");
  const Run run = run_des({"verify", uav("paper_flight_test_windy.json"), "--samples", kSamples,
                           "--air-samples", "2",
                           "--threads", "2", "--report", dir / "report.json"});
  INFO(describe(run));
  const json report = json::parse(read_text(dir / "report.json"));
  CHECK(report["real_air"]["wind_directions"] == 8);
  CHECK(report["real_air"]["wind_trajectories"].get<int>() > 0);
  // The closed-loop runs fly their own gusts and noise from the known take-off region.
  CHECK(report["counterexamples"].empty());
  CHECK(report["closed_loop"]["runs"].get<int>() > 0);
  CHECK(run.code == 0);
}

TEST_CASE("des verify: a wind above a kept label's bound names the wind") {
  ScratchDir dir("verify_too_windy");
  const Run run = run_des({"verify", uav("broken_too_windy.json"), "--assume-certified",
                           "--air-samples", "2",
                           "--samples", "8", "--threads", "2", "--report", dir / "report.json"});
  INFO(describe(run));
  REQUIRE(run.code == 1);
  const json report = json::parse(read_text(dir / "report.json"));
  bool named = false;
  for (const json& c : report["counterexamples"]) {
    if (!c.contains("wind")) continue;
    named = true;
    CHECK((c["check"] == "region" || c["check"] == "air"));
    CHECK(c.contains("noise_seed") == (c["check"] == "air"));
    CHECK(std::hypot(c["wind"][0].get<double>(), c["wind"][1].get<double>()) == Approx(0.8));
  }
  CHECK(named);
}

TEST_CASE("des verify: bad arguments exit 2") {
  const std::string paper = uav("paper_flight_test.json");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"verify", paper, "--samples", "0"},
        std::vector<std::string>{"verify", paper, "--samples", "-3"},
        std::vector<std::string>{"verify", paper, "--threads", "0"},
        std::vector<std::string>{"verify", paper, "--wind-directions", "-1"},
        std::vector<std::string>{"verify", paper, "--air-samples", "-1"},
        std::vector<std::string>{"verify", uav("no_such_file.json")}}) {
    const Run run = run_des(args);
    INFO(describe(run));
    CHECK(run.code == 2);
    CHECK_FALSE(run.err.empty());
  }
  const std::string foreign = spec_file("small_factory/machine1.json");
  require_input_error(run_des({"verify", paper, "--supervisor", foreign, "--samples", "1"}),
                      foreign, "/events", "is not an event of the abstraction");
}
