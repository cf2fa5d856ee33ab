#pragma once
// What des abstract, des simulate and des run share: reading a scenario and writing the
// artefacts of a formation design.

#include <string>

#include "abstraction/formation_design.h"
#include "abstraction/simulation.h"

namespace des::cli {

/// The required positional scenario file of the formation subcommands.
void add_scenario_argument(CLI::App& app, std::string& path);

/// --assume-certified
void add_assume_certified_flag(CLI::App& app, bool& value);

/// Writes a simulation as CSV (.csv) or JSON (.json), by extension, atomically.
void write_simulation(const std::string& path, const abstraction::Scenario& scenario,
                      const abstraction::SimulationResult& result);

/// Writes `json` (indented) atomically, or to stdout when `path` is "-".
void write_json(const std::string& path, const nlohmann::ordered_json& json);

/// The supervisor as DOT, with the labels it disables in each state (condat).
void write_supervisor_dot(const std::string& path, const abstraction::FormationDesign& design);

}  // namespace des::cli
