// des check: controllable, normal, observable, nonblocking, nonconflicting, equivalent,
// control-equivalent, diagnosable, observer, occ, lcc. Prints one JSON line (holds, witness,
// explanation) and exits 0 when
// the property holds, 1 otherwise.

#include <iostream>
#include <memory>

#include "command.h"
#include "des/checks/check_property.h"

namespace des::cli {

namespace {

struct CheckArgs {
  std::vector<std::string> plants, inputs, controllable, observable, keep;
  std::vector<CLI::Option*> observable_options;  // --observable of normal and observable
  std::string supervisor, reduced, format;
  std::size_t max_states = 0;
  bool closed_only = false;  // check observable: the closed-language condition alone
  EngineSettings engine;
  std::vector<std::string> faults;  // check diagnosable: one fault class per --fault
};

// Reads what the property takes, names the inputs by their paths, and prints the
// library's report: the JSON line on stdout, the engine note and a failure on stderr.
int run_check(const CheckArgs& args, Property property) {
  CheckRequest request;
  request.property = property;
  request.max_states = args.max_states;
  request.closed_only = args.closed_only;
  request.engine = engine_choice(args.engine);
  request.names.supervisor = input_name(args.supervisor);
  request.names.reduced = input_name(args.reduced);
  request.keep = args.keep;
  request.keep_source = "--keep";
  bool observable_given = false;
  for (const CLI::Option* option : args.observable_options)
    observable_given = observable_given || option->count() > 0;
  request.events = event_overrides(args.controllable, observable_given ? &args.observable : nullptr);
  request.faults = parse_fault_classes(args.faults, "--fault");
  request.fault_source = "--fault";
  std::vector<std::string> paths = args.inputs;
  if (!args.supervisor.empty()) {
    paths = args.plants;
    paths.push_back(args.supervisor);
    if (!args.reduced.empty()) paths.push_back(args.reduced);
  }
  const std::vector<Automaton> automata = read_automata(paths, args.format);
  if (args.supervisor.empty()) {
    request.inputs = pointers(automata);
    for (const std::string& path : paths) request.names.inputs.push_back(input_name(path));
  } else {
    request.plants = pointers(automata);
    if (!args.reduced.empty()) {
      request.reduced = request.plants.back();
      request.plants.pop_back();
    }
    request.supervisor = request.plants.back();
    request.plants.pop_back();
  }
  const CheckResult result = check_property(request);
  if (!result.engine_note.empty())
    std::cerr << "des: check " << property_name(property) << ": " << result.engine_note << '\n';
  if (!result.verdict.holds) std::cerr << "des: " << failure_message(result) << '\n';
  std::cout << to_json(result).dump() << '\n';
  return result.verdict.holds ? kSuccess : kPropertyFails;
}

void add_observation_options(CLI::App& app, CheckArgs& args) {
  add_supervision_options(app, args.plants, args.supervisor, args.controllable);
  CLI::Option* observable = add_list_option(
      app, "--observable", args.observable,
      "Exactly these events are observable (comma-separated, repeatable; empty: none)");
  args.observable_options.push_back(observable);
  add_max_states_option(app, args.max_states, "Stop (exit 3) beyond this many pairs of runs");
}

}  // namespace

Subcommand add_check(CLI::App& parent) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* app = parent.add_subcommand("check", "Check a property; exit 0 if it holds, 1 if not");
  app->require_subcommand(1);

  CLI::App* controllable = app->add_subcommand(
      "controllable", "Is L(supervisor) controllable with respect to the composed plant?");
  add_supervision_options(*controllable, args->plants, args->supervisor, args->controllable);
  add_max_states_option(*controllable, args->max_states, "Stop (exit 3) beyond this many states");

  CLI::App* normal = app->add_subcommand(
      "normal",
      "Is L(supervisor || plant) normal with respect to L(plant) and the projection onto the "
      "observable events?");
  add_observation_options(*normal, *args);
  CLI::App* observable = app->add_subcommand(
      "observable",
      "Is L(supervisor || plant) observable with respect to L(plant), the projection onto the "
      "observable events and the controllable events?");
  add_observation_options(*observable, *args);
  observable->add_flag("--closed-only", args->closed_only,
                       "Only the condition on the closed language, not the marking condition");

