// des_bench_abstraction: times the continuous layer on a large partition (by default
// nr = ntheta = 1001, 10^6 regions): building and perturbing explicit vertex tables,
// certifying every region and label, what `des abstract` does with them (certify, build
// the plant and specification, write the compact plant file atomically; nominal, then
// with the robust certification of a scenario in real air), and one
// actuator-like evaluation (locate, local coordinates, weights, interpolation) at random
// points, on the large partition and on the paper's (nr = 10, ntheta = 20). One JSON
// line per phase; every phase is linear in the regions (or the evaluations).
//
// usage: des_bench_abstraction [nr ntheta [evaluations [repeats]]]

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "abstraction/certification/certification.h"
#include "abstraction/model/leader_geometry.h"
#include "abstraction/model/plant_builder.h"
#include "abstraction/partition/multi_affine.h"
#include "abstraction/partition/polar_partition.h"
#include "abstraction/partition/vertex_controls.h"
#include "des/io/automaton_io.h"

namespace {

using namespace abstraction;
using Clock = std::chrono::steady_clock;
using nlohmann::json;

constexpr int kUsageError = 2;

struct Options {
  double horizon = 50;
  int nr = 1001;
  int ntheta = 1001;
  long evaluations = 10'000'000;
  int repeats = 3;
  double speed = 1;
  // The leader and safety disc of specs/uav/paper_flight_test.json, target ring 1.
  Vec2 leader = Vec2(-5, -15);
  double safety_radius = 3;
};

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct Timing {
  double wall = std::numeric_limits<double>::infinity();
  double cpu = std::numeric_limits<double>::infinity();
};

double cpu_seconds_since(std::clock_t start) {
  return static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
}

// The best of `repeats` runs, wall clock and processor time apart: noise only adds, and
// on a shared machine the processor time still shows the cost of the work itself.
template <class Run>
Timing best_of(int repeats, Run&& run) {
  Timing best;
  for (int k = 0; k < repeats; ++k) {
    const Clock::time_point start = Clock::now();
    const std::clock_t cpu_start = std::clock();
    run();
    best.cpu = std::min(best.cpu, cpu_seconds_since(cpu_start));
    best.wall = std::min(best.wall, seconds_since(start));
  }
  return best;
}

// A small deterministic generator, cheap enough not to weigh on the timings it feeds.
struct SplitMix {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

// The paper's tables with every vertex value turned by its own small angle, so that no
// two regions share a table and certification cannot lean on the sector symmetry.
ControlTables explicit_tables(const PolarPartition& partition, double speed) {
  ControlTables tables(partition, speed);
  SplitMix rng{42};
  for (RegionId id = 0; id < partition.num_regions(); ++id)
    for (Label label : kLabels) {
      VertexTable table = tables.table(id, label);
      for (Vec2& u : table) {
        const double turn = 1e-3 * (2 * rng.unit() - 1);
        const double c = std::cos(turn), s = std::sin(turn);
        u = Vec2(c * u.x() - s * u.y(), s * u.x() + c * u.y());
      }
      tables.set_table(id, label, table);
    }
  return tables;
}

json bench_tables(const PolarPartition& partition, const Options& options,
                  ControlTables& tables) {
  const Timing t = best_of(options.repeats, [&] {
    tables = explicit_tables(partition, options.speed);
  });
  return {{"phase", "explicit_tables"},
          {"regions", partition.num_regions()},
          {"seconds", t.wall},
          {"cpu_seconds", t.cpu}};
}

json bench_certify(const PolarPartition& partition, const Options& options,
                   const ControlTables& tables, Certification& certification) {
  const VelocityBound bound = VelocityBound::disc(options.speed);
  const Timing t = best_of(options.repeats, [&] {
    certification = certify(partition, tables, bound);
  });
  std::size_t available = 0;
  double worst = std::numeric_limits<double>::infinity();
  for (RegionId id = 0; id < partition.num_regions(); ++id)
    for (Label label : kLabels) {
      const LabelCertificate& cert = certification.at(id, label);
      available += cert.available;
      if (cert.available) worst = std::min(worst, cert.margin);
    }
  const double labels = static_cast<double>(partition.num_regions()) * kNumLabels;
  return {{"phase", "certify"},
          {"regions", partition.num_regions()},
          {"labels", partition.num_regions() * kNumLabels},
          {"available", available},
          {"min_margin", worst},
          {"seconds", t.wall},
          {"ns_per_label", t.wall * 1e9 / labels},
          {"cpu_ns_per_label", t.cpu * 1e9 / labels}};
}

// The work of `des abstract --names never` on the explicit tables, timed as a whole and
// part by part: certify every region and label, build plant and specification (the
// builder always makes both), write the plant in the compact form through the atomic
// write into a fresh directory. The file is deleted outside the timings. Each part's
// figure is its own best over the repeats, as best_of does for a whole run. With a
// disturbance model, certification is the robust one of a scenario in real air.
json bench_certify_abstract_write(const PolarPartition& partition, const Options& options,
                                  const ControlTables& tables,
                                  const std::optional<DisturbanceModel>& disturbance) {
  namespace fs = std::filesystem;
  const VelocityBound bound = VelocityBound::disc(options.speed);
  const fs::path directory =
      fs::temp_directory_path() / ("des_bench_abstraction-" + std::to_string(::getpid()));
  fs::create_directories(directory);
  // Removes the directory and what is left in it however the phase ends.
  struct RemoveOnExit {
    fs::path directory;
    ~RemoveOnExit() {
      std::error_code ignored;
      fs::remove_all(directory, ignored);
    }
  } cleanup{directory};
  const std::string path = (directory / "plant.json").string();
  AbstractionOptions abstraction_options;
  abstraction_options.state_names = false;
  des::JsonWriteOptions write_options;
  write_options.state_names = false;

  Timing total, certify_part, build_part, write_part;
  auto keep_best = [](Timing& best, Clock::time_point wall_start, std::clock_t cpu_start) {
    best.cpu = std::min(best.cpu, cpu_seconds_since(cpu_start));
    best.wall = std::min(best.wall, seconds_since(wall_start));
  };
  std::size_t states = 0, transitions = 0, spec_states = 0, file_bytes = 0;
  for (int k = 0; k < options.repeats; ++k) {
    const Clock::time_point start = Clock::now();
    const std::clock_t cpu_start = std::clock();
    Clock::time_point part = start;
    std::clock_t cpu_part = cpu_start;
    auto next_part = [&](Timing& best) {
      keep_best(best, part, cpu_part);
      part = Clock::now();
      cpu_part = std::clock();
    };
    const Certification certification = certify(partition, tables, bound, 0, disturbance);
    next_part(certify_part);
    const Abstraction model = build_abstraction(
        partition, certification,
        forbidden_regions(partition, options.leader, options.safety_radius), abstraction_options);
    next_part(build_part);
    des::write_automaton_file(path, model.plant, write_options);
    next_part(write_part);
    keep_best(total, start, cpu_start);
    states = model.plant.num_states();
    transitions = model.plant.num_transitions();
    spec_states = model.spec.num_states();
    file_bytes = static_cast<std::size_t>(fs::file_size(path));
    fs::remove(path);
  }
  auto figures = [](const Timing& t) { return json{{"seconds", t.wall}, {"cpu_seconds", t.cpu}}; };
  json phase = {{"phase", disturbance ? "certify_abstract_write_real_air" : "certify_abstract_write"},
          {"regions", partition.num_regions()},
          {"plant_states", states},
          {"plant_transitions", transitions},
          {"spec_states", spec_states},
          {"file_bytes", file_bytes},
          {"seconds", total.wall},
          {"cpu_seconds", total.cpu},
          {"certify", figures(certify_part)},
          {"build", figures(build_part)},
          {"write", figures(write_part)}};
  if (disturbance) phase["disturbance"] = {{"band_m", disturbance->band}, {"bound_mps", disturbance->bound}};
  return phase;
}

// What the actuator does per sample: find the region, its local coordinates and the
// weights, and blend the label's vertex values. Points are uniform over the disc and
// drawn beforehand, so the timing holds the evaluation alone.
json bench_actuator(const PolarPartition& partition, const Options& options,
                    const ControlTables& tables) {
  SplitMix rng{7};
  std::vector<Vec2> points(static_cast<std::size_t>(options.evaluations));
  for (Vec2& x : points) {
    const double r = partition.horizon() * std::sqrt(rng.unit());
    const double theta = 2 * 3.14159265358979323846 * rng.unit();
    x = Vec2(r * std::cos(theta), r * std::sin(theta));
  }
  Vec2 sum = Vec2::Zero();
  const Timing t = best_of(options.repeats, [&] {
    Vec2 total = Vec2::Zero();
    std::size_t k = 0;
    for (const Vec2& x : points) {
      const PolarPoint polar = to_polar(x);
      const RegionId id = *partition.locate_polar(polar);
      const std::array<double, 2> lambda = partition.local_coordinates_polar(id, polar);
      const Label label = kLabels[k++ % kNumLabels];
      total += interpolate(vertex_weights(lambda[0], lambda[1]), tables.table(id, label));
    }
    sum = total;
  });
  return {{"phase", "actuator_eval"},
          {"regions", partition.num_regions()},
          {"evaluations", options.evaluations},
          {"seconds", t.wall},
          {"ns_per_eval", t.wall * 1e9 / static_cast<double>(options.evaluations)},
          {"cpu_ns_per_eval", t.cpu * 1e9 / static_cast<double>(options.evaluations)},
          {"checksum", sum.x() + sum.y()}};
}

Options parse(int argc, char** argv) {
  Options options;
  if (argc != 1 && argc != 3 && argc != 4 && argc != 5)
    throw std::invalid_argument("usage: des_bench_abstraction [nr ntheta [evaluations [repeats]]]");
  if (argc >= 3) options.nr = std::stoi(argv[1]), options.ntheta = std::stoi(argv[2]);
  if (argc >= 4) options.evaluations = std::stol(argv[3]);
  if (argc >= 5) options.repeats = std::stoi(argv[4]);
  if (options.evaluations < 1 || options.repeats < 1)
    throw std::invalid_argument("evaluations and repeats must be positive");
  return options;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  try {
    options = parse(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "des_bench_abstraction: " << e.what() << '\n';
    return kUsageError;
  }
  try {
    const PolarPartition partition(options.horizon, options.nr, options.ntheta);
    ControlTables tables(partition, options.speed);
    std::cout << bench_tables(partition, options, tables).dump() << std::endl;
    Certification certification;
    std::cout << bench_certify(partition, options, tables, certification).dump() << std::endl;
    const json nominal = bench_certify_abstract_write(partition, options, tables, std::nullopt);
    std::cout << nominal.dump() << std::endl;
    // The windy flight test's band (noise 0.3 m + hysteresis 0.35 m) and bound (0.2 m/s).
    json robust = bench_certify_abstract_write(partition, options, tables,
                                               DisturbanceModel{0.65, 0.2});
    robust["added_to_nominal"] =
        robust["seconds"].get<double>() / nominal["seconds"].get<double>() - 1;
    std::cout << robust.dump() << std::endl;
    std::cout << bench_actuator(partition, options, tables).dump() << std::endl;
    // The same evaluation on the paper's partition, whose tables stay in cache: the
    // difference to the large partition is the cost of fetching a table from memory.
    const PolarPartition paper(options.horizon, 10, 20);
    std::cout << bench_actuator(paper, options, ControlTables(paper, options.speed)).dump()
              << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "des_bench_abstraction: " << e.what() << '\n';
    return EXIT_FAILURE;
  }
}
