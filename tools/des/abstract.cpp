// des abstract: certification report, plant and formation specification of a scenario.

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
  std::cout << abstraction::abstraction_line(formation).dump() << '\n';
  return kSuccess;
}
}  // namespace

Subcommand add_abstract(CLI::App& parent) {
  auto args = std::make_shared<AbstractArgs>();
  CLI::App* app = parent.add_subcommand(
      "abstract", "Certify a scenario's vertex controls and write its plant and specification");
  add_scenario_argument(*app, args->scenario);
  app->add_option("-o,--output", args->plant, "Plant automaton (.json, .gen, .ads or .fsm)")->required();
  app->add_option("--spec-out", args->spec, "Formation specification automaton");
  app->add_option("--report", args->report, "Certification report (.json)");
  add_assume_certified_flag(*app, args->assume_certified);
  add_naming_option(*app, args->names);
  return {app, [args] { return run_abstract(*args); }};
}

}  // namespace des::cli
