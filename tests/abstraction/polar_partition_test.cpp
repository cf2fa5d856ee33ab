#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <random>

#include "abstraction/partition/polar_partition.h"
#include "des/support/constants.h"

using namespace abstraction;

namespace {

using des::kPi;

Vec2 polar(double r, double theta) { return {r * std::cos(theta), r * std::sin(theta)}; }

}  // namespace

TEST_CASE("partition parameters are validated") {
  CHECK_THROWS_AS(PolarPartition(0, 10, 20), std::invalid_argument);
  CHECK_THROWS_AS(PolarPartition(-1, 10, 20), std::invalid_argument);
  CHECK_THROWS_AS(PolarPartition(INFINITY, 10, 20), std::invalid_argument);
  CHECK_THROWS_AS(PolarPartition(NAN, 10, 20), std::invalid_argument);
  CHECK_THROWS_AS(PolarPartition(50, 1, 20), std::invalid_argument);
  CHECK_THROWS_AS(PolarPartition(50, 10, 2), std::invalid_argument);
  CHECK_NOTHROW(PolarPartition(50, 2, 3));
}

TEST_CASE("the paper's partition: rings, sectors, names") {
  PolarPartition p(50, 10, 20);
  CHECK(p.num_rings() == 9);
  CHECK(p.num_sectors() == 19);
  CHECK(p.num_regions() == 171);
  CHECK(p.radius(0) == 0);
  CHECK(p.radius(9) == Approx(50));
  CHECK(p.angle(19) == Approx(2 * kPi));
  CHECK(p.region_name(p.id({0, 0})) == "R_1_1");
  CHECK(p.region_name(p.id({2, 4})) == "R_3_5");
  CHECK(p.region_name(170) == "R_9_19");
  for (RegionId id = 0; id < p.num_regions(); ++id) CHECK(p.id(p.index(id)) == id);
}

TEST_CASE("edges, their vertices and names") {
  CHECK(edge_vertices(Edge::r_plus) == std::array<int, 2>{1, 3});
  CHECK(edge_vertices(Edge::r_minus) == std::array<int, 2>{0, 2});
  CHECK(edge_vertices(Edge::theta_plus) == std::array<int, 2>{2, 3});
  CHECK(edge_vertices(Edge::theta_minus) == std::array<int, 2>{0, 1});
  // Each vertex lies on exactly the two edges vertex_edges names.
  for (int m = 0; m < 4; ++m) {
    int on = 0;
    for (Edge e : kEdges) {
      std::array<int, 2> ends = edge_vertices(e);
      bool incident = ends[0] == m || ends[1] == m;
      std::array<Edge, 2> named = vertex_edges(m);
      CHECK(incident == (named[0] == e || named[1] == e));
      on += incident;
    }
    CHECK(on == 2);
  }
  CHECK_THROWS_AS(vertex_edges(4), std::invalid_argument);
  CHECK(std::string(edge_name(Edge::r_plus)) == "E_r+");
  CHECK(std::string(edge_name(Edge::r_minus)) == "E_r-");
  CHECK(std::string(edge_name(Edge::theta_plus)) == "E_theta+");
  CHECK(std::string(edge_name(Edge::theta_minus)) == "E_theta-");
  CHECK(is_arc(Edge::r_plus));
  CHECK(is_arc(Edge::r_minus));
  CHECK_FALSE(is_arc(Edge::theta_plus));
  CHECK_FALSE(is_arc(Edge::theta_minus));
}

TEST_CASE("vertices of a region, worked by hand") {
  // Rm = 50, nr = 11: rings of 5 m; ntheta = 13: sectors of 30 degrees. R_3_5 spans
  // r in [10, 15] and theta in [120, 150] degrees.
  PolarPartition p(50, 11, 13);
  std::array<Vec2, 4> v = p.vertices(p.id({2, 4}));
  const double h = std::sqrt(3.0) / 2;
  CHECK(v[0].x() == Approx(-5));
  CHECK(v[0].y() == Approx(10 * h));
  CHECK(v[1].x() == Approx(-7.5));
  CHECK(v[1].y() == Approx(15 * h));
  CHECK(v[2].x() == Approx(-10 * h));
  CHECK(v[2].y() == Approx(5));
  CHECK(v[3].x() == Approx(-15 * h));
  CHECK(v[3].y() == Approx(7.5));
  // In ring 1 the inner vertices are both the origin.
  std::array<Vec2, 4> inner = p.vertices(p.id({0, 7}));
  CHECK(inner[0].norm() == 0);
  CHECK(inner[2].norm() == 0);
  CHECK(inner[1].norm() == Approx(5));
  CHECK(inner[3].norm() == Approx(5));
}

