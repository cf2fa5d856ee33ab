// des_bench_campaign: the Monte-Carlo flight campaign of a scenario (default the windy
// flight test) under its synthesised supervisor: 1000 flights on 2 threads from keyed
// admissible starts, each with its own gusts and noise. Optional arguments: flights,
// threads, scenario file, seed. Prints the campaign report as one JSON document, with
// the wall time and flights per second added; exit 1 when a flight fails. Under mpirun
// the flights are spread over the processes and the first prints the report, the same
// as one process's but for "threads", "processes" and the times.

#include <chrono>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "abstraction/model/formation_design.h"
#include "abstraction/model/formation_model.h"
#include "abstraction/verification/campaign.h"
#include "des/support/process_group.h"

int main(int argc, char** argv) try {
  abstraction::CampaignOptions options;
  options.flights = argc > 1 ? std::stoul(argv[1]) : 1000;
  options.threads = argc > 2 ? static_cast<unsigned>(std::stoul(argv[2])) : 2;
  const std::string file = argc > 3 ? argv[3]
                                    : std::string(DES_SOURCE_DIR) +
                                          "/specs/uav/paper_flight_test_windy.json";
  options.seed = argc > 4 ? std::stoull(argv[4]) : 1;
  const abstraction::FormationModel model(abstraction::read_scenario_file(file));
  const des::Automaton supervisor = abstraction::design_supervisor(model).supervisor;
  const des::ProcessWorld world;
  options.processes = &world;
  const auto start = std::chrono::steady_clock::now();
  const std::vector<abstraction::FlightRecord> records =
      abstraction::run_campaign(model, supervisor, options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::ordered_json report = abstraction::campaign_report(model, options, records);
  report["threads"] = options.threads;
  report["processes"] = world.size();
  report["seconds"] = seconds;
  report["flights_per_second"] = static_cast<double>(records.size()) / seconds;
  if (world.rank() == 0) std::cout << report.dump(1) << std::endl;
  return report["failures"].empty() ? 0 : 1;
} catch (const std::exception& e) {
  std::cerr << "des_bench_campaign: " << e.what() << '\n';
  return 2;
}
