#include <catch2/catch.hpp>

#include <cmath>

#include "abstraction/partition/velocity_bound.h"
#include "des/support/constants.h"

using namespace abstraction;

namespace {

double signed_area(const std::vector<Vec2>& v) {
  double twice = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % v.size()];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return twice / 2;
}

}  // namespace

TEST_CASE("disc membership with a relative tolerance") {
  VelocityBound disc = VelocityBound::disc(2);
  CHECK(disc.is_disc());
  CHECK(disc.radius() == 2);
  CHECK(disc.vertices().empty());
  CHECK(disc.contains({0, 0}));
  CHECK(disc.contains({2, 0}));
  CHECK(disc.contains({std::sqrt(2.0), std::sqrt(2.0)}));
  CHECK(disc.contains({0, -2 * (1 + 1e-12)}));
  CHECK_FALSE(disc.contains({0, -2 * (1 + 1e-6)}));
  CHECK_FALSE(disc.contains({1.5, 1.5}));
  CHECK_FALSE(disc.contains({NAN, 0}));
  CHECK_THROWS_AS(VelocityBound::disc(0), std::invalid_argument);
  CHECK_THROWS_AS(VelocityBound::disc(-1), std::invalid_argument);
  CHECK_THROWS_AS(VelocityBound::disc(INFINITY), std::invalid_argument);
  CHECK_THROWS_AS(VelocityBound::disc(NAN), std::invalid_argument);
}

TEST_CASE("polygon membership, either orientation") {
  // A box of [-1, 2] x [-1, 1], given clockwise.
  VelocityBound box =
      VelocityBound::polygon({Vec2(-1, -1), Vec2(-1, 1), Vec2(2, 1), Vec2(2, -1)});
  CHECK_FALSE(box.is_disc());
  REQUIRE(box.vertices().size() == 4);
  CHECK(signed_area(box.vertices()) == Approx(6));  // stored counter-clockwise
  CHECK(box.contains({0, 0}));
  CHECK(box.contains({1.9, 0.9}));
  CHECK(box.contains({2, 1}));   // a corner
  CHECK(box.contains({2, 0}));   // a side
  CHECK(box.contains({2 * (1 + 1e-12), 0}));
  CHECK_FALSE(box.contains({2.01, 0}));
  CHECK_FALSE(box.contains({0, -1.001}));
  CHECK_FALSE(box.contains({-1.5, 0}));
  CHECK_FALSE(box.contains({NAN, 0}));

  // A triangle, counter-clockwise, with the origin off-centre.
  VelocityBound triangle = VelocityBound::polygon({Vec2(-1, -1), Vec2(3, -1), Vec2(-1, 3)});
  CHECK(triangle.contains({0.9, 0.9}));
  CHECK(triangle.contains({1, 1}));
  CHECK_FALSE(triangle.contains({1.01, 1.01}));
  CHECK_FALSE(triangle.contains({-1.01, 0}));
  // A collinear extra vertex keeps the polygon convex.
  CHECK_NOTHROW(VelocityBound::polygon({Vec2(-1, -1), Vec2(1, -1), Vec2(3, -1), Vec2(-1, 3)}));
}

TEST_CASE("invalid polygons are rejected") {
  using V = std::vector<Vec2>;
  CHECK_THROWS_AS(VelocityBound::polygon(V{}), std::invalid_argument);
  CHECK_THROWS_AS(VelocityBound::polygon(V{Vec2(-1, -1), Vec2(1, 1)}), std::invalid_argument);
  CHECK_THROWS_AS(VelocityBound::polygon(V{Vec2(-1, -1), Vec2(1, -1), Vec2(NAN, 1)}),
                  std::invalid_argument);
  CHECK_THROWS_AS(VelocityBound::polygon(V{Vec2(-1, -1), Vec2(1, -1), Vec2(INFINITY, 1)}),
                  std::invalid_argument);
  // Zero area: all on a line through the origin.
  CHECK_THROWS_AS(VelocityBound::polygon(V{Vec2(-1, -1), Vec2(0, 0), Vec2(1, 1)}),
                  std::invalid_argument);
  // An arrowhead: its notch at (0, -0.5) turns the wrong way.
  CHECK_THROWS_AS(
      VelocityBound::polygon(V{Vec2(-2, -2), Vec2(0, -0.5), Vec2(2, -2), Vec2(0, 2)}),
      std::invalid_argument);
  // A pentagram turns left at every corner but winds twice.
  V star;
  for (int k = 0; k < 5; ++k) {
    double angle = des::kPi / 2 + k * 4 * des::kPi / 5;
    star.emplace_back(std::cos(angle), std::sin(angle));
  }
  CHECK_THROWS_AS(VelocityBound::polygon(star), std::invalid_argument);
  // A repeated vertex.
  CHECK_THROWS_AS(
      VelocityBound::polygon(V{Vec2(-1, -1), Vec2(1, -1), Vec2(1, -1), Vec2(0, 1)}),
      std::invalid_argument);
  // The origin outside, and on a side.
  CHECK_THROWS_AS(VelocityBound::polygon(V{Vec2(1, 1), Vec2(2, 1), Vec2(2, 2), Vec2(1, 2)}),
                  std::invalid_argument);
  CHECK_THROWS_AS(VelocityBound::polygon(V{Vec2(-1, 0), Vec2(1, 0), Vec2(1, 1), Vec2(-1, 1)}),
                  std::invalid_argument);
}
