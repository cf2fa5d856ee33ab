#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

#include "abstraction/control/actuator.h"
#include "abstraction/partition/vertex_controls.h"
#include "des/support/constants.h"

using namespace abstraction;

namespace {

using des::kPi;

Vec2 polar(double r, double theta) { return {r * std::cos(theta), r * std::sin(theta)}; }

// The paper's partition and tables at 1.5 m/s.
struct Paper {
  PolarPartition partition{50, 10, 20};
  ControlTables tables{partition, 1.5};
  RegionId id(int ring, int sector) const { return partition.id({ring, sector}); }
  double dtheta() const { return partition.sector_width(); }
};

// The largest change of control(x, .) between neighbouring instants of [from, to].
double largest_step(const Actuator& actuator, const Vec2& x, double from, double to, double dt) {
  double largest = 0;
  Vec2 previous = actuator.control(x, from);
  for (double t = from + dt; t <= to; t += dt) {
    const Vec2 now = actuator.control(x, t);
    largest = std::max(largest, (now - previous).norm());
    previous = now;
  }
  return largest;
}

}  // namespace

TEST_CASE("the control takes the table's values at the vertices and their mean in the middle") {
  const Paper p;
  Actuator actuator(p.partition, p.tables);
  const RegionId id = p.id(2, 4);
  actuator.start(id, Label::Cr_minus, 0);
  const VertexTable& table = p.tables.table(id, Label::Cr_minus);
  const std::array<Vec2, 4> vertices = p.partition.vertices(id);
  for (std::size_t m = 0; m < 4; ++m)
    CHECK((actuator.control(vertices[m], 1) - table[m]).norm() < 1e-12);
  const double middle_r = (p.partition.radius(2) + p.partition.radius(3)) / 2;
  const Vec2 middle = polar(middle_r, p.partition.angle(4) + p.dtheta() / 2);
  CHECK((actuator.control(middle, 1) - (table[0] + table[1] + table[2] + table[3]) / 4).norm() <
        1e-12);
}

TEST_CASE("outside its region the control is that of the nearest edge point") {
  const Paper p;
  Actuator actuator(p.partition, p.tables);
  actuator.start(p.id(2, 4), Label::Cr_plus, 0);
  const double theta = p.partition.angle(4) + 0.3 * p.dtheta();
  const Vec2 on_edge = actuator.control(polar(p.partition.radius(3), theta), 0);
  CHECK((actuator.control(polar(p.partition.radius(3) + 2, theta), 0) - on_edge).norm() < 1e-12);
  const Vec2 on_ray = actuator.control(polar(15, p.partition.angle(5)), 0);
  CHECK((actuator.control(polar(15, p.partition.angle(5) + 0.1), 0) - on_ray).norm() < 1e-12);
}

TEST_CASE("the first label applies at once") {
  const Paper p;
  Actuator actuator(p.partition, p.tables);
  actuator.start(p.id(3, 7), Label::Ctheta_plus, 0);
  CHECK_FALSE(actuator.rotating(0));
  CHECK(actuator.vertex_values(0) == p.tables.table(p.id(3, 7), Label::Ctheta_plus));
  CHECK(actuator.label() == Label::Ctheta_plus);
  CHECK(actuator.region() == p.id(3, 7));
}

TEST_CASE("with smoothing the control is continuous across a switch; without it, it jumps") {
  // Cr- carries the follower from R_3_5 into R_2_5, where Ctheta+ takes over (the paper's
  // Fig. 4): u(v3) of the new region differs from u(v2) of the old one by 2 alpha.
  const Paper p;
  const Vec2 x = polar(p.partition.radius(2), p.partition.angle(4) + 0.3 * p.dtheta());
  const double t = 3;
  for (bool smoothing : {true, false}) {
    Actuator actuator(p.partition, p.tables, {0.5, smoothing});
    actuator.start(p.id(2, 4), Label::Cr_minus, 0);
    const Vec2 before = actuator.control(x, t);
    actuator.switch_to(p.id(1, 4), Label::Ctheta_plus, t);
    const Vec2 after = actuator.control(x, t);
    if (smoothing) {
      CHECK((after - before).norm() < 1e-9);
      CHECK(actuator.rotating(t));
      // Continuous in time too: the vertex values turn at most pi per transition time.
      const Vec2 inside = polar(4, p.partition.angle(4) + 0.5 * p.dtheta());
      CHECK(largest_step(actuator, inside, t, t + 1, 1e-4) < 1.5 * 2 * kPi * 1e-4 * 1.01);
    } else {
      CHECK((after - before).norm() > 0.5);
      CHECK_FALSE(actuator.rotating(t));
      CHECK(actuator.vertex_values(t) == p.tables.table(p.id(1, 4), Label::Ctheta_plus));
    }
  }
}

