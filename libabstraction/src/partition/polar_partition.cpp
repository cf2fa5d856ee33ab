// The polar partition of Karimoddini et al., Section II-A: ring and sector boundaries,
// region vertices, edge normals, neighbours and the local coordinates of equation (4).
// Every query is O(1): location divides by the ring and sector widths, it never searches.

#include "abstraction/partition/polar_partition.h"
#include "des/support/constants.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace abstraction {

namespace {

using des::kPi;
constexpr double kTwoPi = 2 * kPi;

int cell_of(double quotient) {
  double whole = std::floor(quotient);
  if (whole + 1 - quotient <= kBoundarySnap * (1 + quotient)) whole += 1;
  return static_cast<int>(whole);
}

Vec2 unit(double angle) { return {std::cos(angle), std::sin(angle)}; }

}  // namespace

std::array<int, 2> edge_vertices(Edge edge) {
  switch (edge) {
    case Edge::r_plus: return {1, 3};
    case Edge::r_minus: return {0, 2};
    case Edge::theta_plus: return {2, 3};
    case Edge::theta_minus: return {0, 1};
  }
  throw std::invalid_argument("edge_vertices: not an edge");
}

std::array<Edge, 2> vertex_edges(int m) {
  switch (m) {
    case 0: return {Edge::r_minus, Edge::theta_minus};
    case 1: return {Edge::r_plus, Edge::theta_minus};
    case 2: return {Edge::r_minus, Edge::theta_plus};
    case 3: return {Edge::r_plus, Edge::theta_plus};
  }
  throw std::invalid_argument("vertex_edges: vertex " + std::to_string(m) + " is not 0..3");
}

const char* edge_name(Edge edge) {
  switch (edge) {
    case Edge::r_plus: return "E_r+";
    case Edge::r_minus: return "E_r-";
    case Edge::theta_plus: return "E_theta+";
    case Edge::theta_minus: return "E_theta-";
  }
  throw std::invalid_argument("edge_name: not an edge");
}

PolarPoint to_polar(const Vec2& x) {
  // atan2 of a signed zero can be pi or -pi; the origin belongs to sector 0.
  if (x.x() == 0 && x.y() == 0) return {0, 0};
  double theta = std::atan2(x.y(), x.x());
  if (theta < 0) theta += kTwoPi;
  // A tiny negative angle plus 2pi rounds to 2pi itself, which lies outside [0, 2pi).
  if (theta >= kTwoPi) theta = 0;
  // sqrt of the sum of squares instead of hypot: several times faster, and overflow
  // only beyond 1e154 m, where any horizon is left far behind anyway.
  return {std::sqrt(x.x() * x.x() + x.y() * x.y()), theta};
}

PolarPartition::PolarPartition(double Rm, int nr, int ntheta)
    : Rm_(Rm), nr_(nr), ntheta_(ntheta) {
  if (!(Rm > 0) || !std::isfinite(Rm))
    throw std::invalid_argument("polar partition: the horizon Rm must be positive and finite");
  if (nr < 2) throw std::invalid_argument("polar partition: nr must be at least 2");
  if (ntheta < 3) throw std::invalid_argument("polar partition: ntheta must be at least 3");
  dr_ = Rm / (nr - 1);
  dtheta_ = kTwoPi / (ntheta - 1);
  inverse_dr_ = 1 / dr_;
  inverse_dtheta_ = 1 / dtheta_;
  for (int k = 0; k + 1 < ntheta; ++k) rays_.push_back(unit(angle(k)));
  rays_.push_back(rays_.front());
}

std::string PolarPartition::region_name(RegionId id) const {
  RegionIndex at = index(id);
  return "R_" + std::to_string(at.ring + 1) + "_" + std::to_string(at.sector + 1);
}

std::array<Vec2, 4> PolarPartition::vertices(RegionId id) const {
  RegionIndex at = index(id);
  double inner = radius(at.ring), outer = radius(at.ring + 1);
  Vec2 low = unit(angle(at.sector)), high = unit(angle(at.sector + 1));
  return {inner * low, outer * low, inner * high, outer * high};
}