TEST_CASE("outer normals: hand values, unit length, perpendicular, pointing out") {
  PolarPartition p(50, 11, 13);
  const RegionId id = p.id({2, 4});
  const double h = std::sqrt(3.0) / 2;
  // E_theta+ at 150 degrees points to 240 degrees, E_theta- at 120 degrees to 30.
  Vec2 plus = p.outer_normal(id, Edge::theta_plus, 0);
  CHECK(plus.x() == Approx(-0.5));
  CHECK(plus.y() == Approx(-h));
  Vec2 minus = p.outer_normal(id, Edge::theta_minus, 0);
  CHECK(minus.x() == Approx(h));
  CHECK(minus.y() == Approx(0.5));
  Vec2 outer = p.outer_normal(id, Edge::r_plus, kPi * 0.75);
  CHECK(outer.x() == Approx(-std::sqrt(0.5)));
  CHECK(outer.y() == Approx(std::sqrt(0.5)));
  CHECK((p.outer_normal(id, Edge::r_minus, kPi * 0.75) + outer).norm() == Approx(0).margin(1e-15));

  // Geometric evidence for every edge of every region: a small step along the normal
  // from the middle of the edge leaves the region, a step against it stays inside.
  for (RegionId r = 0; r < p.num_regions(); ++r) {
    RegionIndex at = p.index(r);
    double mid_r = (p.radius(at.ring) + p.radius(at.ring + 1)) / 2;
    double mid_theta = (p.angle(at.sector) + p.angle(at.sector + 1)) / 2;
    for (Edge e : kEdges) {
      if (e == Edge::r_minus && at.ring == 0) continue;
      // The middle of the edge and the edge's direction there.
      Vec2 middle = polar(mid_r, p.angle(e == Edge::theta_plus ? at.sector + 1 : at.sector));
      Vec2 tangent = polar(1, p.angle(e == Edge::theta_plus ? at.sector + 1 : at.sector));
      if (is_arc(e)) {
        middle = polar(p.radius(e == Edge::r_plus ? at.ring + 1 : at.ring), mid_theta);
        tangent = polar(1, mid_theta + kPi / 2);
      }
      Vec2 n = p.outer_normal(r, e, mid_theta);
      CHECK(n.norm() == Approx(1));
      CHECK(n.dot(tangent) == Approx(0).margin(1e-12));
      CHECK(p.locate(middle - 1e-6 * n) == r);
      CHECK(p.locate(middle + 1e-6 * n) != r);
    }
  }
}

TEST_CASE("locate agrees with the definition at random points") {
  PolarPartition p(50, 10, 20);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coordinate(-50, 50);
  for (int trial = 0; trial < 20000; ++trial) {
    Vec2 x(coordinate(rng), coordinate(rng));
    double r = x.norm();
    double theta = std::atan2(x.y(), x.x());
    if (theta < 0) theta += 2 * kPi;
    if (r > 50) {
      CHECK_FALSE(p.locate(x).has_value());
      continue;
    }
    // Linear search over the boundaries, the definition itself.
    int ring = 0, sector = 0;
    while (ring + 1 < p.num_rings() && p.radius(ring + 1) <= r) ++ring;
    while (sector + 1 < p.num_sectors() && p.angle(sector + 1) <= theta) ++sector;
    REQUIRE(p.locate(x).has_value());
    CHECK(*p.locate(x) == p.id({ring, sector}));
    // The polar forms give the same answers from a point converted once.
    const PolarPoint q = to_polar(x);
    CHECK(p.locate_polar(q) == p.locate(x));
    CHECK(p.local_coordinates_polar(*p.locate(x), q) == p.local_coordinates(*p.locate(x), x));
  }
  CHECK_THROWS_AS(p.locate_polar({1, -0.1}), std::invalid_argument);
  CHECK_THROWS_AS(p.locate_polar({1, 2 * kPi}), std::invalid_argument);
  CHECK_THROWS_AS(p.locate_polar({-1, 0}), std::invalid_argument);
  CHECK_FALSE(p.locate_polar({51, 0}).has_value());
}

