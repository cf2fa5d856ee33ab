// Flight in real air: the robust certificate against sampled flights under the worst
// constant winds, the hysteresis detector against chatter on a boundary, the regulation
// lag's time constant, and the wind realisations' bound.

#include <catch2/catch.hpp>

#include <cmath>
#include <optional>
#include <vector>

#include "abstraction/certification/certification.h"
#include "abstraction/certification/exit_analysis.h"
#include "abstraction/control/actuator.h"
#include "abstraction/control/detector.h"
#include "abstraction/real_air/real_air.h"
#include "des/support/constants.h"

using namespace abstraction;

namespace {

using des::kPi;

// Where a flight from `start` under `label` in region `id`, with the constant wind `w`,
// leaves the region grown by `band` (the polar box of the certificate: the radii moved
// out by band, the rays turned out by band_angle): the edge it crosses first, or nullopt
// when it stays for `horizon` seconds.
std::optional<Edge> exit_of_grown(const PolarPartition& p, const ControlTables& tables, RegionId id,
                                  Label label, double band, const Vec2& start, const Vec2& w,
                                  double horizon) {
  Actuator actuator(p, tables, {0, false});
  actuator.start(id, label, 0);
  WindRealisation realisation;
  realisation.type = WindRealisation::Type::constant;
  realisation.velocity = w;
  const Wind wind(realisation, w.norm(), horizon);
  const RegionIndex index = p.index(id);
  const double r_low = std::max(0.0, p.radius(index.ring) - band);
  const double r_high = p.radius(index.ring + 1) + band;
  const double turn = band_angle(p, id, band) / p.sector_width();
  const double dt = 0.02;
  FlightState state{start, actuator.control(start, 0)};
  for (double t = 0; t < horizon; t += dt) {
    state = flight_step(actuator, wind, state, t, dt, 0);
    const double r = state.x.norm();
    const double along = p.local_coordinates(id, state.x)[1];
    if (r > r_high) return Edge::r_plus;
    if (index.ring > 0 && r < r_low) return Edge::r_minus;
    if (along > 1 + turn) return Edge::theta_plus;
    if (along < -turn) return Edge::theta_minus;
  }
  return std::nullopt;
}

// Starts on a 5 x 5 grid of the region's local coordinates, its vertices' neighbourhoods
// included.
std::vector<Vec2> starts(const PolarPartition& p, RegionId id) {
  const RegionIndex index = p.index(id);
  std::vector<Vec2> out;
  for (double lr : {0.01, 0.25, 0.5, 0.75, 0.99})
    for (double lt : {0.01, 0.25, 0.5, 0.75, 0.99}) {
      const double r = p.radius(index.ring) + lr * p.ring_width();
      const double theta = p.angle(index.sector) + lt * p.sector_width();
      out.push_back({r * std::cos(theta), r * std::sin(theta)});
    }
  return out;
}

struct Case {
  RegionIndex region;
  Label label;
  double band;
};

// Whether every flight, from every start under every wind of `speed` on a grid of 24
// directions, leaves through the label's exit edge (stays, for C0).
bool all_as_predicted(const PolarPartition& p, const ControlTables& tables, const Case& c,
                      double speed) {
  const RegionId id = p.id(c.region);
  const std::optional<Edge> predicted = exit_edge(c.label);
  // Past the exit-time bound at the speed's remaining margin, an exit label has failed.
  const double margin = max_disturbance(p, id, c.label, tables.table(id, c.label), c.band);
  const double horizon =
      predicted ? 1.5 * (exit_distance(p, id, *predicted) + 2 * c.band) / std::abs(margin - speed)
                : 40;
  for (int k = 0; k < 24; ++k) {
    const Vec2 w = speed * Vec2(std::cos(k * kPi / 12), std::sin(k * kPi / 12));
    for (const Vec2& start : starts(p, id))
      if (exit_of_grown(p, tables, id, c.label, c.band, start, w, std::min(horizon, 120.0)) !=
          predicted)
        return false;
  }
  return true;
}

}  // namespace

