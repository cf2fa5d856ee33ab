#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "abstraction/certification/certification.h"
#include "des/support/constants.h"

using namespace abstraction;

namespace {

using des::kPi;

Vec2 unit(double angle) { return {std::cos(angle), std::sin(angle)}; }

}  // namespace

TEST_CASE("the paper's tables, nr = 10 and ntheta = 20: every label certified") {
  PolarPartition p(50, 10, 20);
  ControlTables tables(p, 1.5);
  Certification c = certify(p, tables, VelocityBound::disc(1.5));
  REQUIRE(c.num_regions() == p.num_regions());
  for (RegionId id = 0; id < p.num_regions(); ++id)
    for (Label label : kLabels) {
      INFO(p.region_name(id) << " " << label_name(label));
      const LabelCertificate& cert = c.at(id, label);
      if (label == Label::Cr_minus && p.index(id).ring == 0) {
        CHECK_FALSE(cert.available);
        CHECK(std::isnan(cert.margin));
        CHECK(cert.failure == "Cr- in ring 1: its exit edge E_r- is the origin");
      } else {
        CHECK(cert.available);
        CHECK(cert.margin > 0.1);
        CHECK(cert.failure.empty());
      }
    }
}

TEST_CASE("a margin worked by hand: Ctheta+ with ntheta = 20") {
  // Relative to theta_j, Ctheta+ puts u(v0) at alpha, u(v1) at pi - alpha, u(v2) at
  // dtheta + alpha and u(v3) at dtheta + pi - alpha, with dtheta = 2pi/19 and
  // alpha = pi/4 - dtheta/2 (35.53 degrees). Slacks, in units of the speed s:
  //   exit edge E_theta+, normal at dtheta + pi/2, n.u = sin(angle - dtheta):
  //     v0 sin(alpha - dtheta) = 0.2853, v1 sin(alpha + dtheta) = 0.8138,
  //     v2 sin(alpha) = 0.5811, v3 sin(alpha) = 0.5811;
  //   E_r+ (v1, v3), max over phi in [0, dtheta] of cos(angle - phi) must be < 0:
  //     v1 -cos(pi - alpha - dtheta) = cos(alpha + dtheta) = 0.5811, v3 cos(alpha) = 0.8138;
  //   E_r- (v0, v2), max of -cos(angle - phi): v0 cos(alpha) = 0.8138,
  //     v2 cos(alpha + dtheta) = 0.5811;
  //   E_theta- (v0, v1), normal at -pi/2, n.u = -sin(angle): v0 and v1 sin(alpha) = 0.5811.
  // The margin is s sin(alpha - dtheta), the slack of u(v0) against the exit edge.
  PolarPartition p(50, 10, 20);
  const double dtheta = 2 * kPi / 19;
  const double alpha = kPi / 4 - dtheta / 2;
  const double speed = 2;
  for (RegionId id : {p.id({2, 1}), p.id({0, 18}), p.id({8, 9})}) {
    LabelCertificate cert = certify_label(p, id, Label::Ctheta_plus,
                                          paper_vertex_table(p, id, Label::Ctheta_plus, speed),
                                          VelocityBound::disc(speed));
    CHECK(cert.available);
    CHECK(cert.margin == Approx(speed * std::sin(alpha - dtheta)));
    CHECK(cert.margin == Approx(0.5706724485));
  }
}

