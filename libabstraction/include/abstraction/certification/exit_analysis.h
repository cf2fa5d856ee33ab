#pragma once
// Exit analysis of the multi-affine field over one polar region (Karimoddini et al.,
// Theorems 1-2): its exact equilibria (the field is bilinear in the local coordinates,
// so they are the roots of one quadratic), the signed boundary functions of the four
// edges, and the exit-time bound of a certified exit label. O(1) per region and label.

#include <array>
#include <vector>

#include "abstraction/partition/control_label.h"
#include "abstraction/partition/polar_partition.h"
#include "abstraction/partition/vertex_controls.h"

namespace abstraction {

struct Equilibrium {
  double lambda_r = 0;
  double lambda_theta = 0;
  Vec2 point = Vec2::Zero();  // Cartesian; the origin for lambda_r = 0 in ring 1
};

/// The zeros of g(lambda_r, lambda_theta) = sum_m lambda_m u(v_m) in the closed unit
/// square (up to a relative 1e-9), found exactly: for fixed lambda_theta the field is
/// affine in lambda_r, so a zero needs its two coefficient vectors parallel, which is a
/// quadratic in lambda_theta. When that quadratic vanishes identically (a curve of
/// zeros) the curve is represented by its points at 65 equally spaced lambda_theta; a
/// segment of zeros at fixed lambda_theta by its midpoint.
std::vector<Equilibrium> equilibria(const PolarPartition& partition, RegionId id,
                                    const VertexTable& table);

/// The boundary functions of the four edges at x, indexed like kEdges and in metres:
/// r - r_{i+1}, r_i - r, r (theta - theta_{j+1}) and r (theta_j - theta), with theta
/// unwrapped to within pi of the sector's middle. All are <= 0 exactly on the closed
/// region; the one that turns positive first names the exit edge.
std::array<double, 4> boundary_values(const PolarPartition& partition, RegionId id,
                                      const Vec2& x);

/// The greatest distance from a point of the region to the line (for a ray) or circle
/// (for an arc) of `edge`: the ring width for arcs, r_{i+1} sin(min(dtheta, pi/2)) for
/// rays.
double exit_distance(const PolarPartition& partition, RegionId id, Edge edge);

/// An upper bound on the time any trajectory of a certified exit label takes to leave:
/// by Theorem 2's conditions the exit edge's normal velocity is at least `margin`
/// everywhere in the region (a convex combination of vertex values, each with normal
/// component >= margin along the whole edge), so the time is at most exit_distance /
/// margin. Infinity for C0 or margin <= 0 (or NaN).
double exit_time_bound(const PolarPartition& partition, RegionId id, Label label, double margin);

}  // namespace abstraction
