#pragma once
// des run on one follower as one library call, whatever the front end: the supervisor
// designed (synthesis or the paper's Fig. 3), the closed loop flown from the requested
// start with and without smoothing (Theorem 3), the run's summary and the entry labels
// its region map shows. O(synthesis + two flights).

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "abstraction/model/formation_design.h"
#include "abstraction/model/formation_model.h"
#include "abstraction/simulation/flight_request.h"
#include "abstraction/simulation/run_summary.h"
#include "abstraction/simulation/simulation.h"

namespace abstraction {

struct FormationRunOptions {
  SupervisorSource source = SupervisorSource::synthesis;
  FlightRequest flight;
};

struct FormationRun {
  SupervisorSource source = SupervisorSource::synthesis;
  FormationSupervisor design;
  /// The supervisor admits no start: nothing was flown and the rest is empty.
  bool supervisor_empty() const { return design.supervisor.num_states() == 0; }
  std::vector<std::optional<Label>> entry_labels;  // per region, entry_labels()
  SimulationResult smoothed, unsmoothed;
  RunSummary summary;
  /// Why the run does not pass (the flight stopped, or the follower did not reach and
  /// keep the formation while avoiding the leader); empty when it does.
  std::string failure;
};

/// Throws des::InputError for a flight request the model refuses (flight_start).
FormationRun run_formation(const FormationModel& model, const FormationRunOptions& options);

/// "the supervisor is empty: ...", the refusal of a run whose supervisor is empty.
std::string empty_supervisor_reason();

/// The summary.json object: to_json(RunSummary), then "scenario", "supervisor"
/// ("synthesis" or "fig3"), "supervisor_states", "supervisor_transitions",
/// "plant_states" and "plant_transitions".
nlohmann::ordered_json to_json(const FormationModel& model, const FormationRun& run);

/// The regions.json of a run: the partition, the leader and, per region, its ring,
/// sector, roles and the label the controller issues on entering it (null for none).
nlohmann::ordered_json region_map(const FormationModel& model, const std::vector<std::optional<Label>>& labels);

}  // namespace abstraction
