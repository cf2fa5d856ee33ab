// des check: controllable, normal, observable, nonblocking, nonconflicting, equivalent,
// control-equivalent. Prints one JSON line (holds, witness, explanation) and exits 0 when
// the property holds, 1 otherwise.

#include <iostream>
#include <memory>

#include "command.h"
#include "des/checks/control_equivalence.h"
#include "des/checks/controllability.h"
#include "des/checks/language.h"
#include "des/checks/nonblocking.h"
#include "des/checks/nonconflict.h"
#include "des/checks/normality.h"
#include "des/checks/observability.h"
#include "des/symbolic/symbolic_checks.h"

namespace des::cli {

namespace {

struct CheckArgs {
  std::vector<std::string> plants, inputs, controllable, observable;
  std::vector<CLI::Option*> observable_options;  // --observable of normal and observable
  std::string supervisor, reduced, format;
  std::size_t max_states = 0;
  bool closed_only = false;  // check observable: the closed-language condition alone
  EngineArgs engine;
};

int report(const std::string& property, const Verdict& verdict) {
  nlohmann::json line = {{"property", property}, {"holds", verdict.holds}};
  if (!verdict.holds) {
    line["witness"] = verdict.witness;
    line["explanation"] = verdict.explanation;
    if (property == "normal" || property == "observable")
      line["look_alike"] = verdict.look_alike;
    std::cerr << "des: " << property << ": does not hold: " << verdict.explanation << '\n';
  }
  std::cout << line.dump() << '\n';
  return verdict.holds ? kSuccess : kPropertyFails;
}

// Nonconflicting adds what decided it and, on a conflict, the smallest conflicting subset
// of the inputs found; undecided within --max-states is a resource limit.
int report_nonconflict(const std::vector<std::string>& paths, const NonconflictResult& result) {
  if (result.verdict == ConflictVerdict::unknown) {
    std::cerr << "des: stopped: nonconflicting: " << result.detail.explanation << '\n';
    return kResourceLimit;
  }
  nlohmann::json line = {{"property", "nonconflicting"},
                         {"holds", result.verdict == ConflictVerdict::nonconflicting},
                         {"method", result.method}};
  if (result.verdict == ConflictVerdict::conflicting) {
    line["witness"] = result.witness_known ? nlohmann::json(result.detail.witness) : nlohmann::json();
    line["explanation"] = result.detail.explanation;
    std::vector<std::string> subset;
    for (std::size_t i : result.subset) subset.push_back(paths[i] == kStdio ? kStdinName : paths[i]);
    line["conflicting_subset"] = subset;
    line["subset_witness"] = result.subset_detail.witness;
    std::cerr << "des: nonconflicting: does not hold: " << result.detail.explanation;
    if (!subset.empty()) {
      std::cerr << "; these conflict by themselves:";
      for (const std::string& path : subset) std::cerr << ' ' << path;
    }
    std::cerr << '\n';
  }
  std::cout << line.dump() << '\n';
  return result.verdict == ConflictVerdict::nonconflicting ? kSuccess : kPropertyFails;
}

// The normality and observability checks: plants and supervisor read, events' attributes
// overridden by --controllable and --observable.
Verdict check_observation(const CheckArgs& args, bool normality) {
  Supervision read = read_supervision(args.plants, args.supervisor, args.controllable, args.format);
  require_plant_events(read.plants, read.supervisor, args.supervisor);
  bool observable_given = false;
  for (const CLI::Option* option : args.observable_options)
    observable_given = observable_given || option->count() > 0;
  if (observable_given) set_observable(read.alphabet, args.observable);
  ObservationOptions options;
  options.max_states = args.max_states;
  options.alphabet = &read.alphabet;
  options.closed_only = args.closed_only;
  return normality ? is_normal(pointers(read.plants), read.supervisor, options)
                   : is_observable(pointers(read.plants), read.supervisor, options);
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
  for (CLI::App* sub : {controllable, normal, observable, nonblocking, nonconflicting, equivalent, control_equivalent_app})
    add_format_option(*sub, args->format, Stdio::input);
  for (CLI::App* sub : {controllable, nonblocking, nonconflicting}) add_engine_options(*sub, args->engine);
  add_max_states_option(*equivalent, args->max_states, "Stop (exit 3) beyond this many states");

  return {app, [=] {
            if (controllable->parsed()) {
              const Supervision read =
                  read_supervision(args->plants, args->supervisor, args->controllable, args->format);
              ControllabilityOptions options;
              options.max_states = args->max_states;
              options.alphabet = &read.alphabet;
              std::vector<const Automaton*> components = pointers(read.plants);
              components.push_back(&read.supervisor);
              if (use_symbolic(args->engine, components, "check controllable"))
                return report("controllable",
                              symbolic_is_controllable(pointers(read.plants), read.supervisor, options,
                                                       symbolic_options(args->engine)));
              return report("controllable",
                            is_controllable(pointers(read.plants), read.supervisor, options));
            }
            if (normal->parsed()) return report("normal", check_observation(*args, true));
            if (observable->parsed()) return report("observable", check_observation(*args, false));
            if (control_equivalent_app->parsed()) {
              std::vector<std::string> paths = args->plants;
              paths.push_back(args->supervisor);
              paths.push_back(args->reduced);
              std::vector<Automaton> plants = read_automata(paths, args->format);
              const Automaton reduced = std::move(plants.back());
              plants.pop_back();
              const Automaton supervisor = std::move(plants.back());
              plants.pop_back();
              require_plant_events(plants, supervisor, args->supervisor);
              require_plant_events(plants, reduced, args->reduced);
              return report("control-equivalent",
                            control_equivalent(pointers(plants), supervisor, reduced, args->max_states));
            }
            const std::vector<Automaton> inputs = read_automata(args->inputs, args->format);
            const bool symbolic = use_symbolic(args->engine, pointers(inputs), "check");
            if (nonblocking->parsed())
              return report("nonblocking", symbolic ? symbolic_is_nonconflicting(pointers(inputs),
                                                                                 symbolic_options(args->engine))
                                                    : is_nonblocking(inputs.front()));
            if (nonconflicting->parsed()) {
              // With the symbolic engine the BDDs decide first; the subset search and what
              // they cannot do (a full node table) fall to the explicit and compositional
              // checks, and the other way round without it.
              NonconflictOptions options;
              options.max_states = args->max_states;
              options.symbolic = symbolic_options(args->engine);
              if (symbolic) options.engines = NonconflictEngines::symbolic_first;
              return report_nonconflict(args->inputs, check_nonconflict(pointers(inputs), options));
            }
            LanguageOptions options;
            options.max_states = args->max_states;
            return report("equivalent", languages_equal(inputs[0], inputs[1], options));
          }};
}

}  // namespace des::cli
