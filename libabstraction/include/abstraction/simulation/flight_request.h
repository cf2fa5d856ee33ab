#pragma once
// One flight as a user asks for it, whatever the front end: the start relative to the
// desired position instead of the scenario's, the gust and noise seeds of a campaign
// flight or a verify run to fly again, and a duration; checked against the model. O(1).

#include <cstdint>
#include <optional>
#include <string>

#include "abstraction/model/formation_model.h"
#include "abstraction/simulation/simulation.h"

namespace abstraction {

struct FlightRequest {
  std::optional<std::uint64_t> realisation_seed, noise_seed;
  std::optional<Vec2> relative_start;
  std::optional<double> duration;  // s, in place of duration_s
  /// How the front end calls each of the above, for its error messages.
  struct Names {
    std::string realisation_seed = "realisation_seed", noise_seed = "noise_seed",
                relative_start = "relative_start", duration = "duration";
  } names;
};

/// Where the flight starts (the scenario's follower_start unless relative_start), with
/// `options` given the seeds and duration asked. Throws des::InputError naming the
/// argument for a seed when the scenario is not in real air, for a start that is not
/// finite or lies beyond the horizon, and for a duration that is not positive and finite.
Vec2 flight_start(const FlightRequest& request, const FormationModel& model, SimulationOptions& options);

}  // namespace abstraction
