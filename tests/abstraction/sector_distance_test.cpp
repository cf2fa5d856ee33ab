// sector_distance against closed forms worked out by hand and against dense sampling of
// both sectors (boundaries finely, interiors coarsely) on random instances: the exact
// distance never exceeds a sampled pair's, and the closest sampled pair is within the
// sampling resolution of it. conflicting_regions against every pair evaluated.

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "abstraction/partition/sector_distance.h"
#include "des/support/constants.h"

using namespace abstraction;

namespace {

using des::kPi;

Vec2 polar(const Vec2& centre, double r, double theta) {
  return centre + r * Vec2(std::cos(theta), std::sin(theta));
}

/// Points of the sector: `fine` per boundary piece, a coarse polar grid inside, and
/// the spacing of each (the largest gap between neighbouring samples).
struct Samples {
  std::vector<Vec2> points;
  double boundary_gap = 0, interior_gap = 0;
};

Samples sample(const AnnularSector& s, int fine, int coarse) {
  Samples out;
  for (int k = 0; k <= fine; ++k) {
    const double t = static_cast<double>(k) / fine;
    for (double r : {s.inner, s.outer}) out.points.push_back(polar(s.centre, r, s.begin + t * s.span));
    for (double phi : {s.begin, s.begin + s.span})
      out.points.push_back(polar(s.centre, s.inner + t * (s.outer - s.inner), phi));
  }
  out.boundary_gap = std::max(s.outer * s.span, s.outer - s.inner) / fine;
  for (int i = 0; i <= coarse; ++i)
    for (int j = 0; j <= coarse; ++j)
      out.points.push_back(polar(s.centre, s.inner + (s.outer - s.inner) * i / coarse,
                                 s.begin + s.span * j / coarse));
  out.interior_gap = std::hypot(s.outer * s.span, s.outer - s.inner) / coarse;
  return out;
}

AnnularSector random_sector(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  AnnularSector s;
  s.centre = Vec2(8 * unit(rng) - 4, 8 * unit(rng) - 4);
  s.inner = unit(rng) < 0.25 ? 0 : 3 * unit(rng);
  s.outer = s.inner + 0.2 + 2 * unit(rng);
  s.begin = 2 * kPi * unit(rng);
  s.span = unit(rng) < 0.1 ? kPi : 0.05 + (kPi - 0.05) * unit(rng);
  return s;
}

}  // namespace

TEST_CASE("sector distance: closed forms") {
  const Vec2 o = Vec2::Zero();
  // Concentric rings [0, 1] and [2, 3] over overlapping angles: 1 apart, radially.
  CHECK(sector_distance({o, 0, 1, 0, kPi / 2}, {o, 2, 3, kPi / 4, kPi / 2}) == Approx(1));
  // The quarter disc of the first quadrant against the ring [2, 3] of the third: p.q <= 0
  // for p in one and q in the other, so |p - q| >= |q| >= 2, reached at p = 0.
  CHECK(sector_distance({o, 0, 1, 0, kPi / 2}, {o, 2, 3, kPi, kPi / 2}) == Approx(2));
  // ... and of the fourth, whose edge at angle 2pi runs along the x axis from 2: 1.
  CHECK(sector_distance({o, 0, 1, 0, kPi / 2}, {o, 2, 3, 3 * kPi / 2, kPi / 2}) == Approx(1));
  // Quarter discs of radius 1 at (0, 0) and (3, 0), both in the first quadrant: from
  // (1, 0) to (3, 0).
  CHECK(sector_distance({o, 0, 1, 0, kPi / 2}, {Vec2(3, 0), 0, 1, 0, kPi / 2}) == Approx(2));
  // Arc to arc along the line of centres: half annuli [1, 2] facing each other.
  CHECK(sector_distance({o, 1, 2, -kPi / 2, kPi}, {Vec2(7, 0), 1, 2, kPi / 2, kPi}) == Approx(3));
  // A segment's foot: the upper half disc of radius 1 at (0, 3) against the ring [1, 2]
  // of the first two quadrants: the arc of radius 2 is 1 below the disc's diameter.
  CHECK(sector_distance({Vec2(0, 3), 0, 1, 0, kPi}, {o, 1, 2, 0, kPi}) == Approx(1));
  // Overlap, and one inside the other: 0.
  CHECK(sector_distance({o, 0, 2, 0, kPi / 2}, {Vec2(1, 1), 0, 1, 0, kPi}) == 0);
  CHECK(sector_distance({o, 0, 10, 0, kPi}, {Vec2(0, 5), 0.5, 1, 1, 0.5}) == 0);
}

TEST_CASE("sector distance: random sectors against dense sampling") {
  std::mt19937_64 rng(12);
  int apart = 0, meeting = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const AnnularSector a = random_sector(rng), b = random_sector(rng);
    const Samples sa = sample(a, 160, 12), sb = sample(b, 160, 12);
    double sampled = INFINITY;
    for (const Vec2& x : sa.points)
      for (const Vec2& y : sb.points) sampled = std::min(sampled, (x - y).norm());
    const double exact = sector_distance(a, b);
    INFO("trial " << trial << ": exact " << exact << ", sampled " << sampled);
    CHECK(exact == Approx(sector_distance(b, a)).margin(1e-12));
    CHECK(exact <= sampled + 1e-9);
    const double resolution = exact > 0 ? sa.boundary_gap + sb.boundary_gap
                                        : std::max(sa.boundary_gap, sa.interior_gap) +
                                              std::max(sb.boundary_gap, sb.interior_gap);
    CHECK(sampled <= exact + resolution);
    (exact > 0 ? apart : meeting) += 1;
  }
  CHECK(apart > 50);
  CHECK(meeting > 20);
}

