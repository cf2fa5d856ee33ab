// Exit analysis of one polar region after Karimoddini et al., Theorems 1-2: exact
// equilibria of the bilinear field (the real roots of one quadratic), boundary functions
// and the margin-based exit-time bound. O(1) per region and label.

#include "abstraction/certification/exit_analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "abstraction/partition/multi_affine.h"

namespace abstraction {

namespace {

constexpr double kHalfPi = 1.57079632679489661923;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

Vec2 point_of(const PolarPartition& partition, RegionId id, double lr, double lt) {
  const RegionIndex index = partition.index(id);
  const double r = partition.radius(index.ring) + lr * partition.ring_width();
  const double theta = partition.angle(index.sector) + lt * partition.sector_width();
  return {r * std::cos(theta), r * std::sin(theta)};
}

// The real roots of a t^2 + b t + c in a numerically stable form; empty when the
// polynomial has no real root, and none either when it vanishes identically (the caller
// checks that first).
std::vector<double> quadratic_roots(double a, double b, double c, double tiny) {
  if (std::abs(a) <= tiny) {
    if (std::abs(b) <= tiny) return {};
    return {-c / b};
  }
  const double discriminant = b * b - 4 * a * c;
  if (discriminant < 0) {
    // A double root blurred by rounding is still a root.
    if (discriminant > -tiny * tiny) return {-b / (2 * a)};
    return {};
  }
  const double q = -0.5 * (b + std::copysign(std::sqrt(discriminant), b));
  if (q == 0) return {0.0};
  return {q / a, c / q};
}

}  // namespace

std::vector<Equilibrium> equilibria(const PolarPartition& partition, RegionId id,
                                    const VertexTable& table) {
  // g = A + B lr + C lt + D lr lt = P(lt) + lr Q(lt).
  const Vec2 A = table[0];
  const Vec2 B = table[1] - table[0];
  const Vec2 C = table[2] - table[0];
  const Vec2 D = table[0] - table[1] - table[2] + table[3];
  double scale = 0;
  for (const Vec2& u : table) scale = std::max(scale, u.norm());
  std::vector<Equilibrium> found;
  if (scale == 0) {
    found.push_back({0.5, 0.5, point_of(partition, id, 0.5, 0.5)});
    return found;
  }
  const double tolerance = 1e-9;
  const double tiny = tolerance * scale * scale;
  const double qa = cross(C, D);
  const double qb = cross(A, D) + cross(C, B);
  const double qc = cross(A, B);
  std::vector<double> thetas;
  if (std::abs(qa) <= tiny && std::abs(qb) <= tiny && std::abs(qc) <= tiny) {
    for (int k = 0; k <= 64; ++k) thetas.push_back(k / 64.0);
  } else {
    thetas = quadratic_roots(qa, qb, qc, tiny);
  }
  for (double lt : thetas) {
    if (!(lt >= -tolerance && lt <= 1 + tolerance)) continue;
    lt = std::clamp(lt, 0.0, 1.0);
    const Vec2 P = A + C * lt;
    const Vec2 Q = B + D * lt;
    double lr = 0.5;
    if (Q.squaredNorm() > tiny * tiny) lr = -P.dot(Q) / Q.squaredNorm();
    if (!(lr >= -tolerance && lr <= 1 + tolerance)) continue;
    lr = std::clamp(lr, 0.0, 1.0);
    if ((P + lr * Q).norm() > tolerance * scale) continue;
    found.push_back({lr, lt, point_of(partition, id, lr, lt)});
  }
  return found;
}

std::array<double, 4> boundary_values(const PolarPartition& partition, RegionId id,
                                      const Vec2& x) {
  const RegionIndex index = partition.index(id);
  const double inner = partition.radius(index.ring);
  const double outer = partition.radius(index.ring + 1);
  const double low = partition.angle(index.sector);
  const double high = partition.angle(index.sector + 1);
  const double middle = 0.5 * (low + high);
  const Vec2 centre(std::cos(middle), std::sin(middle));
  const double r = x.norm();
  // The angle from the sector's middle, in (-pi, pi]: continuous across the 2pi seam.
  const double theta = middle + std::atan2(cross(centre, x), centre.dot(x));
  std::array<double, 4> values{};
  for (std::size_t k = 0; k < kEdges.size(); ++k) {
    switch (kEdges[k]) {
      case Edge::r_plus: values[k] = r - outer; break;
      case Edge::r_minus: values[k] = inner - r; break;
      case Edge::theta_plus: values[k] = r * (theta - high); break;
      case Edge::theta_minus: values[k] = r * (low - theta); break;
    }
  }
  return values;
}

double exit_distance(const PolarPartition& partition, RegionId id, Edge edge) {
  if (is_arc(edge)) return partition.ring_width();
  const double outer = partition.radius(partition.index(id).ring + 1);
  return outer * std::sin(std::min(partition.sector_width(), kHalfPi));
}

double exit_time_bound(const PolarPartition& partition, RegionId id, Label label, double margin) {
  const std::optional<Edge> edge = exit_edge(label);
  if (!edge || !(margin > 0)) return std::numeric_limits<double>::infinity();
  return exit_distance(partition, id, *edge) / margin;
}

}  // namespace abstraction
