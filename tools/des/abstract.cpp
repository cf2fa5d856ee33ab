// des abstract: certification report, plant and formation specification of a scenario.

#include <cmath>
#include <iostream>
#include <memory>

#include "abstraction/certification/certification_report.h"
#include "abstraction/model/formation_model.h"
#include "command.h"
#include "formation_files.h"

namespace des::cli {

namespace {
struct AbstractArgs {
  std::string scenario, plant, spec, report, names = "auto";
  bool assume_certified = false;
};

int run_abstract(const AbstractArgs& args) {
  abstraction::ModelOptions options;
  options.assume_certified = args.assume_certified;
  options.state_names = parse_naming(args.names) != StateNaming::never;
  const abstraction::FormationModel formation(abstraction::read_scenario_file(args.scenario),
                                              options);
  const abstraction::Abstraction& model = formation.abstraction();

  write_result(args.plant, model.plant);
  if (!args.spec.empty()) write_result(args.spec, model.spec);
  // The whole report holds a margin per label: on 10^6 regions, more than the plant.
  if (!args.report.empty())
    write_json(args.report,
               abstraction::certification_report(formation.partition(), formation.certification()));
  const abstraction::CertificationSummary certified =
      abstraction::summarize_certification(formation.certification());
  const auto number_or_null = [](double value) {
    return std::isnan(value) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(value);
  };

  std::size_t forbidden = 0, obstacle = 0;
  for (std::uint8_t f : model.forbidden) forbidden += f;
  for (std::uint8_t o : model.obstacle) obstacle += o;
  nlohmann::ordered_json line;
  line["regions"] = formation.partition().num_regions();
  line["labels_available"] = certified.available;
  line["labels_failed"] = certified.failed;
  line["worst_margin"] = number_or_null(certified.worst_margin);
  if (formation.certification().robust())
    line["max_disturbance_mps"] = number_or_null(certified.max_disturbance);
  line["forbidden_regions"] = forbidden;
  line["obstacle_regions"] = obstacle;
  line["plant_states"] = model.plant.num_states();
  line["plant_transitions"] = model.plant.num_transitions();
  line["spec_states"] = model.spec.num_states();
  std::cout << line.dump() << '\n';
  return kSuccess;
}
}  // namespace

Subcommand add_abstract(CLI::App& parent) {
  auto args = std::make_shared<AbstractArgs>();
  CLI::App* app = parent.add_subcommand(
      "abstract", "Certify a scenario's vertex controls and write its plant and specification");
  add_scenario_argument(*app, args->scenario);
  app->add_option("-o,--output", args->plant, "Plant automaton (.json or .gen)")->required();
  app->add_option("--spec-out", args->spec, "Formation specification automaton");
  app->add_option("--report", args->report, "Certification report (.json)");
  add_assume_certified_flag(*app, args->assume_certified);
  add_naming_option(*app, args->names);
  return {app, [args] { return run_abstract(*args); }};
}

}  // namespace des::cli
