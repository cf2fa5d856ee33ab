// The actuator of Karimoddini et al.: u_c(x) = sum lambda_m(x) u(v_m) (Proposition 1),
// with Theorem 3's smooth switch, a rotation of the shared vertices' values over Delta t.
// O(1) per switch and per evaluation; cos and sin only while a rotation runs.

#include "abstraction/control/actuator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "abstraction/partition/multi_affine.h"

namespace abstraction {

namespace {

constexpr double kTwoPi = 6.28318530717958647692;

// The ring and sector boundary indices of vertex m (v1, v3 outer; v2, v3 at theta_{j+1}),
// sectors taken modulo the circle, which identifies the vertices two regions share.
std::array<int, 2> corner(const PolarPartition& partition, RegionId id, int m) {
  RegionIndex at = partition.index(id);
  return {at.ring + (m & 1), (at.sector + (m >> 1)) % partition.num_sectors()};
}

}  // namespace

Actuator::Actuator(const PolarPartition& partition, const ControlTables& tables,
                   const ActuatorOptions& options)
    : partition_(partition), tables_(&tables), options_(options) {
  if (tables.num_regions() != partition.num_regions())
    throw std::invalid_argument(
        "actuator: the control tables cover " + std::to_string(tables.num_regions()) +
        " regions, the partition has " + std::to_string(partition.num_regions()));
  if (!(options.transition_time >= 0) || !std::isfinite(options.transition_time))
    throw std::invalid_argument("actuator: the transition time must be finite and not negative");
}

void Actuator::start(RegionId region, Label label, double t) {
  region_ = region;
  at_ = partition_.index(region);
  label_ = label;
  target_ = tables_->table(region, label);
  for (Rotation& rotation : rotation_) rotation.active = false;
  rotation_start_ = rotation_end_ = t;
}

void Actuator::switch_to(RegionId region, Label label, double t) {
  const bool was_rotating = rotating(t);
  const double fraction = was_rotating ? rotation_fraction(t) : 0;
  const std::array<Rotation, 4> old_rotation = rotation_;
  const VertexTable old_target = target_;
  const RegionId old = region_;
  start(region, label, t);
  if (!options_.smoothing || options_.transition_time == 0) return;
  bool any = false;
  for (int m = 0; m < 4; ++m) {
    const std::array<int, 2> at = corner(partition_, region, m);
    for (int k = 0; k < 4; ++k) {
      if (corner(partition_, old, k) != at) continue;
      // A value still rotating is known in polar form already: its radius and angle are
      // the rotation's at `fraction`, which atan2 of the value would only approximate.
      const Rotation& before = old_rotation[static_cast<std::size_t>(k)];
      const bool turning = was_rotating && before.active;
      const Vec2 from =
          turning ? rotated(before, fraction) : old_target[static_cast<std::size_t>(k)];
      const Vec2& to = target_[static_cast<std::size_t>(m)];
      if (from == to) break;
      Rotation& rotation = rotation_[static_cast<std::size_t>(m)];
      rotation.active = true;
      rotation.from_radius = turning ? radius_at(before, fraction) : from.norm();
      rotation.to_radius = to.norm();
      // A zero value has no direction: the rotation then only scales along the other's.
      double to_angle = std::atan2(to.y(), to.x());
      rotation.from_angle =
          rotation.from_radius > 0
              ? (turning ? angle_at(before, fraction) : std::atan2(from.y(), from.x()))
              : to_angle;
      if (rotation.to_radius == 0) to_angle = rotation.from_angle;
      rotation.sweep = std::remainder(to_angle - rotation.from_angle, kTwoPi);
      any = true;
      break;
    }
  }
  if (any) rotation_end_ = t + options_.transition_time;
}

double Actuator::rotation_fraction(double t) const {
  return std::max(0.0, (t - rotation_start_) / options_.transition_time);
}

double Actuator::radius_at(const Rotation& rotation, double fraction) {
  return rotation.from_radius + fraction * (rotation.to_radius - rotation.from_radius);
}

double Actuator::angle_at(const Rotation& rotation, double fraction) {
  return rotation.from_angle + fraction * rotation.sweep;
}

Vec2 Actuator::rotated(const Rotation& rotation, double fraction) {
  const double radius = radius_at(rotation, fraction);
  const double angle = angle_at(rotation, fraction);
  return radius * Vec2(std::cos(angle), std::sin(angle));
}

VertexTable Actuator::vertex_values(double t) const {
  if (t >= rotation_end_) return target_;
  const double fraction = rotation_fraction(t);
  VertexTable values = target_;
  for (std::size_t m = 0; m < 4; ++m)
    if (rotation_[m].active) values[m] = rotated(rotation_[m], fraction);
  return values;
}

Vec2 Actuator::control(const Vec2& x, double t) const {
  const std::array<double, 2> local = partition_.local_coordinates_polar(at_, to_polar(x));
  const std::array<double, 4> weights =
      vertex_weights(std::clamp(local[0], 0.0, 1.0), std::clamp(local[1], 0.0, 1.0));
  if (t >= rotation_end_) return interpolate(weights, target_);
  return interpolate(weights, vertex_values(t));
}

}  // namespace abstraction
