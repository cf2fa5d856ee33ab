#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "abstraction/model/leader_geometry.h"
#include "paper_fixtures.h"

using namespace abstraction;
using namespace abstraction::test;

TEST_CASE("region_distance agrees with dense sampling of each region") {
  std::mt19937 random(7);
  for (const PolarPartition& p :
       {PolarPartition(50, 10, 20), PolarPartition(10, 3, 5), PolarPartition(7, 2, 3)}) {
    std::uniform_real_distribution<double> coordinate(-1.3 * p.horizon(), 1.3 * p.horizon());
    std::vector<Vec2> points{{0, 0}, {p.horizon() * 0.3, -1e-9}, polar(p.horizon() * 0.5, 359.9),
                             polar(p.ring_width(), 0), polar(2 * p.horizon(), 200)};
    for (int k = 0; k < 12; ++k) points.emplace_back(coordinate(random), coordinate(random));
    constexpr int kSteps = 40;
    for (const Vec2& point : points)
      for (RegionId id = 0; id < p.num_regions(); ++id) {
        const RegionIndex at = p.index(id);
        const double r0 = p.radius(at.ring), a = p.angle(at.sector);
        double sampled = std::numeric_limits<double>::infinity();
        for (int i = 0; i <= kSteps; ++i)
          for (int j = 0; j <= kSteps; ++j) {
            const double r = r0 + p.ring_width() * i / kSteps;
            const double th = a + p.sector_width() * j / kSteps;
            sampled = std::min(sampled, (Vec2(r * std::cos(th), r * std::sin(th)) - point).norm());
          }
        // Every point of the region is within one grid-cell diagonal of a sample.
        const double cell = std::hypot(p.ring_width() / kSteps,
                                       p.radius(at.ring + 1) * p.sector_width() / kSteps);
        const double exact = region_distance(p, id, point);
        INFO(p.region_name(id) << " from (" << point.x() << ", " << point.y() << ")");
        CHECK(exact <= sampled + 1e-9);
        CHECK(exact >= sampled - cell);
      }
  }
}

TEST_CASE("forbidden regions: every region with a sampled point in the disc, and no other") {
  PolarPartition p(50, 10, 20);
  for (const Vec2& leader : {kPaperLeader, kLeaderOnPath, Vec2(30, 1), Vec2(0, 0)}) {
    const std::vector<std::uint8_t> forbidden = forbidden_regions(p, leader, kSafetyRadius);
    for (RegionId id = 0; id < p.num_regions(); ++id) {
      const RegionIndex at = p.index(id);
      bool touched = false;
      for (int i = 0; i <= 30 && !touched; ++i)
        for (int j = 0; j <= 30 && !touched; ++j) {
          const double r = p.radius(at.ring) + p.ring_width() * i / 30;
          const double th = p.angle(at.sector) + p.sector_width() * j / 30;
          touched = (Vec2(r * std::cos(th), r * std::sin(th)) - leader).norm() <= kSafetyRadius;
        }
      INFO(p.region_name(id));
      if (touched) CHECK(forbidden[id]);
      CHECK(bool(forbidden[id]) == (region_distance(p, id, leader) <= kSafetyRadius));
    }
  }
  // Worked out by hand from the polar coordinates of the leaders (15.8 m at 251.6 deg;
  // 11.5 m at 147.4 deg): the discs reach into two rings and two or three sectors.
  CHECK(names_of(p, forbidden_regions(p, kPaperLeader, kSafetyRadius)) ==
        std::set<std::string>{"R_3_13", "R_3_14", "R_4_13", "R_4_14"});
  CHECK(names_of(p, forbidden_regions(p, kLeaderOnPath, kSafetyRadius)) ==
        std::set<std::string>{"R_2_7", "R_2_8", "R_2_9", "R_3_7", "R_3_8", "R_3_9"});
}

TEST_CASE("forbidden regions wrap around 2pi and reach the origin") {
  PolarPartition p(10, 3, 5);  // rings of 5 m, sectors of 90 deg
  // 1 m outside ring 1, 0.1 m below the seam at theta = 0.
  CHECK(names_of(p, forbidden_regions(p, {6, -0.1}, 0.5)) ==
        std::set<std::string>{"R_2_1", "R_2_4"});
  CHECK(names_of(p, forbidden_regions(p, {6, -0.1}, 1.2)) ==
        std::set<std::string>{"R_1_1", "R_1_4", "R_2_1", "R_2_4"});
  CHECK(names_of(p, forbidden_regions(p, {0, 0}, 0.1)) ==
        std::set<std::string>{"R_1_1", "R_1_2", "R_1_3", "R_1_4"});
  CHECK(names_of(p, forbidden_regions(p, {30, 0}, 3)).empty());
}

TEST_CASE("obstacle regions lie just outside forbidden ones") {
  PolarPartition p(50, 10, 20);
  CHECK(names_of(p, obstacle_regions(p, forbidden_regions(p, kPaperLeader, kSafetyRadius))) ==
        std::set<std::string>{"R_5_13", "R_5_14"});
  CHECK(names_of(p, obstacle_regions(p, forbidden_regions(p, kLeaderOnPath, kSafetyRadius))) ==
        std::set<std::string>{"R_4_7", "R_4_8", "R_4_9"});
}