TEST_CASE("without a band the robust bound is the margin, and a band only lowers it") {
  PolarPartition p(50, 10, 20);
  ControlTables tables(p, 1.3);
  const Certification c = certify(p, tables, VelocityBound::disc(1.3), 1, DisturbanceModel{0, 0});
  REQUIRE(c.robust());
  for (RegionId id = 0; id < p.num_regions(); ++id)
    for (Label label : kLabels) {
      INFO(p.region_name(id) << " " << label_name(label));
      const double margin = c.margin(id, label);
      if (std::isnan(margin)) {
        CHECK(std::isnan(c.max_disturbance(id, label)));
        continue;
      }
      CHECK(c.max_disturbance(id, label) == margin);
      const double banded = max_disturbance(p, id, label, tables.table(id, label), 0.65);
      CHECK(banded <= margin);
      CHECK(max_disturbance(p, id, label, tables.table(id, label), 1.3) <= banded);
    }
  // Certifying against a bound removes exactly the labels at or below it.
  const Certification windy = certify(p, tables, VelocityBound::disc(1.3), 1, DisturbanceModel{0.65, 0.2});
  std::size_t removed = 0;
  for (RegionId id = 0; id < p.num_regions(); ++id)
    for (Label label : kLabels) {
      if (!c.available(id, label)) continue;
      const bool keeps = windy.max_disturbance(id, label) > 0.2;
      CHECK(windy.available(id, label) == keeps);
      if (!keeps) {
        ++removed;
        CHECK_THAT(windy.at(id, label).failure,
                   Catch::Contains("does not exceed the disturbance bound 0.2 m/s"));
      }
    }
  CHECK(removed > 0);
  CHECK(windy.least_max_disturbance() > 0.2);
}

TEST_CASE("below max_disturbance every sampled flight exits as predicted; at twice it, one fails") {
  PolarPartition p(50, 10, 20);
  ControlTables tables(p, 1.3);
  for (const Case& c : {Case{{2, 4}, Label::Cr_minus, 0}, Case{{4, 9}, Label::Ctheta_plus, 0},
                        Case{{1, 2}, Label::Cr_plus, 0}, Case{{3, 11}, Label::Ctheta_minus, 0.65},
                        Case{{2, 6}, Label::C0, 0}, Case{{5, 6}, Label::C0, 0.65}}) {
    const RegionId id = p.id(c.region);
    const double w = max_disturbance(p, id, c.label, tables.table(id, c.label), c.band);
    INFO(p.region_name(id) << " " << label_name(c.label) << " band " << c.band << ": " << w);
    REQUIRE(w > 0);
    CHECK(all_as_predicted(p, tables, c, 0.9 * w));
    CHECK_FALSE(all_as_predicted(p, tables, c, 2 * w));
  }
}

TEST_CASE("on a boundary, noise makes a plain detector chatter and hysteresis stops it") {
  PolarPartition p(50, 10, 20);
  // 5 cm inside sector 6, along its ray at theta_6, outwards at 1 m/s from r = 10 m.
  const double ray = p.angle(5);
  const Vec2 along(std::cos(ray), std::sin(ray)), inward(-std::sin(ray), std::cos(ray));
  const double noise = 0.3, dt = 0.01;
  const auto fly = [&](double hysteresis, double offset) {
    HysteresisDetector detector(p, hysteresis);
    des::SplitMix64 rng(11);
    std::vector<Declaration> declared;
    Vec2 x = 10 * along + offset * inward;
    detector.start(x);
    declared.push_back({0, detector.believed()});
    for (int k = 1; k <= 2000; ++k) {
      x = (10 + k * dt) * along + offset * inward;
      if (!detector.update(x + uniform_in_disc(rng, noise))) continue;
      declared.push_back({k * dt, detector.believed()});
      // A declared change needs the true position hysteresis - noise inside the region.
      REQUIRE(detector.believed());
      CHECK(depth_inside(p, *detector.believed(), x) >= hysteresis - noise - 1e-12);
      if (hysteresis > noise) CHECK(p.locate(x) == detector.believed());
    }
    return declared;
  };
  const std::vector<Declaration> plain = fly(0, 0.05);
  CHECK(count_chatter(plain) > 10);
  for (double hysteresis : {0.3, 0.35}) {
    INFO("hysteresis " << hysteresis);
    CHECK(count_chatter(fly(hysteresis, 0.05)) == 0);
    // From r = 10 m to 30 m the flight crosses the rings at 100/9, 150/9, 200/9 and
    // 250/9 m; 1 m off the ray each crossing is declared once. So close to the ray, where
    // no point lies hysteresis deep inside anything, a ring crossing may go undeclared:
    // the lag the band pays for.
    const std::vector<Declaration> away = fly(hysteresis, 1);
    CHECK(away.size() == 1 + 4);
    CHECK(count_chatter(away) == 0);
  }
}

