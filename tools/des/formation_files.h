#pragma once
// What the formation subcommands share: their common options, reading a scenario (and a
// given plant) into the formation model, writing a report, drawing the figures.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "abstraction/model/formation_design.h"
#include "abstraction/model/formation_model.h"
#include "abstraction/simulation/flight_request.h"
#include "abstraction/simulation/simulation.h"
#include "des/core/automaton.h"

namespace des::cli {

/// The required positional scenario file of the formation subcommands.
void add_scenario_argument(CLI::App& app, std::string& path);

/// --assume-certified
void add_assume_certified_flag(CLI::App& app, bool& value);

/// --plant FILE: a plant written before by des abstract or des run.
void add_plant_option(CLI::App& app, std::string& path);

/// --realisation-seed N, --noise-seed N, --relative-start X,Y: one flight of a campaign
/// or one closed-loop run of des verify, flown again.
struct FlightArgs {
  std::optional<std::uint64_t> realisation_seed, noise_seed;
  std::vector<double> relative_start;  // empty, or X and Y
  std::optional<double> duration;      // s, in place of duration_s
};
void add_flight_options(CLI::App& app, FlightArgs& args);

/// The library's flight request of these options, its errors naming them.
abstraction::FlightRequest flight_request(const FlightArgs& args);

/// The model of the scenario at `scenario_path`, over the plant at `plant_path` when it
/// is not empty (checked against the scenario, neither rebuilt nor re-certified), else
/// certified and abstracted. `certify_given` certifies a given plant's scenario too.
abstraction::FormationModel read_formation_model(const std::string& scenario_path,
                                                 const std::string& plant_path,
                                                 const abstraction::ModelOptions& options,
                                                 bool certify_given = false);

/// Writes `json` (indented) atomically, or to stdout when `path` is "-".
void write_json(const std::string& path, const nlohmann::ordered_json& json);

/// Runs the plotting script (python/plot_formation.py) on the artefacts in `dir`, its
/// output sent to stderr; false, with a warning, when the script is missing or fails.
bool plot_formation(const std::string& dir);

}  // namespace des::cli