  CLI::App* nonblocking = app->add_subcommand("nonblocking", "Can every reachable state reach a marked one?");
  nonblocking->add_option("input", args->inputs, "Automaton")->required()->expected(1)->check(input_file());

  CLI::App* nonconflicting = app->add_subcommand("nonconflicting", "Is the product of the inputs nonblocking?");
  nonconflicting->add_option("inputs", args->inputs, "Automata")->required()->check(input_file());
  add_max_states_option(*nonconflicting, args->max_states,
                        "Stop (exit 3) when neither the product nor any intermediate product of "
                        "the compositional check stays within this many states");

  CLI::App* equivalent = app->add_subcommand("equivalent", "Equal closed and marked languages?");
  equivalent->add_option("inputs", args->inputs, "Two automata")->required()->expected(2)->check(input_file());
  CLI::App* control_equivalent_app = app->add_subcommand(
      "control-equivalent",
      "Does the reduced supervisor give the composed plant the closed and marked behaviour "
      "the supervisor gives it?");
  add_list_option(*control_equivalent_app, "--plant", args->plants,
                  "Plant components (comma-separated, repeatable)")
      ->required()
      ->check(input_file());
  control_equivalent_app->add_option("--supervisor", args->supervisor, "Supervisor")
      ->required()
      ->check(input_file());
  control_equivalent_app->add_option("--reduced", args->reduced, "Reduced supervisor")
      ->required()
      ->check(input_file());
  add_max_states_option(*control_equivalent_app, args->max_states,
                        "Stop (exit 3) beyond this many states of either closed loop");
  CLI::App* diagnosable = app->add_subcommand(
      "diagnosable",
      "Is every fault class diagnosable: is each fault detected within a bounded number of "
      "events by the observations alone?");
  diagnosable->add_option("input", args->inputs, "Automaton")->required()->expected(1)->check(input_file());
  diagnosable
      ->add_option("--fault", args->faults,
                   "A fault class: NAME=f1,f2 or f1,f2 (repeatable, one class each)")
      ->required()
      ->allow_extra_args(false);
  args->observable_options.push_back(add_list_option(
      *diagnosable, "--observable", args->observable,
      "Exactly these events are observable (comma-separated, repeatable; empty: none)"));
  add_max_states_option(*diagnosable, args->max_states,
                        "Stop (exit 3) beyond this many verifier states of one class");
  for (CLI::App* sub : {controllable, normal, observable, nonblocking, nonconflicting, equivalent, control_equivalent_app, diagnosable})
    add_format_option(*sub, args->format, Stdio::input);
  for (CLI::App* sub : {controllable, nonblocking, nonconflicting}) add_engine_options(*sub, args->engine);
  add_max_states_option(*equivalent, args->max_states, "Stop (exit 3) beyond this many states");

  CLI::App* observer = app->add_subcommand(
      "observer", "Is the projection onto the kept events an Lm-observer (L-observer with --closed-only)?");
  CLI::App* occ = app->add_subcommand(
      "occ", "Is the projection onto the kept events output control consistent?");
  CLI::App* lcc = app->add_subcommand(
      "lcc", "Is the projection onto the kept events locally control consistent?");
  for (CLI::App* sub : {observer, occ, lcc}) {
    sub->add_option("input", args->inputs, "Automaton")->required()->expected(1)->check(input_file());
    add_list_option(*sub, "--keep", args->keep, "Events the projection keeps (comma-separated, repeatable)")
        ->required();
    add_format_option(*sub, args->format, Stdio::input);
  }
  observer->add_flag("--closed-only", args->closed_only,
                     "The L-observer of the closed language instead of the Lm-observer");
  add_max_states_option(*observer, args->max_states,
                        "Stop (exit 3) beyond this many pairs of states in the counterexample search");
  for (CLI::App* sub : {occ, lcc})
    add_list_option(*sub, "--controllable", args->controllable,
                    "Exactly these events are controllable (comma-separated, repeatable)");

  return {app, [=] {
            // require_subcommand(1): exactly one property was named.
            return run_check(*args, parse_property(app->get_subcommands().front()->get_name(),
                                                   "des check"));
          }};
}

}  // namespace des::cli
