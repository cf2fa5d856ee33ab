#include <catch2/catch.hpp>

#include <cmath>

#include "abstraction/partition/vertex_controls.h"
#include "des/support/constants.h"

using namespace abstraction;

namespace {

using des::kPi;

double degrees(double d) { return d * kPi / 180; }

void check_angles(const VertexTable& table, std::array<double, 4> angles_deg, double speed) {
  for (std::size_t m = 0; m < 4; ++m) {
    INFO("vertex " << m);
    CHECK(table[m].x() == Approx(speed * std::cos(degrees(angles_deg[m]))).margin(1e-12));
    CHECK(table[m].y() == Approx(speed * std::sin(degrees(angles_deg[m]))).margin(1e-12));
  }
}

Vec2 rotate(const Vec2& v, double angle) {
  return {std::cos(angle) * v.x() - std::sin(angle) * v.y(),
          std::sin(angle) * v.x() + std::cos(angle) * v.y()};
}

}  // namespace

TEST_CASE("the paper's tables for sectors of 30 degrees, worked by hand") {
  // ntheta = 13: theta_j = 0, theta_{j+1} = 30 degrees, alpha = 0.5 |0 - 30 + 90| = 30.
  PolarPartition p(50, 11, 13);
  const RegionId id = p.id({3, 0});
  check_angles(paper_vertex_table(p, id, Label::C0, 1), {30, 150, 0, 240}, 1);
  check_angles(paper_vertex_table(p, id, Label::Cr_plus, 1), {30, 30, 0, 0}, 1);
  check_angles(paper_vertex_table(p, id, Label::Cr_minus, 1), {150, 150, 240, 240}, 1);
  check_angles(paper_vertex_table(p, id, Label::Ctheta_plus, 1), {30, 150, 60, 180}, 1);
  check_angles(paper_vertex_table(p, id, Label::Ctheta_minus, 2.5), {-30, 210, 0, 240}, 2.5);
  // Sector 4 spans [120, 150] degrees: the same shape turned by 120 degrees.
  check_angles(paper_vertex_table(p, p.id({3, 4}), Label::C0, 1), {150, 270, 120, 360}, 1);
}

TEST_CASE("the paper's tables turn with the sector and scale with the speed") {
  PolarPartition p(50, 10, 20);
  for (Label label : kLabels) {
    VertexTable base = paper_vertex_table(p, p.id({2, 0}), label, 1);
    for (int sector = 0; sector < p.num_sectors(); ++sector) {
      VertexTable turned = paper_vertex_table(p, p.id({2, sector}), label, 3);
      for (std::size_t m = 0; m < 4; ++m) {
        CHECK(turned[m].norm() == Approx(3));
        CHECK((turned[m] - 3 * rotate(base[m], p.angle(sector))).norm() ==
              Approx(0).margin(1e-12));
      }
    }
  }
}

TEST_CASE("control tables hold the paper's table of every region until replaced") {
  PolarPartition p(50, 10, 20);
  ControlTables tables(p, 2);
  REQUIRE(tables.num_regions() == p.num_regions());
  for (RegionId id = 0; id < p.num_regions(); ++id)
    for (Label label : kLabels) {
      VertexTable expected = paper_vertex_table(p, id, label, 2);
      for (std::size_t m = 0; m < 4; ++m) CHECK(tables.table(id, label)[m] == expected[m]);
    }
  VertexTable custom = {Vec2(1, 0), Vec2(0, 1), Vec2(-1, 0), Vec2(0, -1)};
  tables.set_table(p.id({4, 7}), Label::Ctheta_minus, custom);
  CHECK(tables.table(p.id({4, 7}), Label::Ctheta_minus)[1] == Vec2(0, 1));
  // Neighbouring entries in the flat storage are untouched.
  CHECK(tables.table(p.id({4, 7}), Label::Ctheta_plus)[1] ==
        paper_vertex_table(p, p.id({4, 7}), Label::Ctheta_plus, 2)[1]);
  CHECK(tables.table(p.id({4, 8}), Label::C0)[1] ==
        paper_vertex_table(p, p.id({4, 8}), Label::C0, 2)[1]);
}

TEST_CASE("label names round-trip and name their exit edges") {
  CHECK(label_name(Label::C0) == "C0");
  CHECK(label_name(Label::Cr_plus) == "Cr+");
  CHECK(label_name(Label::Cr_minus) == "Cr-");
  CHECK(label_name(Label::Ctheta_plus) == "Ctheta+");
  CHECK(label_name(Label::Ctheta_minus) == "Ctheta-");
  for (Label label : kLabels) CHECK(parse_label(label_name(label)) == label);
  CHECK_FALSE(parse_label("C1").has_value());
  CHECK_FALSE(parse_label("").has_value());
  CHECK_FALSE(parse_label("cr+").has_value());
  CHECK_FALSE(exit_edge(Label::C0).has_value());
  CHECK(exit_edge(Label::Cr_plus) == Edge::r_plus);
  CHECK(exit_edge(Label::Cr_minus) == Edge::r_minus);
  CHECK(exit_edge(Label::Ctheta_plus) == Edge::theta_plus);
  CHECK(exit_edge(Label::Ctheta_minus) == Edge::theta_minus);
}
