// A flight of the campaign (libabstraction campaign.h) flown again by des run and des
// simulate from its start and seeds; the flight options' errors exit 2.

#include <cstdio>

#include "abstraction/model/formation_design.h"
#include "abstraction/verification/campaign.h"
#include "cli/run_des.h"

using namespace des::cli_test;
using nlohmann::json;

namespace {
std::string uav(const std::string& name) { return DES_SOURCE_DIR "/specs/uav/" + name; }

// Round-trips a double through its text.
std::string exact(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}
}  // namespace

TEST_CASE("des run and des simulate fly a campaign's flight again from its start and seeds") {
  const abstraction::FormationModel model(
      abstraction::read_scenario_file(uav("paper_flight_test_windy.json")));
  const des::Automaton supervisor = abstraction::design_supervisor(model).supervisor;
  abstraction::CampaignOptions options;
  options.flights = 3;
  options.threads = 2;
  const std::vector<abstraction::FlightRecord> records =
      abstraction::run_campaign(model, supervisor, options);
  for (const abstraction::FlightRecord& r : records) {
    INFO("flight " << r.index);
    REQUIRE(r.realisation_seed);
    REQUIRE(r.noise_seed);
    REQUIRE(r.reach_time);
    ScratchDir dir("campaign_" + std::to_string(r.index));
    const std::vector<std::string> flight = {
        "--realisation-seed", std::to_string(*r.realisation_seed),
        "--noise-seed",       std::to_string(*r.noise_seed),
        "--relative-start",   exact(r.start.x()) + "," + exact(r.start.y()),
        "--duration",         exact(r.duration)};
    std::vector<std::string> run = {"run", uav("paper_flight_test_windy.json"), "--out",
                                    dir / "out", "--no-figures"};
    run.insert(run.end(), flight.begin(), flight.end());
    const Run ran = run_des(run);
    INFO(describe(ran));
    CHECK(ran.code == (r.reached ? 0 : 1));
    const json summary = json::parse(read_text(dir / "out/summary.json"));
    CHECK(summary["reach_time_s"].get<double>() == *r.reach_time);
    CHECK(summary["min_leader_distance_m"].get<double>() == r.min_leader_distance);
    CHECK(summary["status"] == std::string(abstraction::status_name(r.status)));

    std::vector<std::string> simulate = {"simulate", uav("paper_flight_test_windy.json"),
                                         "--supervisor", dir / "out/supervisor.json", "-o",
                                         dir / "again.csv"};
    simulate.insert(simulate.end(), flight.begin(), flight.end());
    const Run simulated = run_des(simulate);
    INFO(describe(simulated));
    CHECK(simulated.code == 0);
    CHECK(read_text(dir / "again.csv") == read_text(dir / "out/run.csv"));
  }
}

TEST_CASE("the flight options' errors exit 2") {
  ScratchDir dir("flight_errors");
  const std::string windy = uav("paper_flight_test_windy.json");
  const std::string out = dir / "out";
  // Seeds need a scenario in real air.
  for (const char* option : {"--realisation-seed", "--noise-seed"}) {
    const Run run = run_des({"run", uav("paper_flight_test.json"), "--out", out, option, "3"});
    require_input_error(run, option, "", "the scenario is not in real air");
  }
  require_input_error(run_des({"run", windy, "--out", out, "--relative-start", "40,40"}),
                      "--relative-start", "", "beyond the horizon Rm = 50 m");
  require_input_error(run_des({"run", windy, "--out", out, "--relative-start", "nan,0"}),
                      "--relative-start", "", "must be finite");
  CHECK_FALSE(fs::exists(out));
  // What the option parser refuses: a point of one or three numbers, a negative seed.
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"run", windy, "--out", out, "--relative-start", "1"},
        std::vector<std::string>{"run", windy, "--out", out, "--relative-start", "1,2,3"},
        std::vector<std::string>{"run", windy, "--out", out, "--relative-start", "1,x"},
        std::vector<std::string>{"run", windy, "--out", out, "--noise-seed", "-1"},
        std::vector<std::string>{"run", windy, "--out", out, "--duration", "0"},
        std::vector<std::string>{"simulate", windy, "--supervisor", windy, "-o", dir / "t.csv",
                                 "--realisation-seed", "x"}}) {
    const Run run = run_des(args);
    INFO(describe(run));
    CHECK(run.code == 2);
    CHECK_FALSE(run.err.empty());
    CHECK(run.out.empty());
  }
  CHECK_FALSE(fs::exists(out));
}