TEST_CASE("surely_in implies locate's region, and holds but near an edge") {
  for (const PolarPartition& p : {PolarPartition(50, 10, 20), PolarPartition(3, 4, 3)}) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> coordinate(-1.1 * p.horizon(), 1.1 * p.horizon());
    int near_edges = 0;
    for (int trial = 0; trial < 50000; ++trial) {
      const Vec2 x(coordinate(rng), coordinate(rng));
      const std::optional<RegionId> owner = p.locate(x);
      for (RegionId id = 0; id < p.num_regions(); ++id) {
        if (!p.surely_in(id, x)) continue;
        REQUIRE(owner == id);
      }
      if (!owner) continue;
      // Farther than 1e-9 of the ring width from every edge, surely_in agrees.
      const std::array<double, 2> local = p.local_coordinates(*owner, x);
      const double r = x.norm();
      const double from_edge = std::min({local[0], 1 - local[0], local[1] * r * p.sector_width() / p.ring_width(),
                                         (1 - local[1]) * r * p.sector_width() / p.ring_width()});
      if (from_edge > 1e-9) CHECK(p.surely_in(*owner, x));
      else ++near_edges;
    }
    CHECK(near_edges < 10);
    // On the edges themselves, the origin included, only locate decides.
    CHECK_FALSE(p.surely_in(0, Vec2::Zero()));
    CHECK_FALSE(p.surely_in(p.id({1, 0}), polar(p.radius(1), 0.5 * p.sector_width())));
    CHECK_FALSE(p.surely_in(p.id({0, 0}), polar(0.5 * p.ring_width(), p.sector_width())));
    CHECK_FALSE(p.surely_in(p.id({0, 0}), polar(0.5 * p.ring_width(), 0)));
  }
}

TEST_CASE("locate at boundaries, corners, the seam, the origin and the horizon") {
  PolarPartition p(50, 11, 13);  // rings of 5 m, sectors of 30 degrees
  // On ring boundaries the outer region owns the point; on rays the sector that starts there.
  CHECK(p.locate({10, 0}) == p.id({2, 0}));
  CHECK(p.locate({0, 10}) == p.id({2, 3}));
  CHECK(p.locate({-10, 0}) == p.id({2, 6}));
  CHECK(p.locate({0, -5}) == p.id({1, 9}));
  CHECK(p.locate(polar(10, kPi / 6)) == p.id({2, 1}));
  CHECK(p.locate(polar(12, 2 * kPi / 3)) == p.id({2, 4}));
  CHECK(p.locate(polar(15, 5 * kPi / 6)) == p.id({3, 5}));  // a corner
  CHECK(p.locate(polar(12, 2 * kPi / 3 - 1e-9)) == p.id({2, 3}));
  // The seam: just below theta = 0 is the last sector, a negative zero-ish angle that
  // rounds to 2pi is sector 0.
  CHECK(p.locate({10, -1e-9}) == p.id({2, 11}));
  CHECK(p.locate({10, -1e-300}) == p.id({2, 0}));
  CHECK(p.locate({10, -0.0}) == p.id({2, 0}));
  // The origin, whatever the signs of its zeros.
  CHECK(p.locate({0, 0}) == 0u);
  CHECK(p.locate({-0.0, -0.0}) == 0u);
  CHECK(p.locate({-0.0, 0}) == 0u);
  CHECK(p.locate({1e-300, -1e-300}) == p.id({0, 10}));
  // The horizon circle belongs to the outer ring; beyond it is nothing.
  CHECK(p.locate({50, 0}) == p.id({9, 0}));
  CHECK(p.locate({-30, -40}) == p.id({9, 7}));
  CHECK(p.locate({0, 50}) == p.id({9, 3}));
  CHECK_FALSE(p.locate({50 * (1 + 1e-12), 0}).has_value());
  CHECK_FALSE(p.locate({-30, -40.000001}).has_value());
  CHECK_FALSE(p.locate({NAN, 0}).has_value());
  CHECK_FALSE(p.locate({INFINITY, 0}).has_value());
}

