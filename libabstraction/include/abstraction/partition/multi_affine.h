#pragma once
// Multi-affine interpolation over a polar region (Proposition 1, Corollary 1 of
// Karimoddini et al.): g(x) = sum_m lambda_m(x) g(v_m) with the product weights of
// equation (4). O(1) per evaluation.

#include <array>

#include "abstraction/partition/polar_partition.h"

namespace abstraction {

/// The weights lambda_0..lambda_3 of equation (4) for local coordinates (lambda_r,
/// lambda_theta): lambda_m = lambda_r^Psi_r (1-lambda_r)^(1-Psi_r) lambda_theta^Psi_theta
/// (1-lambda_theta)^(1-Psi_theta), Psi_r = 1 for m = 1, 3 and Psi_theta = 1 for m = 2, 3.
/// On an edge (a coordinate 0 or 1) the weights of the other two vertices vanish, which
/// is Corollary 1.
std::array<double, 4> vertex_weights(double lambda_r, double lambda_theta);

/// sum_m weights[m] * values[m].
Vec2 interpolate(const std::array<double, 4>& weights, const std::array<Vec2, 4>& values);

}  // namespace abstraction
