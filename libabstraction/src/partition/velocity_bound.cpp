// The velocity constraint set U of equation (1) (Karimoddini et al., Section II): a disc
// or a convex polygon, the latter checked once for convexity, orientation and the origin
// in its interior. Membership is O(1) for the disc and O(k) for a k-gon.

#include "abstraction/partition/velocity_bound.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "des/support/constants.h"

namespace abstraction {

namespace {

constexpr double kTwoPi = 2 * des::kPi;
constexpr double kRelativeTolerance = 1e-9;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

VelocityBound VelocityBound::disc(double radius) {
  if (!(radius > 0) || !std::isfinite(radius))
    throw std::invalid_argument("velocity bound: the disc radius must be positive and finite");
  VelocityBound bound;
  bound.radius_ = radius;
  return bound;
}

VelocityBound VelocityBound::polygon(std::vector<Vec2> vertices) {
  const std::size_t k = vertices.size();
  if (k < 3) throw std::invalid_argument("velocity bound: a polygon needs at least 3 vertices");
  double extent = 0;
  for (const Vec2& p : vertices) {
    if (!p.allFinite()) throw std::invalid_argument("velocity bound: a polygon vertex is not finite");
    extent = std::max(extent, p.norm());
  }
  double twice_area = 0;
  for (std::size_t i = 0; i < k; ++i) twice_area += cross(vertices[i], vertices[(i + 1) % k]);
  if (!(std::abs(twice_area) > 1e-12 * extent * extent))
    throw std::invalid_argument("velocity bound: the polygon has zero area");
  if (twice_area < 0) std::reverse(vertices.begin(), vertices.end());

  // Left turns everywhere are not enough (a pentagram turns left at every corner); the
  // turning angles of a simple convex polygon also add up to exactly one full turn.
  double turning = 0;
  for (std::size_t i = 0; i < k; ++i) {
    Vec2 in = vertices[(i + 1) % k] - vertices[i];
    Vec2 out = vertices[(i + 2) % k] - vertices[(i + 1) % k];
    if (in.norm() == 0) throw std::invalid_argument("velocity bound: repeated polygon vertex");
    double turn = cross(in, out);
    if (turn < -1e-12 * in.norm() * out.norm())
      throw std::invalid_argument("velocity bound: the polygon is not convex");
    turning += std::atan2(turn, in.dot(out));
  }
  if (std::abs(turning - kTwoPi) > 1e-6)
    throw std::invalid_argument("velocity bound: the polygon is not convex");

  for (std::size_t i = 0; i < k; ++i)
    if (!(cross(vertices[(i + 1) % k] - vertices[i], -vertices[i]) > 0))
      throw std::invalid_argument("velocity bound: the origin is not inside the polygon");

  VelocityBound bound;
  bound.vertices_ = std::move(vertices);
  return bound;
}

bool VelocityBound::contains(const Vec2& u) const {
  if (is_disc()) return u.norm() <= radius_ * (1 + kRelativeTolerance);
  // Each side is a half-plane n.u <= h with h > 0 (the origin is inside), so scaling the
  // tolerance with h makes it relative, as for the disc.
  const std::size_t k = vertices_.size();
  for (std::size_t i = 0; i < k; ++i) {
    Vec2 side = vertices_[(i + 1) % k] - vertices_[i];
    Vec2 outward(side.y(), -side.x());
    double h = outward.dot(vertices_[i]);
    if (!(outward.dot(u) <= h * (1 + kRelativeTolerance))) return false;
  }
  return true;
}

}  // namespace abstraction
