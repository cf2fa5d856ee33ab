#include "formation_files.h"

#include <iostream>
#include <optional>
#include <ostream>

#include "command.h"
#include "des/support/error.h"

namespace des::cli {

void add_scenario_argument(CLI::App& app, std::string& path) {
  app.add_option("scenario", path, "Scenario file (.json)")->required()->check(CLI::ExistingFile);
}

void add_assume_certified_flag(CLI::App& app, bool& value) {
  app.add_flag("--assume-certified", value,
               "Offer every label in every region, even where certification fails");
}

void add_plant_option(CLI::App& app, std::string& path) {
  app.add_option("--plant", path,
                 "Plant of the scenario written before (des abstract -o, des run): read and "
                 "checked instead of certifying and abstracting again")
      ->check(CLI::ExistingFile);
}

void add_flight_options(CLI::App& app, FlightArgs& args) {
  // A negative seed would wrap around to a large one, as a negative --max-states would.
  app.add_option("--realisation-seed", args.realisation_seed,
                 "Real air: the gust seed, instead of the scenario's")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--noise-seed", args.noise_seed,
                 "Real air: the noise seed, instead of the scenario's noise_seed")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--relative-start", args.relative_start,
                 "The follower's start X,Y relative to its desired position, instead of "
                 "the scenario's follower_start")
      ->expected(2)
      ->delimiter(',');
  app.add_option("--duration", args.duration,
                 "Seconds to fly, instead of the scenario's duration_s (a campaign flight "
                 "or a verify run may fly longer)")
      ->check(CLI::PositiveNumber);
}

abstraction::FlightRequest flight_request(const FlightArgs& args) {
  abstraction::FlightRequest request;
  request.realisation_seed = args.realisation_seed;
  request.noise_seed = args.noise_seed;
  if (!args.relative_start.empty())
    request.relative_start = abstraction::Vec2(args.relative_start[0], args.relative_start[1]);
  request.duration = args.duration;
  request.names = {"--realisation-seed", "--noise-seed", "--relative-start", "--duration"};
  return request;
}

abstraction::FormationModel read_formation_model(const std::string& scenario_path,
                                                 const std::string& plant_path,
                                                 const abstraction::ModelOptions& options,
                                                 bool certify_given) {
  abstraction::Scenario scenario = abstraction::read_scenario_file(scenario_path);
  if (plant_path.empty()) return abstraction::FormationModel(std::move(scenario), options);
  Automaton plant = read_automata({plant_path}).front();
  std::optional<abstraction::Certification> certification;
  if (certify_given) certification = abstraction::certify_scenario(scenario, options);
  return abstraction::FormationModel(std::move(scenario), std::move(plant), plant_path,
                                     std::move(certification));
}

void write_json(const std::string& path, const nlohmann::ordered_json& json) {
  if (path == "-") {
    std::cout << json.dump() << '\n';
    return;
  }
  write_file_atomically(path, [&](std::ostream& out) { out << json.dump(2) << '\n'; });
}

}  // namespace des::cli