TEST_CASE("a rotation takes the shorter arc and ends exactly at the new values") {
  const PolarPartition partition(50, 10, 20);
  ControlTables tables(partition, 1.0);
  const RegionId old_region = partition.id({2, 4}), new_region = partition.id({1, 4});
  // Leaving through E_r- of the old region: old v0 -> new v1, old v2 -> new v3.
  VertexTable old_values = tables.table(old_region, Label::Cr_minus);
  old_values[0] = Vec2::Zero();
  old_values[2] = polar(1, 170 * kPi / 180);
  tables.set_table(old_region, Label::Cr_minus, old_values);
  VertexTable new_values = tables.table(new_region, Label::C0);
  new_values[1] = Vec2(0, 2);
  new_values[3] = polar(2, -170 * kPi / 180);
  tables.set_table(new_region, Label::C0, new_values);

  Actuator actuator(partition, tables, {0.5, true});
  actuator.start(old_region, Label::Cr_minus, 0);
  actuator.switch_to(new_region, Label::C0, 10);
  const VertexTable at_start = actuator.vertex_values(10);
  CHECK((at_start[3] - old_values[2]).norm() < 1e-12);
  CHECK((at_start[1] - old_values[0]).norm() < 1e-12);
  // Through 180 degrees, not through 0: a quarter of the way is 175 degrees, halfway 180.
  CHECK((actuator.vertex_values(10.125)[3] - polar(1.25, 175 * kPi / 180)).norm() < 1e-12);
  CHECK((actuator.vertex_values(10.25)[3] - Vec2(-1.5, 0)).norm() < 1e-12);
  // From a zero value the rotation only grows along the new direction.
  CHECK((actuator.vertex_values(10.25)[1] - Vec2(0, 1)).norm() < 1e-12);
  // The vertices off the crossed edge switch at once.
  CHECK(at_start[0] == new_values[0]);
  CHECK(at_start[2] == new_values[2]);
  CHECK(actuator.rotating(10.4999));
  CHECK_FALSE(actuator.rotating(10.5));
  CHECK(actuator.vertex_values(10.5) == new_values);
  CHECK(actuator.vertex_values(12) == new_values);
}

TEST_CASE("a switch during a rotation starts from the partially rotated values") {
  const Paper p;
  Actuator actuator(p.partition, p.tables, {0.5, true});
  actuator.start(p.id(2, 4), Label::Cr_minus, 0);
  actuator.switch_to(p.id(1, 4), Label::Ctheta_plus, 1);
  // 0.2 s later, still rotating, Ctheta+ carries it across E_theta+ into R_2_6.
  const double t = 1.2;
  REQUIRE(actuator.rotating(t));
  const Vec2 x = polar(8, p.partition.angle(5));
  const VertexTable old_values = actuator.vertex_values(t);
  const Vec2 before = actuator.control(x, t);
  actuator.switch_to(p.id(1, 5), Label::C0, t);
  CHECK((actuator.control(x, t) - before).norm() < 1e-9);
  const VertexTable new_start = actuator.vertex_values(t);
  // E_theta+ (v2, v3) of the old region is E_theta- (v0, v1) of the new one.
  CHECK((new_start[0] - old_values[2]).norm() < 1e-12);
  CHECK((new_start[1] - old_values[3]).norm() < 1e-12);
  const VertexTable& target = p.tables.table(p.id(1, 5), Label::C0);
  CHECK(new_start[2] == target[2]);
  CHECK(new_start[3] == target[3]);
  CHECK(actuator.vertex_values(t + 0.5) == target);
  const Vec2 inside = polar(8, p.partition.angle(5) + 0.5 * p.dtheta());
  CHECK(largest_step(actuator, inside, t, t + 1, 1e-4) < 1.5 * 2 * kPi * 1e-4 * 1.01);
}

TEST_CASE("switching across the 2pi seam rotates the shared ray's vertices") {
  const Paper p;
  Actuator actuator(p.partition, p.tables, {0.5, true});
  const RegionId last = p.id(3, 18), first = p.id(3, 0);
  actuator.start(last, Label::Ctheta_plus, 0);
  const Vec2 x(p.partition.radius(3) + 1, 0);
  const VertexTable old_values = actuator.vertex_values(2);
  const Vec2 before = actuator.control(x, 2);
  actuator.switch_to(first, Label::Cr_minus, 2);
  CHECK((actuator.control(x, 2) - before).norm() < 1e-9);
  const VertexTable new_start = actuator.vertex_values(2);
  CHECK((new_start[0] - old_values[2]).norm() < 1e-12);
  CHECK((new_start[1] - old_values[3]).norm() < 1e-12);
  CHECK(actuator.vertex_values(2.5) == p.tables.table(first, Label::Cr_minus));
}

TEST_CASE("actuator options and tables are checked") {
  const Paper p;
  CHECK_THROWS_AS(Actuator(p.partition, p.tables, {-1, true}), std::invalid_argument);
  CHECK_THROWS_AS(Actuator(p.partition, p.tables, {NAN, true}), std::invalid_argument);
  const PolarPartition other(50, 5, 20);
  CHECK_THROWS_AS(Actuator(other, p.tables), std::invalid_argument);
}
