// The verifier's sample points and region sizes, see sampling.h.

#include "verification/sampling.h"

#include <algorithm>
#include <cmath>

#include "abstraction/simulation/closed_loop_starts.h"
#include "des/support/splitmix64.h"

namespace abstraction {

using des::splitmix64;

std::array<double, 2> sample_local(std::uint64_t key, std::size_t k, std::size_t n) {
  const double u1 = unit_interval(key);
  const double u2 = unit_interval(splitmix64(key));
  const double lo = kEdgeOffset, hi = 1 - kEdgeOffset;
  const auto inside = [&](double v) { return std::clamp(v, lo, hi); };
  if (k < 4) return {k % 2 ? hi : lo, k / 2 ? hi : lo};
  const std::size_t per_edge = std::max<std::size_t>(1, n / 16);
  const std::size_t near = std::min(n, 4 + 4 * per_edge);
  if (k < near) {
    const std::size_t q = k - 4;
    const double s = inside((static_cast<double>(q / 4) + u1) / static_cast<double>(per_edge));
    switch (kEdges[q % 4]) {
      case Edge::r_plus: return {hi, s};
      case Edge::r_minus: return {lo, s};
      case Edge::theta_plus: return {s, hi};
      case Edge::theta_minus: return {s, lo};
    }
  }
  const std::size_t g = static_cast<std::size_t>(std::sqrt(static_cast<double>(n - near) / 2));
  if (k - near < g * g) {
    const std::size_t q = k - near;
    return {inside((static_cast<double>(q / g) + u1) / static_cast<double>(g)),
            inside((static_cast<double>(q % g) + u2) / static_cast<double>(g))};
  }
  return {inside(u1), inside(u2)};
}

Vec2 local_point(const PolarPartition& partition, RegionId id, double lr, double lt) {
  const RegionIndex index = partition.index(id);
  const double r = partition.radius(index.ring) + lr * partition.ring_width();
  const double theta = partition.angle(index.sector) + lt * partition.sector_width();
  return {r * std::cos(theta), r * std::sin(theta)};
}

double table_speed(const VertexTable& table) {
  double speed = 0;
  for (const Vec2& u : table) speed = std::max(speed, u.norm());
  return speed;
}

double region_size(const PolarPartition& partition, RegionId id) {
  const double middle = partition.radius(partition.index(id).ring) + 0.5 * partition.ring_width();
  return std::min(partition.ring_width(), middle * partition.sector_width());
}
double region_extent(const PolarPartition& partition, RegionId id) {
  return partition.ring_width() +
         partition.radius(partition.index(id).ring + 1) * partition.sector_width();
}

}  // namespace abstraction
