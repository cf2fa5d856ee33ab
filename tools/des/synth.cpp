// des synth: supervisor synthesis from plant and specification files or a problem file.

#include <iostream>
#include <memory>
#include <optional>

#include "command.h"
#include "des/automaton_io.h"
#include "des/control_data.h"
#include "des/dot_format.h"
#include "des/error.h"
#include "des/minimize.h"
#include "des/supcon.h"
#include "des/supervisor_reduction.h"
#include "des/synthesis_problem.h"

namespace des::cli {

namespace {

struct SynthArgs {
  std::string problem;
  std::vector<std::string> plants, specs, controllable;
  std::string output, dot, names = "auto", format;
  bool stats = false, closed = false, minimize = false, reduce = false;
  std::size_t max_states = 0;
};

int run_synth(const SynthArgs& args) {
  const Stopwatch clock;
  std::vector<Automaton> plants, specs;
  std::optional<std::vector<std::string>> controllable;
  std::vector<ForbiddenStates> forbidden;
  bool closed = args.closed, minimize_result = args.minimize;
  std::size_t max_states = args.max_states;
  if (!args.problem.empty()) {
    SynthesisProblem problem = read_synthesis_problem_file(args.problem);
    for (std::size_t i = 0; i < problem.plants.size(); ++i)
      warn_if_no_initial_state(problem.plants[i], args.problem + ": /plant/" + std::to_string(i));
    for (std::size_t i = 0; i < problem.specs.size(); ++i)
      warn_if_no_initial_state(problem.specs[i], args.problem + ": /spec/" + std::to_string(i));
    plants = std::move(problem.plants);
    specs = std::move(problem.specs);
    controllable = std::move(problem.controllable);
    forbidden = std::move(problem.forbidden);
    closed |= problem.closed;
    minimize_result |= problem.minimize;
    if (max_states == 0) max_states = problem.max_states;
  }
  const std::size_t problem_plants = plants.size();
  std::vector<std::string> paths = args.plants;
  paths.insert(paths.end(), args.specs.begin(), args.specs.end());
  std::vector<Automaton> components = read_automata(paths, args.format);
  for (std::size_t i = 0; i < components.size(); ++i)
    (i < args.plants.size() ? plants : specs).push_back(std::move(components[i]));
  if (plants.empty())
    throw InputError("des synth", "", "no plant: give --plant FILE,... or a problem file");
  if (!args.controllable.empty()) controllable = args.controllable;

  const std::vector<const Automaton*> plant_ptrs = pointers(plants), spec_ptrs = pointers(specs);
  std::vector<const Automaton*> all(plant_ptrs);
  all.insert(all.end(), spec_ptrs.begin(), spec_ptrs.end());
  Alphabet alphabet = union_alphabet(all);
  if (controllable) set_controllable(alphabet, *controllable);

  // The problem's patterns name its own components; a --plant component of one of those
  // names would make the pattern ambiguous.
  for (std::size_t i = 0; i < forbidden.size(); ++i)
    for (const auto& component_state : forbidden[i])
      for (std::size_t c = problem_plants; c < plants.size(); ++c)
        if (plants[c].name() == plants[component_state.first].name())
          throw InputError(args.problem, "/forbidden/" + std::to_string(i),
                           "two plant components are named '" + plants[c].name() + "'");

  SupconOptions options;
  options.prefix_closed = closed;
  options.max_states = max_states;
  options.naming = parse_naming(args.names);
  options.alphabet = &alphabet;
  options.forbidden = std::move(forbidden);
  SupconResult result = supcon(plant_ptrs, spec_ptrs, options);
  Automaton supervisor = std::move(result.supervisor);
  if (minimize_result && supervisor.num_states() > 0) {
    std::string name = supervisor.name();
    supervisor = minimize(supervisor);
    supervisor.set_name(std::move(name));
  }
  std::optional<ReductionResult> reduced;
  if (args.reduce) {
    ReductionOptions reduction;
    reduction.max_states = max_states;
    reduction.alphabet = &alphabet;
    reduced = reduce_supervisor(plant_ptrs, supervisor, reduction);
    std::swap(supervisor, reduced->supervisor);  // the original stays for --stats
  }
  if (supervisor.num_states() == 0)
    std::cerr << "des: warning: the supervisor is empty: no controllable, nonblocking behaviour "
                 "satisfies the specification\n";

  // Everything that can fail is done before the first output, so that a failing command
  // writes nothing.
  std::optional<ControlData> disabled;
  if (!args.dot.empty() && reduced) {
    // A reduced supervisor executes strings the plant cannot, which condat refuses; the
    // reduction knows what each of its states disables.
    disabled.emplace();
    for (const std::vector<EventId>& events : reduced->disabled) {
      std::vector<EventId>& kept = disabled->disabled.emplace_back();
      for (EventId e : events)
        if (supervisor.alphabet()[e].controllable()) kept.push_back(e);
    }
  } else if (!args.dot.empty()) {
    // Plant events the inputs declare controllable are what condat may report disabled.
    std::vector<Automaton> controlled_plants(plants);
    for (Automaton& p : controlled_plants)
      for (EventId e = 0; e < p.alphabet().size(); ++e)
        p.alphabet()[e].control = alphabet[alphabet.find(p.alphabet()[e].name)].control;
    disabled = control_data(pointers(controlled_plants), supervisor, max_states);
  }
  nlohmann::json stats;
  if (args.stats) {
    const ProductSize plant_size = product_size(plant_ptrs, max_states);
    stats = {{"plant_states", plant_size.states},
             {"plant_transitions", plant_size.transitions},
             {"product_states", result.stats.product_states},
             {"product_transitions", result.stats.product_transitions},
             {"bad_states", result.stats.bad_states},
             {"states", supervisor.num_states()},
             {"transitions", supervisor.num_transitions()},
             {"marked", supervisor.num_marked()},
             {"rounds", result.stats.rounds}};
    if (reduced) stats["unreduced_states"] = reduced->supervisor.num_states();
    stats["synthesis_ms"] = clock.elapsed_ms();
  }

  if (!args.output.empty()) write_result(args.output, supervisor, {}, args.format);
  if (disabled) {
    DotOptions dot;
    dot.disabled = &disabled->disabled;
    write_file_atomically(args.dot, [&](std::ostream& out) { write_dot(out, supervisor, dot); });
  }
  if (args.stats) {
    stats["time_ms"] = clock.elapsed_ms();
    stats["peak_rss_mib"] = peak_rss_mib();
    std::cout << stats.dump() << '\n';
  }
  else if (args.output.empty())
    write_result(kStdio, supervisor, {}, args.format);
  return kSuccess;
}

}  // namespace

Subcommand add_synth(CLI::App& parent) {
  auto args = std::make_shared<SynthArgs>();
  CLI::App* app = parent.add_subcommand(
      "synth", "Supremal controllable and nonblocking supervisor (Wonham & Ramadge)");
  app->add_option("problem", args->problem, "Synthesis problem file (.json)")->check(CLI::ExistingFile);
  add_list_option(*app, "--plant", args->plants,
                  "Plant components (.json or .gen; - for stdin), composed; comma-separated, "
                  "repeatable")
      ->check(input_file());
  add_list_option(*app, "--spec", args->specs,
                  "Specification components (.json or .gen; - for stdin), composed; "
                  "comma-separated, repeatable")
      ->check(input_file());
  add_list_option(*app, "--controllable", args->controllable,
                  "Exactly these events are controllable (comma-separated, repeatable)");
  app->add_option("-o,--output", args->output, "Supervisor file (.json, .gen or .dot; - for stdout)");
  app->add_option("--dot", args->dot, "Also write the supervisor as Graphviz DOT, with disabled events");
  app->add_flag("--stats", args->stats, "Print one JSON line of sizes, time and memory to stdout");
  app->add_flag("--closed", args->closed, "Prefix-closed variant: controllable, blocking allowed");
  app->add_flag("--minimize", args->minimize, "Write the minimal automaton of the supervisor");
  app->add_flag("--reduce", args->reduce,
                "Write a control-equivalent reduced supervisor (see des reduce); after --minimize");
  add_max_states_option(*app, args->max_states, "Stop (exit 3) beyond this many product states");
  add_naming_option(*app, args->names);
  add_format_option(*app, args->format, Stdio::input_and_output);
  return {app, [args] { return run_synth(*args); }};
}

}  // namespace des::cli
