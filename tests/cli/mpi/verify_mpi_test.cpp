// des verify under mpirun, two processes of one thread each, against one process on two
// threads: stdout byte for byte and the report but for "seconds", "threads" and
// "processes" are the same, on a scenario with counterexamples of every kind (winds,
// closed-loop seeds) and on the windy flight test; and every process exits alike. The
// flight campaign likewise, where the benchmarks are built.

#include <sstream>

#include "cli/run_des.h"

using namespace des::cli_test;
using nlohmann::json;

namespace {

std::string uav(const std::string& name) { return DES_SOURCE_DIR "/specs/uav/" + name; }

// mpirun [flags] -n 2 PROGRAM ARGS... (by default the des command).
Run run_mpi(const std::vector<std::string>& args, const std::string& program = DES_COMMAND) {
  std::vector<std::string> words{"mpirun"};
  std::istringstream flags(DES_MPIEXEC_FLAGS);
  for (std::string flag; flags >> flag;) words.push_back(flag);
  words.insert(words.end(), {DES_MPIEXEC_NUMPROC_FLAG, "2", program});
  words.insert(words.end(), args.begin(), args.end());
  return run_program(DES_MPIEXEC, std::move(words));
}

json report_without_timing(const std::string& path, int processes) {
  json report = json::parse(read_text(path));
  CHECK(report["processes"] == processes);
  for (const char* key : {"seconds", "threads", "processes"}) report.erase(key);
  return report;
}

// Runs `args` both ways; returns the single process's report.
json compare(const std::string& tag, std::vector<std::string> args) {
  ScratchDir dir(tag);
  std::vector<std::string> many = args, one = args;
  many.insert(many.end(), {"--threads", "1", "--report", dir / "many.json"});
  one.insert(one.end(), {"--threads", "2", "--report", dir / "one.json"});
  const Run distributed = run_mpi(many);
  const Run alone = run_des(one);
  INFO("mpirun: " << describe(distributed));
  INFO("one process: " << describe(alone));
  CHECK(distributed.code == alone.code);
  CHECK(distributed.out == alone.out);
  const json report = report_without_timing(dir / "one.json", 1);
  CHECK(report_without_timing(dir / "many.json", 2).dump() == report.dump());
  return report;
}

}  // namespace

TEST_CASE("des verify under mpirun: counterexamples in the same order, the same report") {
  const json report = compare("mpi_too_windy", {"verify", uav("broken_too_windy.json"),
                                                "--assume-certified", "--samples", "24"});
  bool wind = false, seeds = false;
  for (const json& c : report["counterexamples"]) {
    wind = wind || c.contains("wind");
    seeds = seeds || c.contains("realisation_seed");
  }
  CHECK(wind);
  CHECK(seeds);
}

TEST_CASE("des verify under mpirun: the windy flight test") {
  const json report = compare("mpi_windy", {"verify", uav("paper_flight_test_windy.json"),
                                            "--samples", "20", "--wind-directions", "4"});
  CHECK(report["real_air"]["wind_trajectories"].get<int>() > 0);
  CHECK(report["closed_loop"]["runs"].get<int>() > 0);
}

TEST_CASE("des verify under mpirun: a report that cannot be written fails the whole job") {
  const Run run = run_mpi({"verify", uav("paper_flight_test.json"), "--samples", "2", "--report",
                           DES_BINARY_DIR "/no_such_dir/report.json"});
  INFO(describe(run));
  CHECK(run.code == 2);
  CHECK(run.out.empty());
  CHECK_THAT(run.err, Catch::Contains("des: error: "));
}

#ifdef DES_BENCH_CAMPAIGN
TEST_CASE("the flight campaign under mpirun: the same report as on two threads") {
  // 30 flights of the windy test, on 2 processes of 1 thread and on 1 process of 2.
  const std::string windy = uav("paper_flight_test_windy.json");
  const Run distributed = run_mpi({"30", "1", windy, "3"}, DES_BENCH_CAMPAIGN);
  const Run alone = run_program(DES_BENCH_CAMPAIGN, {"des_bench_campaign", "30", "2", windy, "3"});
  INFO("mpirun: " << describe(distributed));
  INFO("one process: " << describe(alone));
  REQUIRE(distributed.code == alone.code);
  json many = json::parse(distributed.out), one = json::parse(alone.out);
  CHECK(many["processes"] == 2);
  CHECK(one["processes"] == 1);
  for (json* report : {&many, &one})
    for (const char* key : {"seconds", "threads", "processes", "flights_per_second"})
      report->erase(key);
  CHECK(many.dump() == one.dump());
  CHECK(one["records"].size() == 30);
}
#endif