TEST_CASE("the distance from a point to a sector is the least over a fine sampling of it") {
  std::mt19937_64 rng(26122026);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 150; ++trial) {
    const double inner = unit(rng) < 0.2 ? 0 : 5 * unit(rng);
    const AnnularSector sector{Vec2(unit(rng), unit(rng)), inner, inner + 0.5 + 5 * unit(rng),
                               7 * unit(rng) - 3.5, 0.1 + 3 * unit(rng)};
    const Vec2 x(30 * unit(rng) - 15, 30 * unit(rng) - 15);
    double sampled = INFINITY;
    constexpr int kSteps = 120;
    for (int i = 0; i <= kSteps; ++i)
      for (int j = 0; j <= kSteps; ++j) {
        const double rho = sector.inner + (sector.outer - sector.inner) * i / kSteps;
        const double phi = sector.begin + sector.span * j / kSteps;
        sampled = std::min(sampled, (sector.centre + rho * Vec2(std::cos(phi), std::sin(phi)) - x).norm());
      }
    const double exact = point_sector_distance(sector, x);
    INFO("trial " << trial << ": exact " << exact << ", sampled " << sampled);
    CHECK(exact <= sampled + 1e-9);
    // The sampling's own resolution: half a step of radius and of arc at the outer radius.
    CHECK(sampled <= exact + (sector.outer - sector.inner) / kSteps + sector.outer * sector.span / kSteps);
  }
}

TEST_CASE("the regions near a point are those every region evaluated gives") {
  std::mt19937_64 rng(27122026);
  std::uniform_real_distribution<double> unit(0, 1);
  std::uniform_int_distribution<int> nr(2, 12), ntheta(3, 60);
  for (int trial = 0; trial < 300; ++trial) {
    const PolarPartition p(5 + 45 * unit(rng), nr(rng), ntheta(rng));
    const Vec2 centre(20 * unit(rng) - 10, 20 * unit(rng) - 10), x(80 * unit(rng) - 40, 80 * unit(rng) - 40);
    const double distance = 0.1 + 8 * unit(rng);
    std::vector<RegionId> expected;
    for (RegionId r = 0; r < p.num_regions(); ++r)
      if (point_sector_distance(region_sector(p, r, centre), x) < distance) expected.push_back(r);
    INFO("trial " << trial);
    CHECK(regions_near(p, centre, x, distance) == expected);
  }
}

TEST_CASE("conflicting regions agree with every pair evaluated on random partitions") {
  // The search only evaluates the regions near each one; brute force evaluates all.
  std::mt19937_64 rng(25122026);
  std::uniform_real_distribution<double> unit(0, 1);
  std::uniform_int_distribution<int> nr(2, 9), ntheta(3, 40);
  for (int trial = 0; trial < 100; ++trial) {
    const PolarPartition p(5 + 45 * unit(rng), nr(rng), ntheta(rng)), q(5 + 45 * unit(rng), nr(rng), ntheta(rng));
    const Vec2 cp(0, 0), cq(60 * unit(rng) - 30, 60 * unit(rng) - 30);
    const double separation = 0.1 + 8 * unit(rng);
    std::vector<std::pair<RegionId, RegionId>> expected;
    for (RegionId a = 0; a < p.num_regions(); ++a)
      for (RegionId b = 0; b < q.num_regions(); ++b)
        if (sector_distance(region_sector(p, a, cp), region_sector(q, b, cq)) < separation)
          expected.emplace_back(a, b);
    INFO("trial " << trial);
    CHECK(conflicting_regions(p, cp, q, cq, separation) == expected);
  }
}

TEST_CASE("conflicting regions: every pair closer than the separation, no other") {
  const PolarPartition p(10, 4, 7), q(8, 3, 5);
  const Vec2 cp(0, 0), cq(12, 3);
  for (const double separation : {0.5, 2.0, 5.0}) {
    std::vector<std::pair<RegionId, RegionId>> expected;
    for (RegionId a = 0; a < p.num_regions(); ++a)
      for (RegionId b = 0; b < q.num_regions(); ++b)
        if (sector_distance(region_sector(p, a, cp), region_sector(q, b, cq)) < separation)
          expected.emplace_back(a, b);
    INFO("separation " << separation);
    CHECK(conflicting_regions(p, cp, q, cq, separation) == expected);
    CHECK_FALSE(expected.empty());
  }
  // The region sector is the region: its corners are the partition's vertices.
  for (RegionId a = 0; a < p.num_regions(); ++a) {
    const AnnularSector s = region_sector(p, a, cp);
    for (const Vec2& v : p.vertices(a)) CHECK(contains(s, v));
  }
}
