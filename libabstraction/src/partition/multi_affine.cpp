// The multi-affine weights of equation (4) (Karimoddini et al., Proposition 1): products
// of lambda_r or 1 - lambda_r with lambda_theta or 1 - lambda_theta, so that on an edge
// the two far vertices get weight zero (Corollary 1). O(1).

#include "abstraction/partition/multi_affine.h"

namespace abstraction {

std::array<double, 4> vertex_weights(double lambda_r, double lambda_theta) {
  double inner = 1 - lambda_r, low = 1 - lambda_theta;
  return {inner * low, lambda_r * low, inner * lambda_theta, lambda_r * lambda_theta};
}

Vec2 interpolate(const std::array<double, 4>& weights, const std::array<Vec2, 4>& values) {
  return weights[0] * values[0] + weights[1] * values[1] + weights[2] * values[2] +
         weights[3] * values[3];
}

}  // namespace abstraction