TEST_CASE("neighbours wrap around 2pi and stop at the horizon and at the origin") {
  PolarPartition p(50, 10, 20);
  CHECK(p.neighbour(p.id({3, 0}), Edge::theta_minus) == p.id({3, 18}));
  CHECK(p.neighbour(p.id({3, 18}), Edge::theta_plus) == p.id({3, 0}));
  CHECK(p.neighbour(p.id({3, 5}), Edge::theta_plus) == p.id({3, 6}));
  CHECK(p.neighbour(p.id({3, 5}), Edge::theta_minus) == p.id({3, 4}));
  CHECK(p.neighbour(p.id({3, 5}), Edge::r_plus) == p.id({4, 5}));
  CHECK(p.neighbour(p.id({3, 5}), Edge::r_minus) == p.id({2, 5}));
  CHECK_FALSE(p.neighbour(p.id({8, 5}), Edge::r_plus).has_value());
  CHECK_FALSE(p.neighbour(p.id({0, 5}), Edge::r_minus).has_value());
  CHECK(p.neighbour(p.id({0, 5}), Edge::r_plus) == p.id({1, 5}));
  CHECK(p.neighbour(p.id({0, 0}), Edge::theta_minus) == p.id({0, 18}));

  // Crossing an edge and coming back is the identity.
  auto opposite = [](Edge e) {
    switch (e) {
      case Edge::r_plus: return Edge::r_minus;
      case Edge::r_minus: return Edge::r_plus;
      case Edge::theta_plus: return Edge::theta_minus;
      case Edge::theta_minus: return Edge::theta_plus;
    }
    return e;
  };
  for (RegionId id = 0; id < p.num_regions(); ++id)
    for (Edge e : kEdges)
      if (std::optional<RegionId> next = p.neighbour(id, e))
        CHECK(p.neighbour(*next, opposite(e)) == id);

  // With two sectors both angular neighbours are the other sector.
  PolarPartition halves(10, 3, 3);
  CHECK(halves.neighbour(halves.id({1, 0}), Edge::theta_plus) == halves.id({1, 1}));
  CHECK(halves.neighbour(halves.id({1, 0}), Edge::theta_minus) == halves.id({1, 1}));
}

TEST_CASE("local coordinates at vertices, outside the region and across the seam") {
  PolarPartition p(50, 11, 13);
  const double dtheta = kPi / 6;
  for (RegionId id = 0; id < p.num_regions(); ++id) {
    if (p.index(id).ring == 0) continue;
    std::array<Vec2, 4> v = p.vertices(id);
    const std::array<std::array<double, 2>, 4> expected = {
        {{{0, 0}}, {{1, 0}}, {{0, 1}}, {{1, 1}}}};
    for (std::size_t m = 0; m < 4; ++m) {
      std::array<double, 2> l = p.local_coordinates(id, v[m]);
      CHECK(l[0] == Approx(expected[m][0]).margin(1e-12));
      CHECK(l[1] == Approx(expected[m][1]).margin(1e-12));
    }
  }
  // The middle of R_3_5 and a point half a ring beyond its outer arc.
  std::array<double, 2> middle = p.local_coordinates(p.id({2, 4}), polar(12.5, 3 * kPi / 4));
  CHECK(middle[0] == Approx(0.5));
  CHECK(middle[1] == Approx(0.5));
  CHECK(p.local_coordinates(p.id({2, 4}), polar(17.5, 3 * kPi / 4))[0] == Approx(1.5));
  CHECK(p.local_coordinates(p.id({2, 4}), polar(12.5, 3 * kPi / 4 + dtheta))[1] == Approx(1.5));

  // The last sector sees theta just above 0 as just above 1, and theta = 0 as 1.
  const RegionId last = p.id({2, 11});
  CHECK(p.local_coordinates(last, polar(12, 1e-9))[1] == Approx(1 + 1e-9 / dtheta).epsilon(1e-13));
  CHECK(p.local_coordinates(last, {12, 0})[1] == Approx(1));
  CHECK(p.local_coordinates(last, polar(12, -1e-9))[1] == Approx(1 - 1e-9 / dtheta).epsilon(1e-13));
  // Sector 0 sees theta just below 2pi as just below 0.
  const RegionId first = p.id({2, 0});
  double below = p.local_coordinates(first, polar(12, -1e-9))[1];
  CHECK(below < 0);
  CHECK(below == Approx(-1e-9 / dtheta).margin(1e-15));
  CHECK(p.local_coordinates(first, {12, 0})[1] == 0);
}
