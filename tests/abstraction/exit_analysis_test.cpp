#include <catch2/catch.hpp>

#include <cmath>

#include "abstraction/certification/certification.h"
#include "abstraction/certification/exit_analysis.h"
#include "abstraction/partition/multi_affine.h"

using namespace abstraction;

namespace {
const PolarPartition kPaper(50, 10, 20);

double field_norm(const VertexTable& table, double lr, double lt) {
  return interpolate(vertex_weights(lr, lt), table).norm();
}
}  // namespace

TEST_CASE("equilibria finds the one zero of a bilinear field", "[exit_analysis]") {
  // g(lr, lt) = (lr - 0.3, lt - 0.6) in Cartesian components.
  const VertexTable table{Vec2(-0.3, -0.6), Vec2(0.7, -0.6), Vec2(-0.3, 0.4), Vec2(0.7, 0.4)};
  const RegionId id = kPaper.id({2, 4});
  const std::vector<Equilibrium> found = equilibria(kPaper, id, table);
  REQUIRE(found.size() == 1);
  CHECK(found[0].lambda_r == Approx(0.3).margin(1e-12));
  CHECK(found[0].lambda_theta == Approx(0.6).margin(1e-12));
  const std::array<double, 2> local = kPaper.local_coordinates(id, found[0].point);
  CHECK(local[0] == Approx(0.3));
  CHECK(local[1] == Approx(0.6));
}

TEST_CASE("equilibria finds a zero with two roots of the quadratic", "[exit_analysis]") {
  // g = (lr lt - 0.12, lr - lt + 0.1): zeros where lt = lr + 0.1 and lr (lr + 0.1) = 0.12,
  // i.e. lr = 0.3 (lt = 0.4) and lr = -0.4 (outside).
  VertexTable table;
  const auto g = [](double lr, double lt) { return Vec2(lr * lt - 0.12, lr - lt + 0.1); };
  table[0] = g(0, 0);
  table[1] = g(1, 0);
  table[2] = g(0, 1);
  table[3] = g(1, 1);
  const std::vector<Equilibrium> found = equilibria(kPaper, kPaper.id({4, 7}), table);
  REQUIRE(found.size() == 1);
  CHECK(found[0].lambda_r == Approx(0.3));
  CHECK(found[0].lambda_theta == Approx(0.4));
  CHECK(field_norm(table, found[0].lambda_r, found[0].lambda_theta) < 1e-9);
}

TEST_CASE("a curve of zeros is represented by points on it", "[exit_analysis]") {
  const VertexTable table{Vec2(1, 0), Vec2(-1, 0), Vec2(1, 0), Vec2(-1, 0)};
  const std::vector<Equilibrium> found = equilibria(kPaper, 0, table);
  REQUIRE(found.size() == 65);
  for (const Equilibrium& e : found) CHECK(e.lambda_r == Approx(0.5));
}

TEST_CASE("the paper's exit labels have no equilibrium, its C0 tables some", "[exit_analysis]") {
  const ControlTables tables(kPaper, 1.3);
  for (RegionId id = 0; id < kPaper.num_regions(); ++id) {
    for (Label label : kLabels) {
      if (label == Label::Cr_minus && kPaper.index(id).ring == 0) continue;
      const std::vector<Equilibrium> found = equilibria(kPaper, id, tables.table(id, label));
      INFO(kPaper.region_name(id) << ' ' << label_name(label));
      // An invariant closed disc holds an equilibrium (Brouwer); an exit region none.
      if (label == Label::C0)
        CHECK_FALSE(found.empty());
      else
        CHECK(found.empty());
    }
  }
}

TEST_CASE("boundary values are negative inside and name the edge crossed", "[exit_analysis]") {
  const RegionId last = kPaper.id({3, 18});  // the sector ending at 2pi
  const double r = kPaper.radius(3) + 0.5 * kPaper.ring_width();
  const double middle = kPaper.angle(18) + 0.5 * kPaper.sector_width();
  const std::array<double, 4> inside =
      boundary_values(kPaper, last, Vec2(r * std::cos(middle), r * std::sin(middle)));
  for (double v : inside) CHECK(v < 0);
  // Just past 2pi: theta = 0.01 unwraps to 2pi + 0.01, beyond E_theta+.
  const std::array<double, 4> across =
      boundary_values(kPaper, last, Vec2(r * std::cos(0.01), r * std::sin(0.01)));
  CHECK(across[2] == Approx(r * 0.01));
  CHECK(across[3] < 0);
  CHECK(across[0] < 0);
}

TEST_CASE("exit-time bounds follow the margin", "[exit_analysis]") {
  const RegionId id = kPaper.id({4, 2});
  CHECK(std::isinf(exit_time_bound(kPaper, id, Label::C0, 1)));
  CHECK(std::isinf(exit_time_bound(kPaper, id, Label::Cr_plus, -0.1)));
  CHECK(exit_time_bound(kPaper, id, Label::Cr_plus, 0.5) == Approx(kPaper.ring_width() / 0.5));
  CHECK(exit_time_bound(kPaper, id, Label::Ctheta_plus, 0.5) ==
        Approx(kPaper.radius(5) * std::sin(kPaper.sector_width()) / 0.5));
}
