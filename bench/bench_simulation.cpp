// des_bench_simulation: times the closed loop of a formation scenario (by default the
// paper's flight test, 60 s at 100 Hz) apart from reading and synthesis, and one
// actuator control() evaluation, steady and while rotating. Prints one JSON line each.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <exception>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "abstraction/certification/certification.h"
#include "abstraction/control/actuator.h"
#include "abstraction/control/controller.h"
#include "abstraction/model/formation_model.h"
#include "abstraction/model/scenario.h"
#include "abstraction/simulation/simulation.h"
#include "des/synthesis/supcon.h"

namespace {

using abstraction::Vec2;

// Wall and processor time together: on a loaded machine the processor time is the
// figure that measures the code.
struct Timer {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  std::clock_t cpu = std::clock();
  double wall_ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall)
        .count();
  }
  double cpu_ms() const {
    return 1000.0 * static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC;
  }
};

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

// ns per control() call (wall, processor) over a grid of points inside the actuator's
// region, at times t0 + step * (k mod 1024).
std::pair<double, double> control_ns(const abstraction::PolarPartition& partition,
                                     const abstraction::Actuator& actuator, double t0, double step,
                                     double* sink) {
  constexpr int kCalls = 4'000'000;
  const abstraction::RegionIndex at = partition.index(actuator.region());
  std::vector<Vec2> points;
  for (int i = 1; i <= 8; ++i)
    for (int j = 1; j <= 8; ++j) {
      const double r = partition.radius(at.ring) + partition.ring_width() * i / 9;
      const double theta = partition.angle(at.sector) + partition.sector_width() * j / 9;
      points.emplace_back(r * std::cos(theta), r * std::sin(theta));
    }
  Vec2 sum = Vec2::Zero();
  const Timer timer;
  for (int k = 0; k < kCalls; ++k)
    sum += actuator.control(points[static_cast<std::size_t>(k) & 63], t0 + step * (k & 1023));
  const double wall = timer.wall_ms() * 1e6 / kCalls, cpu = timer.cpu_ms() * 1e6 / kCalls;
  *sink += sum.x() + sum.y();
  return {wall, cpu};
}

}  // namespace

int main(int argc, char** argv) try {
  const std::string path =
      argc > 1 ? argv[1] : std::string(DES_SOURCE_DIR) + "/specs/uav/paper_flight_test.json";

  const Timer reading;
  const abstraction::Scenario scenario = abstraction::read_scenario_file(path);
  const double read_ms = reading.wall_ms(), read_cpu_ms = reading.cpu_ms();

  const Timer synthesis;
  const abstraction::FormationModel model(scenario);
  const abstraction::Abstraction& abs = model.abstraction();
  const des::Automaton supervisor = des::supcon(abs.plant, abs.spec);
  abstraction::Controller controller(abs.plant, supervisor);
  const double synthesis_ms = synthesis.wall_ms(), synthesis_cpu_ms = synthesis.cpu_ms();

  const abstraction::SimulationOptions sim = abstraction::simulation_options(scenario);
  std::vector<double> wall, cpu;
  abstraction::SimulationResult result;
  for (int k = 0; k < 21; ++k) {
    const Timer run;
    result = abstraction::simulate(model, controller, scenario.follower_start, sim);
    wall.push_back(run.wall_ms());
    cpu.push_back(run.cpu_ms());
  }
  nlohmann::ordered_json line = {{"bench", "simulation"},
                                 {"scenario", scenario.name},
                                 {"status", std::string(abstraction::status_name(result.status))},
                                 {"samples", result.samples.size()},
                                 {"events", result.events.size()},
                                 {"switches", result.switches.size()},
                                 {"read_ms", read_ms},
                                 {"read_cpu_ms", read_cpu_ms},
                                 {"synthesis_ms", synthesis_ms},
                                 {"synthesis_cpu_ms", synthesis_cpu_ms},
                                 {"simulate_ms_median", median(wall)},
                                 {"simulate_ms_min", *std::min_element(wall.begin(), wall.end())},
                                 {"simulate_cpu_ms_median", median(cpu)}};
  std::cout << line.dump() << '\n';

  // The avoidance switch of the leader-on-path run: Ctheta+ carries the follower across
  // E_theta+, where Cr- takes over and the crossed ray's two vertices rotate.
  abstraction::Actuator actuator(scenario.partition, scenario.tables,
                                 {scenario.transition_time, true});
  const abstraction::RegionId region = *scenario.partition.locate(scenario.follower_start);
  actuator.start(region, abstraction::Label::Ctheta_plus, 0);
  actuator.switch_to(*scenario.partition.neighbour(region, abstraction::Edge::theta_plus),
                     abstraction::Label::Cr_minus, 0);
  double sink = 0;
  const auto rotating =
      control_ns(scenario.partition, actuator, 0, scenario.transition_time / 2048, &sink);
  const auto steady =
      control_ns(scenario.partition, actuator, scenario.transition_time + 1, 0, &sink);
  for (const auto& [state, ns] :
       {std::make_pair("steady", steady), std::make_pair("rotating", rotating)}) {
    nlohmann::ordered_json control = {{"bench", "actuator_control"},
                                      {"state", state},
                                      {"ns_per_call", ns.first},
                                      {"cpu_ns_per_call", ns.second},
                                      {"checksum", sink}};
    std::cout << control.dump() << '\n';
  }
  return 0;
} catch (const std::exception& error) {
  std::cerr << "des_bench_simulation: " << error.what() << '\n';
  return 2;
}