std::optional<RegionId> PolarPartition::locate(const Vec2& x) const {
  return locate_polar(to_polar(x));
}

std::optional<RegionId> PolarPartition::locate_polar(const PolarPoint& p) const {
  if (!(p.r <= Rm_)) return std::nullopt;  // also rejects NaN
  if (!(p.r >= 0 && p.theta >= 0 && p.theta < kTwoPi))
    throw std::invalid_argument("locate_polar: not a point of to_polar");
  int ring = cell_of(p.r / dr_);
  if (ring >= num_rings()) ring = num_rings() - 1;
  int sector = cell_of(p.theta / dtheta_);
  if (sector >= num_sectors()) sector = 0;  // theta that rounds to 2pi is theta = 0
  return id({ring, sector});
}

std::optional<RegionId> PolarPartition::neighbour(RegionId id, Edge edge) const {
  RegionIndex at = index(id);
  switch (edge) {
    case Edge::r_plus:
      if (at.ring + 1 >= num_rings()) return std::nullopt;
      return this->id({at.ring + 1, at.sector});
    case Edge::r_minus:
      if (at.ring == 0) return std::nullopt;
      return this->id({at.ring - 1, at.sector});
    case Edge::theta_plus: return this->id({at.ring, (at.sector + 1) % num_sectors()});
    case Edge::theta_minus:
      return this->id({at.ring, (at.sector + num_sectors() - 1) % num_sectors()});
  }
  throw std::invalid_argument("neighbour: not an edge");
}

Vec2 PolarPartition::outer_normal(RegionId id, Edge edge, double phi) const {
  RegionIndex at = index(id);
  switch (edge) {
    case Edge::r_plus: return unit(phi);
    case Edge::r_minus: return -unit(phi);
    case Edge::theta_plus: return unit(angle(at.sector + 1) + kPi / 2);
    case Edge::theta_minus: return unit(angle(at.sector) - kPi / 2);
  }
  throw std::invalid_argument("outer_normal: not an edge");
}

std::array<double, 2> PolarPartition::local_coordinates(RegionId id, const Vec2& x) const {
  return local_coordinates_polar(id, to_polar(x));
}

bool PolarPartition::surely_in(RegionId id, const Vec2& x) const {
  constexpr double kSlack = 1e-12;
  const RegionIndex at = index(id);
  const double r2 = x.squaredNorm();
  const double inner = radius(at.ring), outer = radius(at.ring + 1);
  if (!(r2 > inner * inner * (1 + kSlack) && r2 < outer * outer * (1 - kSlack))) return false;
  // A sector spans at most pi (ntheta >= 3), so it is the points counter-clockwise of
  // its first ray and clockwise of its second.
  const Vec2& low = rays_[static_cast<std::size_t>(at.sector)];
  const Vec2& high = rays_[static_cast<std::size_t>(at.sector) + 1];
  const double off = kSlack * (std::abs(x.x()) + std::abs(x.y()));
  return low.x() * x.y() - low.y() * x.x() > off && x.x() * high.y() - x.y() * high.x() > off;
}

std::array<double, 2> PolarPartition::local_coordinates_polar(const RegionIndex& at,
                                                              const PolarPoint& p) const {
  // Measuring from the sector's middle puts the 2pi seam half a turn away, so points on
  // either side of a sector map continuously across its boundaries.
  double middle = angle(at.sector) + dtheta_ / 2;
  double offset = p.theta - middle;  // in (-2pi, 2pi): one turn at most brings it to [-pi, pi]
  if (offset > kPi) offset -= kTwoPi;
  else if (offset < -kPi) offset += kTwoPi;
  return {(p.r - radius(at.ring)) * inverse_dr_, 0.5 + offset * inverse_dtheta_};
}

}  // namespace abstraction