TEST_CASE("ntheta = 4: Ctheta+ and Ctheta- fail, naming vertex, edge and value") {
  // Sectors of 120 degrees give alpha = 15 degrees. Ctheta+ at v0 points at theta_j + 15
  // degrees, against E_theta+ (normal at theta_j + 210): cos(195) = sin(alpha - dtheta)
  // = -0.965926, the worst condition. Ctheta- mirrors it at v2 against E_theta-:
  // theta_{j+1} - 15 against the normal at theta_j - 90 gives cos(195) again.
  PolarPartition p(50, 10, 4);
  ControlTables tables(p, 1);
  Certification c = certify(p, tables, VelocityBound::disc(1));
  for (RegionId id = 0; id < p.num_regions(); ++id) {
    INFO(p.region_name(id));
    const LabelCertificate& plus = c.at(id, Label::Ctheta_plus);
    CHECK_FALSE(plus.available);
    CHECK(plus.margin == Approx(-0.9659258263));
    CHECK(plus.failure == "u(v0) against E_theta+: min n.u = -0.965926 m/s, must be > 0");
    const LabelCertificate& minus = c.at(id, Label::Ctheta_minus);
    CHECK_FALSE(minus.available);
    CHECK(minus.margin == Approx(-0.9659258263));
    CHECK(minus.failure == "u(v2) against E_theta-: min n.u = -0.965926 m/s, must be > 0");
    // C0 fails too: u(v1) at theta_j + 165 degrees against the outer arc reaches
    // cos(165 - 120) = cos(45) at phi = theta_{j+1}.
    const LabelCertificate& keep = c.at(id, Label::C0);
    CHECK_FALSE(keep.available);
    CHECK(keep.failure == "u(v1) against E_r+: max n.u = 0.707107 m/s, must be < 0");
  }
}

TEST_CASE("the Ctheta margin s sin(45 - 1.5 dtheta degrees) holds for other sector widths") {
  // ntheta = 14 gives sectors of 360/13 degrees, just under the 30 at which it vanishes.
  PolarPartition p(50, 10, 14);
  const double dtheta = 2 * kPi / 13;
  Certification c = certify(p, ControlTables(p, 1), VelocityBound::disc(1));
  for (RegionId id = 0; id < p.num_regions(); ++id) {
    CHECK(c.available(id, Label::Ctheta_plus));
    CHECK(c.at(id, Label::Ctheta_plus).margin == Approx(std::sin(kPi / 4 - 1.5 * dtheta)));
    CHECK(c.at(id, Label::Ctheta_minus).margin == Approx(std::sin(kPi / 4 - 1.5 * dtheta)));
  }
}

TEST_CASE("a flipped or rotated vertex value in an explicit table fails") {
  PolarPartition p(50, 10, 20);
  const RegionId id = p.id({3, 6});
  const VelocityBound bound = VelocityBound::disc(1);
  const double dtheta = 2 * kPi / 19;
  const double alpha = kPi / 4 - dtheta / 2;
  VertexTable table = paper_vertex_table(p, id, Label::C0, 1);
  REQUIRE(certify_label(p, id, Label::C0, table, bound).available);

  // u(v1) flipped points at theta_j - alpha: against E_r+ its largest n.u is at phi =
  // theta_j, cos(alpha) = 0.813849.
  VertexTable flipped = table;
  flipped[1] = -flipped[1];
  LabelCertificate f = certify_label(p, id, Label::C0, flipped, bound);
  CHECK_FALSE(f.available);
  CHECK(f.margin == Approx(-std::cos(alpha)));
  CHECK(f.failure == "u(v1) against E_r+: max n.u = 0.813849 m/s, must be < 0");

  // u(v3) turned by a quarter turn clockwise points at theta_{j+1} + pi/2 + alpha, out
  // through E_theta+ whose normal is at theta_{j+1} + pi/2: n.u = cos(alpha).
  VertexTable rotated = table;
  rotated[3] = Vec2(rotated[3].y(), -rotated[3].x());
  LabelCertificate r = certify_label(p, id, Label::C0, rotated, bound);
  CHECK_FALSE(r.available);
  CHECK(r.failure == "u(v3) against E_theta+: max n.u = 0.813849 m/s, must be < 0");

  // An exit label with one vertex value pointing back in: u(v2) of Cr+ set to the inward
  // radial at theta_{j+1}, against the exit edge E_r+ gives min n.u = -1.
  VertexTable inward = paper_vertex_table(p, id, Label::Cr_plus, 1);
  inward[2] = -unit(p.angle(7));
  LabelCertificate i = certify_label(p, id, Label::Cr_plus, inward, bound);
  CHECK_FALSE(i.available);
  CHECK(i.margin == Approx(-1));
  CHECK(i.failure == "u(v2) against E_r+: min n.u = -1 m/s, must be > 0");
}

