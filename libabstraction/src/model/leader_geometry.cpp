// The leader's safety disc in the partition: the exact point-to-annular-sector distance
// (nearest point on the radius through the point, or on a bounding ray), the forbidden
// regions it touches and the obstacle regions outside them. O(regions).

#include "abstraction/model/leader_geometry.h"

#include <algorithm>
#include <cmath>

namespace abstraction {

namespace {

Vec2 unit(double angle) { return {std::cos(angle), std::sin(angle)}; }

// Distance from p to the part of the ray along the unit `direction` between radii r0, r1.
double distance_to_ray(const Vec2& p, const Vec2& direction, double r0, double r1) {
  const double t = std::clamp(p.dot(direction), r0, r1);
  return (p - t * direction).norm();
}

// When p's angle lies in the sector, the nearest point is on the radius through p, since
// every point of the sector has radius in [r0, r1]. Otherwise it is on one of the two
// rays: on an arc, distance falls as the angle nears p's, so an arc's nearest point to p
// is one of its ends.
double sector_distance(const Vec2& p, const PolarPoint& polar, double r0, double r1,
                       double a, double b, const Vec2& ray_a, const Vec2& ray_b) {
  if (polar.theta >= a && polar.theta <= b) return std::max({r0 - polar.r, polar.r - r1, 0.0});
  return std::min(distance_to_ray(p, ray_a, r0, r1), distance_to_ray(p, ray_b, r0, r1));
}

}  // namespace

double region_distance(const PolarPartition& partition, RegionId id, const Vec2& point) {
  const RegionIndex at = partition.index(id);
  const double a = partition.angle(at.sector), b = partition.angle(at.sector + 1);
  return sector_distance(point, to_polar(point), partition.radius(at.ring),
                         partition.radius(at.ring + 1), a, b, unit(a), unit(b));
}

std::vector<std::uint8_t> forbidden_regions(const PolarPartition& partition, const Vec2& leader,
                                            double safety_radius) {
  const int sectors = partition.num_sectors();
  std::vector<Vec2> rays(static_cast<std::size_t>(sectors) + 1);
  for (int k = 0; k <= sectors; ++k) rays[k] = unit(partition.angle(k));
  const PolarPoint polar = to_polar(leader);
  std::vector<std::uint8_t> forbidden(partition.num_regions(), 0);
  for (int ring = 0; ring < partition.num_rings(); ++ring) {
    const double r0 = partition.radius(ring), r1 = partition.radius(ring + 1);
    for (int sector = 0; sector < sectors; ++sector) {
      const double d = sector_distance(leader, polar, r0, r1, partition.angle(sector),
                                       partition.angle(sector + 1), rays[sector],
                                       rays[sector + 1]);
      if (d <= safety_radius) forbidden[partition.id({ring, sector})] = 1;
    }
  }
  return forbidden;
}

std::vector<std::uint8_t> obstacle_regions(const PolarPartition& partition,
                                           const std::vector<std::uint8_t>& forbidden) {
  const std::size_t sectors = static_cast<std::size_t>(partition.num_sectors());
  std::vector<std::uint8_t> obstacle(partition.num_regions(), 0);
  for (std::size_t id = sectors; id < obstacle.size(); ++id)
    obstacle[id] = !forbidden[id] && forbidden[id - sectors];
  return obstacle;
}

}  // namespace abstraction
