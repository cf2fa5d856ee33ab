#include <iostream>
#include <ostream>

#include "command.h"
#include "des/control_data.h"
#include "des/dot_format.h"
#include "des/error.h"
#include "formation_files.h"

namespace des::cli {

void add_scenario_argument(CLI::App& app, std::string& path) {
  app.add_option("scenario", path, "Scenario file (.json)")->required()->check(CLI::ExistingFile);
}

void add_assume_certified_flag(CLI::App& app, bool& value) {
  app.add_flag("--assume-certified", value,
               "Offer every label in every region, even where certification fails");
}

void write_simulation(const std::string& path, const abstraction::Scenario& scenario,
                      const abstraction::SimulationResult& result) {
  const auto ends_with = [&](const std::string& suffix) {
    return path.size() >= suffix.size() &&
           path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (ends_with(".csv")) {
    write_file_atomically(path, [&](std::ostream& out) {
      abstraction::write_simulation_csv(out, scenario.partition, result);
    });
  } else if (ends_with(".json")) {
    write_file_atomically(path, [&](std::ostream& out) {
      abstraction::write_simulation_json(out, scenario.partition, result);
    });
  } else {
    throw InputError(path, "", "unknown file extension (expected .csv or .json)");
  }
}

void write_json(const std::string& path, const nlohmann::ordered_json& json) {
  if (path == "-") {
    std::cout << json.dump() << '\n';
    return;
  }
  write_file_atomically(path, [&](std::ostream& out) { out << json.dump(2) << '\n'; });
}

void write_supervisor_dot(const std::string& path, const abstraction::FormationDesign& design) {
  const ControlData data = control_data({&design.abstraction.plant}, design.supervisor);
  DotOptions options;
  options.disabled = &data.disabled;
  write_file_atomically(path, [&](std::ostream& out) { write_dot(out, design.supervisor, options); });
}

}  // namespace des::cli