TEST_CASE("ring 1 keeps the E_r- condition at the origin") {
  // u(v0) at theta_j + 100 degrees satisfies E_theta- (-sin 100 < 0) but points inwards
  // across part of the zero-length inner arc: at phi = theta_j, -cos(100) = 0.173648.
  PolarPartition p(50, 10, 20);
  const RegionId id = p.id({0, 3});
  VertexTable table = paper_vertex_table(p, id, Label::C0, 1);
  table[0] = unit(p.angle(3) + 100 * kPi / 180);
  LabelCertificate cert = certify_label(p, id, Label::C0, table, VelocityBound::disc(1));
  CHECK_FALSE(cert.available);
  CHECK(cert.failure == "u(v0) against E_r-: max n.u = 0.173648 m/s, must be < 0");
  // The same table one ring out fails for the same reason.
  CHECK(certify_label(p, p.id({1, 3}), Label::C0, table, VelocityBound::disc(1)).failure ==
        cert.failure);
}

TEST_CASE("vertex values outside U make a label unavailable") {
  PolarPartition p(50, 10, 20);
  const RegionId id = p.id({5, 2});
  VertexTable table = paper_vertex_table(p, id, Label::Cr_plus, 1.01);
  LabelCertificate cert = certify_label(p, id, Label::Cr_plus, table, VelocityBound::disc(1));
  CHECK_FALSE(cert.available);
  CHECK(cert.margin > 0);  // the geometry holds; only U fails
  CHECK(cert.failure.rfind("u(v0) = (", 0) == 0);
  CHECK(cert.failure.find(") m/s lies outside U") != std::string::npos);

  // A polygon that admits u(v0) = u(v1) but cuts off u(v2) = u(v3).
  VertexTable inside = paper_vertex_table(p, id, Label::Cr_plus, 1);
  double cut = inside[2].x() - 0.01;
  VelocityBound box = VelocityBound::polygon(
      {Vec2(-2, -2), Vec2(cut, -2), Vec2(cut, 2), Vec2(-2, 2)});
  REQUIRE(box.contains(inside[0]));
  LabelCertificate boxed = certify_label(p, id, Label::Cr_plus, inside, box);
  CHECK_FALSE(boxed.available);
  CHECK(boxed.failure.rfind("u(v2) = (", 0) == 0);

  VertexTable broken = inside;
  broken[1] = Vec2(NAN, 0);
  LabelCertificate nan = certify_label(p, id, Label::Cr_plus, broken, VelocityBound::disc(1));
  CHECK_FALSE(nan.available);
  CHECK(std::isnan(nan.margin));
  CHECK(nan.failure == "u(v1) is not finite");
}

TEST_CASE("exact extremes over an arc bound dense sampling") {
  PolarPartition p(50, 10, 20);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(0, 2 * kPi), length(0.1, 3), unit_interval(0, 1);
  const int samples = 4000;
  for (int trial = 0; trial < 400; ++trial) {
    RegionId id = static_cast<RegionId>(rng() % p.num_regions());
    RegionIndex at = p.index(id);
    double a = p.angle(at.sector), b = p.angle(at.sector + 1);
    // Every fourth vector points into the sector, so that the interior extreme occurs.
    double psi = trial % 4 == 0 ? a + (b - a) * unit_interval(rng) : angle(rng);
    if (trial % 8 == 4) psi += kPi;
    Vec2 w = length(rng) * unit(psi);
    for (Edge e : kEdges) {
      NormalRange exact = normal_range(p, id, e, w);
      double lo = INFINITY, hi = -INFINITY;
      for (int k = 0; k <= samples; ++k) {
        double phi = a + (b - a) * k / samples;
        double value = p.outer_normal(id, e, phi).dot(w);
        lo = std::min(lo, value);
        hi = std::max(hi, value);
      }
      INFO("trial " << trial << " edge " << edge_name(e));
      CHECK(lo >= exact.min - 1e-12);
      CHECK(hi <= exact.max + 1e-12);
      // The grid step bounds how far sampling can miss: |w| (1 - cos(step / 2)).
      double step = (b - a) / samples;
      double miss = w.norm() * (1 - std::cos(step / 2)) + 1e-12;
      CHECK(lo - exact.min <= miss);
      CHECK(exact.max - hi <= miss);
      if (!is_arc(e)) CHECK(exact.min == exact.max);
    }
  }
}

