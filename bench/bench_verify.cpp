// des_bench_verify: times the region-level sampled check (and the equilibria) of the
// paper's flight test partition, every label in every region, 1000 trajectories per
// region and label on 2 threads; optional arguments: samples, threads, scenario file.
// Prints one JSON line with trajectories per second.

#include <chrono>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "abstraction/model/formation_model.h"
#include "abstraction/verification/verifier.h"

int main(int argc, char** argv) try {
  const std::size_t samples = argc > 1 ? std::stoul(argv[1]) : 1000;
  const unsigned threads = argc > 2 ? static_cast<unsigned>(std::stoul(argv[2])) : 2;
  const std::string file =
      argc > 3 ? argv[3] : std::string(DES_SOURCE_DIR) + "/specs/uav/paper_flight_test.json";
  abstraction::ModelOptions model_options;
  model_options.assume_certified = true;
  const abstraction::FormationModel model(abstraction::read_scenario_file(file), model_options);
  abstraction::VerifyOptions options;
  options.samples = samples;
  options.threads = threads;
  options.transitions = false;
  options.closed_loop = false;
  options.air_samples = 0;  // the region level (and its winds) only
  const auto start = std::chrono::steady_clock::now();
  const abstraction::VerifyResult result =
      abstraction::verify(model, nullptr, options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::ordered_json line;
  line["scenario"] = model.scenario().name;
  line["samples_per_region_and_label"] = samples;
  line["threads"] = threads;
  line["trajectories"] = result.region_trajectories;
  line["seconds"] = seconds;
  line["trajectories_per_second"] = static_cast<double>(result.region_trajectories) / seconds;
  line["us_per_trajectory_per_thread"] =
      seconds * 1e6 * threads / static_cast<double>(result.region_trajectories);
  line["verdict"] = abstraction::verdict(result);
  std::cout << line.dump() << '\n';
  return result.clean() ? 0 : 1;
} catch (const std::exception& e) {
  std::cerr << "des_bench_verify: " << e.what() << '\n';
  return 2;
}
