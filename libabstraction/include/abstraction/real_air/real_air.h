#pragma once
// The air a simulated flight meets (docs/theory.md, "Flying in real air"): the wind
// realisation, bounded position noise, and one RK4 step of the relative motion under a
// first-order regulation lag. O(duration / gust period) to set up, O(1) per query.

#include <vector>

#include "abstraction/control/actuator.h"
#include "abstraction/model/scenario.h"
#include "des/support/splitmix64.h"

namespace abstraction {

/// The wind w(t) of a realisation, every value within the disturbance bound.
class Wind {
 public:
  /// Draws the gusts of [0, duration] from the realisation's seed: gust k, over
  /// [k T, (k+1) T), is the mean plus a vector uniform in the disc of the amplitude,
  /// scaled back onto the disc of `bound` when it lies outside.
  Wind(const WindRealisation& realisation, double bound, double duration);
  /// Zero for no realisation; after the drawn gusts, the last one.
  Vec2 at(double t) const;

 private:
  WindRealisation::Type type_;
  Vec2 constant_ = Vec2::Zero();
  double period_ = 0;
  std::vector<Vec2> gusts_;
};

/// A vector uniform in the disc of `radius` about the origin (the square root of a
/// uniform number for the radius, a uniform angle); two outputs of `rng`.
Vec2 uniform_in_disc(des::SplitMix64& rng, double radius);

/// The relative position and the velocity the regulation layer applies.
struct FlightState {
  Vec2 x = Vec2::Zero();
  Vec2 v = Vec2::Zero();
};

/// One RK4 step of length h from (state, t) of x' = v + w(t), tau v' = u_c(x, t) - v,
/// with u_c the actuator's control; for tau = 0, of x' = u_c(x, t) + w(t), v then set to
/// the command at the step's end.
FlightState flight_step(const Actuator& actuator, const Wind& wind, const FlightState& state,
                        double t, double h, double tau);

}  // namespace abstraction