TEST_CASE("assume_certified offers every label but the structural exclusion") {
  PolarPartition p(50, 10, 4);
  Certification c = certify(p, ControlTables(p, 1), VelocityBound::disc(1));
  REQUIRE_FALSE(c.available(p.id({3, 1}), Label::Ctheta_plus));
  c.assume_certified(p);
  for (RegionId id = 0; id < p.num_regions(); ++id)
    for (Label label : kLabels)
      CHECK(c.available(id, label) == !(label == Label::Cr_minus && p.index(id).ring == 0));
  // The failures stay for the report.
  CHECK_FALSE(c.at(p.id({3, 1}), Label::Ctheta_plus).failure.empty());
  CHECK(c.at(p.id({3, 1}), Label::Ctheta_plus).margin < 0);

  PolarPartition other(50, 10, 20);
  CHECK_THROWS_AS(certify(other, ControlTables(p, 1), VelocityBound::disc(1)),
                  std::invalid_argument);
}

namespace {

// The margin by the definition, condition by condition through normal_range: every
// vertex "> 0" against the exit edge, each other edge's two vertices "< 0".
double margin_by_definition(const PolarPartition& p, RegionId id, Label label,
                            const VertexTable& table) {
  double worst = INFINITY;
  for (Edge e : kEdges) {
    if (exit_edge(label) == e) {
      for (const Vec2& u : table) worst = std::min(worst, normal_range(p, id, e, u).min);
    } else {
      for (int m : edge_vertices(e))
        worst = std::min(worst, -normal_range(p, id, e, table[static_cast<std::size_t>(m)]).max);
    }
  }
  return worst;
}

}  // namespace

TEST_CASE("certify agrees with certify_label and the definition on any number of threads") {
  PolarPartition p(50, 315, 315);  // 98596 regions: three threads' worth
  ControlTables tables(p, 1);
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<RegionId> region(0, static_cast<RegionId>(p.num_regions() - 1));
  std::uniform_real_distribution<double> turn(-kPi, kPi);
  // Tables turned at random (the geometry fails), stretched out of U, or not finite.
  for (int k = 0; k < 3000; ++k) {
    const RegionId id = region(rng);
    const Label label = kLabels[static_cast<std::size_t>(k) % kLabels.size()];
    VertexTable table = tables.table(id, label);
    const std::size_t m = static_cast<std::size_t>(k / 5) % 4;
    if (k % 3 == 0) {
      const double angle = turn(rng);
      const double c = std::cos(angle), s = std::sin(angle);
      table[m] = Vec2(c * table[m].x() - s * table[m].y(), s * table[m].x() + c * table[m].y());
    } else if (k % 3 == 1) {
      table[m] *= 1.5;
    } else {
      table[m].y() = NAN;
    }
    tables.set_table(id, label, table);
  }
  const VelocityBound bound = VelocityBound::disc(1);
  const Certification one = certify(p, tables, bound, 1);
  std::size_t failures = 0;
  for (RegionId id = 0; id < p.num_regions(); ++id)
    for (Label label : kLabels) {
      const LabelCertificate got = one.at(id, label);
      const LabelCertificate want = certify_label(p, id, label, tables.table(id, label), bound);
      INFO(p.region_name(id) << " " << label_name(label));
      REQUIRE(got.available == want.available);
      REQUIRE(got.failure == want.failure);
      REQUIRE((got.margin == want.margin || (std::isnan(got.margin) && std::isnan(want.margin))));
      if (!std::isnan(got.margin))
        REQUIRE(got.margin == margin_by_definition(p, id, label, tables.table(id, label)));
      failures += !got.failure.empty();
    }
  CHECK(failures > 2000);
  for (unsigned threads : {2u, 3u, 0u}) {
    const Certification many = certify(p, tables, bound, threads);
    INFO(threads << " threads");
    for (RegionId id = 0; id < p.num_regions(); ++id)
      for (Label label : kLabels) {
        const LabelCertificate a = one.at(id, label), b = many.at(id, label);
        REQUIRE(a.available == b.available);
        REQUIRE(a.failure == b.failure);
        REQUIRE((a.margin == b.margin || (std::isnan(a.margin) && std::isnan(b.margin))));
      }
  }
}