TEST_CASE("outside ring 1 the band angle holds every point within the band of the region") {
  PolarPartition p(50, 10, 20);
  des::SplitMix64 rng(5);
  for (double band : {0.3, 0.65, 2.0}) {
    bool ring_1_exceeds = false;
    for (int ring = 0; ring < p.num_rings(); ++ring) {
      const RegionId id = p.id({ring, 3});
      const double turn = band_angle(p, id, band);
      const double middle = 3.5 * p.sector_width();
      // Points of the region's closure moved by up to the band in any direction: their
      // angle from the sector's middle stays within half the sector plus the turn.
      for (int k = 0; k < 2000; ++k) {
        const double r = p.radius(ring) + p.ring_width() * (k % 2 == 0 ? 0 : uniform_in_disc(rng, 1).norm());
        const double theta = p.angle(3) + p.sector_width() * (k % 4 < 2 ? 0 : 1);
        const Vec2 x = Vec2(r * std::cos(theta), r * std::sin(theta)) + uniform_in_disc(rng, band);
        const double off = std::abs(std::remainder(std::atan2(x.y(), x.x()) - middle, 2 * kPi));
        if (ring > 0) {
          INFO("ring " << ring + 1 << ", band " << band);
          CHECK(off <= p.sector_width() / 2 + turn + 1e-12);
        } else if (off > p.sector_width() / 2 + turn) {
          ring_1_exceeds = true;
        }
      }
    }
    // In ring 1 the angle is the middle radius's, which points near the origin exceed.
    CHECK(ring_1_exceeds);
  }
}

TEST_CASE("depth_inside: the distance to the nearest edge, the horizon included") {
  PolarPartition p(50, 10, 20);
  const double dtheta = p.sector_width();
  const auto at = [](double r, double theta) { return Vec2(r * std::cos(theta), r * std::sin(theta)); };
  const RegionId r_2_1 = p.id({1, 0});
  CHECK(depth_inside(p, r_2_1, at(7, dtheta / 2)) ==
        Approx(std::min({7 - 50.0 / 9, 100.0 / 9 - 7, 7 * std::sin(dtheta / 2)})));
  CHECK(depth_inside(p, r_2_1, at(7, 1.5 * dtheta)) == 0);
  CHECK(depth_inside(p, p.id({8, 3}), at(49.9, 3.5 * dtheta)) == Approx(0.1));
  // Ring 1 has no inner edge: near the origin the rays are what is near.
  CHECK(depth_inside(p, p.id({0, 0}), at(1, dtheta / 2)) == Approx(std::sin(dtheta / 2)));
}

TEST_CASE("the regulation lag: a step command reaches 1 - 1/e of itself after tau") {
  PolarPartition p(50, 10, 20);
  ControlTables tables(p, 1.3);
  const RegionId id = p.id({4, 3});
  const Vec2 command(0.4, -0.2);
  tables.set_table(id, Label::C0, {command, command, command, command});
  Actuator actuator(p, tables, {0, false});
  actuator.start(id, Label::C0, 0);
  const Wind calm(WindRealisation{}, 0, 1);
  for (double tau : {0.3, 1.0}) {
    for (double dt : {0.01, 0.001}) {
      FlightState state{p.vertices(id)[0] * 0.5 + p.vertices(id)[3] * 0.5, Vec2::Zero()};
      const Vec2 start = state.x;
      const long steps = std::lround(tau / dt);
      for (long k = 0; k < steps; ++k) state = flight_step(actuator, calm, state, k * dt, dt, tau);
      INFO("tau " << tau << " dt " << dt);
      CHECK((state.v - (1 - std::exp(-1.0)) * command).norm() < 1e-8);
      // x(tau) = start + u (tau - tau (1 - 1/e)) = start + u tau / e.
      CHECK((state.x - start - command * tau * std::exp(-1.0)).norm() < 1e-8);
    }
  }
  // Without a lag the command is applied at once.
  FlightState state{p.vertices(id)[3] * 0.99, Vec2::Zero()};
  state = flight_step(actuator, calm, state, 0, 0.01, 0);
  CHECK((state.v - command).norm() < 1e-15);
}

TEST_CASE("gusts change once a period and stay within the bound; the noise within its disc") {
  WindRealisation gusts;
  gusts.type = WindRealisation::Type::gusts;
  gusts.velocity = {0.15, 0};
  gusts.amplitude = 0.2;
  gusts.period = 2;
  gusts.seed = 5;
  const Wind wind(gusts, 0.25, 60);
  bool clipped = false;
  for (int k = 0; k < 30; ++k) {
    const Vec2 w = wind.at(2.0 * k + 0.5);
    CHECK(w.norm() <= 0.25 + 1e-15);
    CHECK((w - gusts.velocity).norm() <= 0.2 + 1e-12);
    clipped = clipped || w.norm() > 0.25 - 1e-12;
    CHECK(wind.at(2.0 * k + 1.9) == w);
    if (k > 0) CHECK(wind.at(2.0 * k - 0.1) != w);
  }
  CHECK(clipped);
  CHECK(Wind(gusts, 0.25, 60).at(7) == wind.at(7));
  des::SplitMix64 rng(3);
  double largest = 0;
  for (int k = 0; k < 1000; ++k) largest = std::max(largest, uniform_in_disc(rng, 0.3).norm());
  CHECK(largest <= 0.3);
  CHECK(largest > 0.29);
}
