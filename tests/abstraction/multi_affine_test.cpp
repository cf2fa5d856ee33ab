#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "abstraction/partition/multi_affine.h"

using namespace abstraction;

namespace {

std::array<Vec2, 4> random_values(std::mt19937& rng) {
  std::uniform_real_distribution<double> value(-3, 3);
  std::array<Vec2, 4> values;
  for (Vec2& v : values) v = Vec2(value(rng), value(rng));
  return values;
}

Vec2 field(double lr, double lt, const std::array<Vec2, 4>& values) {
  return interpolate(vertex_weights(lr, lt), values);
}

}  // namespace

TEST_CASE("Proposition 1: weights are non-negative and sum to one") {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 10000; ++trial) {
    std::array<double, 4> w = vertex_weights(unit(rng), unit(rng));
    for (double x : w) CHECK(x >= 0);
    CHECK(w[0] + w[1] + w[2] + w[3] == Approx(1));
  }
  // Outside the region the weights extrapolate: some turn negative, the sum stays one.
  std::array<double, 4> out = vertex_weights(1.5, -0.25);
  CHECK(out[0] + out[1] + out[2] + out[3] == Approx(1));
  CHECK(out[0] < 0);
}

TEST_CASE("Proposition 1: vertex values are reproduced at the vertices") {
  std::mt19937 rng(2);
  std::array<Vec2, 4> values = random_values(rng);
  const std::array<std::array<double, 2>, 4> corners = {{{{0, 0}}, {{1, 0}}, {{0, 1}}, {{1, 1}}}};
  for (std::size_t m = 0; m < 4; ++m) {
    std::array<double, 4> w = vertex_weights(corners[m][0], corners[m][1]);
    for (std::size_t k = 0; k < 4; ++k) CHECK(w[k] == (k == m ? 1.0 : 0.0));
    CHECK(field(corners[m][0], corners[m][1], values) == values[m]);
  }
}

TEST_CASE("Corollary 1: on an edge only the edge's two vertices carry weight") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 200; ++trial) {
    double s = unit(rng);
    for (Edge e : kEdges) {
      // s is the coordinate that varies along the edge, the other one is fixed at 0 or 1.
      double fixed = e == Edge::r_plus || e == Edge::theta_plus ? 1 : 0;
      std::array<double, 4> w = is_arc(e) ? vertex_weights(fixed, s) : vertex_weights(s, fixed);
      std::array<int, 2> ends = edge_vertices(e);
      for (int m = 0; m < 4; ++m)
        if (m != ends[0] && m != ends[1]) CHECK(w[static_cast<std::size_t>(m)] == 0);
      // The first end is the one at coordinate 0 along the edge.
      CHECK(w[static_cast<std::size_t>(ends[0])] == Approx(1 - s));
      CHECK(w[static_cast<std::size_t>(ends[1])] == Approx(s));
    }
  }
}

TEST_CASE("the interpolant is affine in each local coordinate") {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 1000; ++trial) {
    std::array<Vec2, 4> values = random_values(rng);
    double a = unit(rng), l1 = unit(rng), l2 = unit(rng), other = unit(rng);
    Vec2 mixed_r = field(a * l1 + (1 - a) * l2, other, values);
    Vec2 affine_r = a * field(l1, other, values) + (1 - a) * field(l2, other, values);
    CHECK((mixed_r - affine_r).norm() == Approx(0).margin(1e-12));
    Vec2 mixed_t = field(other, a * l1 + (1 - a) * l2, values);
    Vec2 affine_t = a * field(other, l1, values) + (1 - a) * field(other, l2, values);
    CHECK((mixed_t - affine_t).norm() == Approx(0).margin(1e-12));
  }
}

TEST_CASE("interpolating the vertices' polar coordinates recovers a point's") {
  // r and theta are affine in (lambda_r, lambda_theta), so the multi-affine interpolant
  // of the vertices' (r, theta) is the point's own (r, theta).
  PolarPartition p(50, 10, 20);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 2000; ++trial) {
    RegionId id = static_cast<RegionId>(rng() % p.num_regions());
    RegionIndex at = p.index(id);
    double r_lo = p.radius(at.ring), r_hi = p.radius(at.ring + 1);
    double t_lo = p.angle(at.sector), t_hi = p.angle(at.sector + 1);
    double r = r_lo + (r_hi - r_lo) * (0.01 + 0.98 * unit(rng));
    double theta = t_lo + (t_hi - t_lo) * (0.01 + 0.98 * unit(rng));
    std::array<double, 2> l = p.local_coordinates(id, {r * std::cos(theta), r * std::sin(theta)});
    std::array<Vec2, 4> corners = {Vec2(r_lo, t_lo), Vec2(r_hi, t_lo), Vec2(r_lo, t_hi),
                                   Vec2(r_hi, t_hi)};
    Vec2 back = interpolate(vertex_weights(l[0], l[1]), corners);
    CHECK(back.x() == Approx(r).epsilon(1e-12));
    CHECK(back.y() == Approx(theta).epsilon(1e-12));
  }
}
