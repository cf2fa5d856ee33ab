// One flight as asked for, see abstraction/simulation/flight_request.h.

#include "abstraction/simulation/flight_request.h"

#include <cmath>
#include <sstream>

#include "des/support/error.h"

namespace abstraction {

Vec2 flight_start(const FlightRequest& request, const FormationModel& model, SimulationOptions& options) {
  const Scenario& scenario = model.scenario();
  const auto require_real_air = [&](const std::string& argument) {
    if (!scenario.real_air.declared)
      throw des::InputError(argument, "",
                            "the scenario is not in real air (it names none of disturbance, "
                            "position_noise_m, noise_seed, detector_hysteresis_m, regulation_lag_s)");
  };
  if (request.realisation_seed) require_real_air(request.names.realisation_seed);
  if (request.noise_seed) require_real_air(request.names.noise_seed);
  options.realisation_seed = request.realisation_seed;
  options.noise_seed = request.noise_seed;
  if (request.duration) {
    if (!(std::isfinite(*request.duration) && *request.duration > 0))
      throw des::InputError(request.names.duration, "", "the duration must be positive and finite");
    options.duration = *request.duration;
  }
  if (!request.relative_start) return scenario.follower_start;
  const Vec2 start = *request.relative_start;
  if (!start.allFinite()) throw des::InputError(request.names.relative_start, "", "the start must be finite");
  if (start.norm() > model.partition().horizon()) {
    std::ostringstream reason;
    reason << "the follower starts " << start.norm()
           << " m from its desired position, beyond the horizon Rm = " << model.partition().horizon() << " m";
    throw des::InputError(request.names.relative_start, "", reason.str());
  }
  return start;
}

}  // namespace abstraction
