// Keyed closed-loop starts and their reach bounds (docs/theory.md, "Sampled bisimulation
// check"): a key's point of the horizon disc by the inverse of the disc's radial
// distribution, and the bounds by walking each region's abstract path under the
// controller. O(1) per point, O(regions x path length) for the bounds.

#include "abstraction/simulation/closed_loop_starts.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "abstraction/certification/exit_analysis.h"
#include "abstraction/control/detector.h"
#include "des/support/constants.h"
#include "des/support/error.h"
#include "des/support/splitmix64.h"

namespace abstraction {

double unit_interval(std::uint64_t key) { return static_cast<double>(key >> 11) * 0x1.0p-53; }

Vec2 disc_start(const PolarPartition& partition, std::uint64_t key) {
  using des::kPi;
  // The factor keeps a draw of U1 near 1 off the horizon, where locate() finds no region.
  const double r = partition.horizon() * std::sqrt(unit_interval(key)) * (1 - 1e-9);
  const double theta = 2 * kPi * unit_interval(des::splitmix64(key));
  return {r * std::cos(theta), r * std::sin(theta)};
}

std::vector<double> reach_bounds(const FormationModel& model, Controller& planner) {
  const PolarPartition& partition = model.partition();
  const Certification& certification = model.certification();
  const RegionId n = static_cast<RegionId>(partition.num_regions());
  const Detector detector(model);
  std::vector<double> bounds(n, std::numeric_limits<double>::infinity());
  for (RegionId start = 0; start < n; ++start) {
    if (model.forbidden(start)) continue;
    planner.reset();
    try {
      std::optional<RegionId> region = start;
      double bound = 0;
      for (RegionId hops = 0; region && hops <= 2 * n; ++hops) {
        for (const des::EventId event : detector.events(region)) planner.observe(event);
        const std::optional<Label> label = planner.decide();
        if (!label) break;
        if (*label == Label::C0) {
          if (model.in_target(*region)) bounds[start] = bound;
          break;
        }
        bound += exit_time_bound(partition, *region, *label,
                                 certification.at(*region, *label).margin) +
                 model.scenario().transition_time;
        region = partition.neighbour(*region, *exit_edge(*label));
      }
    } catch (const des::ModelError&) {
      // The supervisor does not allow this start: its bound stays infinite.
    }
  }
  return bounds;
}

double run_duration(double duration, double transition_time, double bound) {
  return std::max(duration, bound + 2 * transition_time + 1);
}

}  // namespace abstraction
