// Wind realisations, disc-uniform position noise, and the RK4 step of the relative motion
// under wind and a first-order regulation lag, integrated as one four-dimensional state.
// O(duration / gust period) to draw the gusts, O(1) per query or step.

#include "abstraction/real_air/real_air.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "des/support/constants.h"

namespace abstraction {

namespace {

// A uniform double in [0, 1) from the top 53 bits of a draw.
double unit_draw(des::SplitMix64& rng) {
  return static_cast<double>(rng.next() >> 11) * 0x1.0p-53;
}

}  // namespace

Vec2 uniform_in_disc(des::SplitMix64& rng, double radius) {
  const double r = radius * std::sqrt(unit_draw(rng));
  const double angle = 2 * des::kPi * unit_draw(rng);
  return {r * std::cos(angle), r * std::sin(angle)};
}

Wind::Wind(const WindRealisation& realisation, double bound, double duration)
    : type_(realisation.type), constant_(realisation.velocity), period_(realisation.period) {
  if (type_ != WindRealisation::Type::gusts) return;
  des::SplitMix64 rng(realisation.seed);
  const std::size_t count = static_cast<std::size_t>(std::ceil(duration / period_)) + 1;
  gusts_.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    Vec2 gust = realisation.velocity + uniform_in_disc(rng, realisation.amplitude);
    const double norm = gust.norm();
    if (norm > bound) gust *= bound / norm;
    gusts_.push_back(gust);
  }
}

Vec2 Wind::at(double t) const {
  switch (type_) {
    case WindRealisation::Type::none: return Vec2::Zero();
    case WindRealisation::Type::constant: return constant_;
    case WindRealisation::Type::gusts: break;
  }
  const double k = std::floor(t / period_);
  if (!(k > 0)) return gusts_.front();
  return gusts_[std::min(static_cast<std::size_t>(k), gusts_.size() - 1)];
}

FlightState flight_step(const Actuator& actuator, const Wind& wind, const FlightState& state,
                        double t, double h, double tau) {
  if (tau == 0) {
    // Typed Vec2: an Eigen sum returned as `auto` would refer to dead temporaries.
    const auto f = [&](const Vec2& x, double s) -> Vec2 {
      return actuator.control(x, s) + wind.at(s);
    };
    const Vec2 k1 = f(state.x, t);
    const Vec2 k2 = f(state.x + 0.5 * h * k1, t + 0.5 * h);
    const Vec2 k3 = f(state.x + 0.5 * h * k2, t + 0.5 * h);
    const Vec2 k4 = f(state.x + h * k3, t + h);
    const Vec2 x = state.x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    return {x, actuator.control(x, t + h)};
  }
  // (x, v)' = (v + w, (u_c(x) - v) / tau): the lag's state is integrated with the
  // position, so the pair keeps RK4's fourth order.
  const auto f = [&](const FlightState& s, double time) {
    return FlightState{s.v + wind.at(time), (actuator.control(s.x, time) - s.v) / tau};
  };
  const auto along = [](const FlightState& s, double step, const FlightState& d) {
    return FlightState{s.x + step * d.x, s.v + step * d.v};
  };
  const FlightState k1 = f(state, t);
  const FlightState k2 = f(along(state, 0.5 * h, k1), t + 0.5 * h);
  const FlightState k3 = f(along(state, 0.5 * h, k2), t + 0.5 * h);
  const FlightState k4 = f(along(state, h, k3), t + h);
  return {state.x + h / 6 * (k1.x + 2 * k2.x + 2 * k3.x + k4.x),
          state.v + h / 6 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v)};
}

}  // namespace abstraction
