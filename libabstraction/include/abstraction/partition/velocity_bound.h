#pragma once
// The velocity constraint set U of equation (1): a disc about the origin or a convex
// polygon. Membership is O(1) for the disc and O(k) for a k-gon.

#include <vector>

#include "abstraction/partition/polar_partition.h"

namespace abstraction {

class VelocityBound {
 public:
  /// |u| <= radius. Throws std::invalid_argument unless radius > 0 and finite.
  static VelocityBound disc(double radius);
  /// A convex polygon given by its vertices in counter-clockwise or clockwise order.
  /// Throws std::invalid_argument when fewer than 3 vertices, non-finite, not convex, or
  /// of zero area, or when the origin (u = 0) is not inside.
  static VelocityBound polygon(std::vector<Vec2> vertices);

  /// Whether u lies in U, with a relative tolerance of 1e-9 so that the paper's values
  /// of norm exactly `speed` lie in the disc of radius `speed`.
  bool contains(const Vec2& u) const;
  bool is_disc() const { return vertices_.empty(); }
  double radius() const { return radius_; }
  /// Counter-clockwise vertices; empty for a disc.
  const std::vector<Vec2>& vertices() const { return vertices_; }

 private:
  double radius_ = 0;
  std::vector<Vec2> vertices_;
};

}  // namespace abstraction
