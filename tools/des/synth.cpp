// des synth: supervisor synthesis from plant and specification files or a problem file.

#include <algorithm>
#include <cctype>
#include <iostream>
#include <memory>
#include <optional>

#include "command.h"
#include "des/checks/nonconflict.h"
#include "des/io/automaton_io.h"
#include "des/io/dot_format.h"
#include "des/io/guards_format.h"
#include "des/io/synthesis_problem.h"
#include "des/operations/minimize.h"
#include "des/operations/synchronous_product.h"
#include "des/support/error.h"
#include "des/support/output_directory.h"
#include "des/symbolic/symbolic_supcon.h"
#include "des/synthesis/control_data.h"
#include "des/synthesis/modular_synthesis.h"
#include "des/synthesis/observation_synthesis.h"
#include "des/synthesis/supcon.h"
#include "des/synthesis/supervisor_reduction.h"

namespace des::cli {

namespace {

struct SynthArgs {
  std::string problem;
  std::vector<std::string> plants, specs, controllable;
  std::string output, dot, names = "auto", format, guards, guards_dot, observation;
  std::vector<std::string> observable;
  CLI::Option* observable_option = nullptr;
  EngineSettings engine;
  bool stats = false, closed = false, minimize = false, reduce = false, modular = false;
  unsigned threads = 1;
  std::size_t max_states = 0;
};

// The synthesis problem as the arguments and the problem file give it together.
struct Problem {
  std::vector<Automaton> plants, specs;
  std::vector<ForbiddenStates> forbidden;
  bool closed = false, minimize = false;
  std::size_t max_states = 0;
  Alphabet alphabet;  // the union, with the controllability the inputs declare
};

Problem read_problem(const SynthArgs& args) {
  Problem problem;
  std::vector<Automaton>& plants = problem.plants;
  std::vector<Automaton>& specs = problem.specs;
  std::vector<ForbiddenStates>& forbidden = problem.forbidden;
  std::optional<std::vector<std::string>> controllable;
  problem.closed = args.closed;
  problem.minimize = args.minimize;
  problem.max_states = args.max_states;
  if (!args.problem.empty()) {
    SynthesisProblem file = read_synthesis_problem_file(args.problem);
    for (std::size_t i = 0; i < file.plants.size(); ++i)
      warn_if_no_initial_state(file.plants[i], args.problem + ": /plant/" + std::to_string(i));
    for (std::size_t i = 0; i < file.specs.size(); ++i)
      warn_if_no_initial_state(file.specs[i], args.problem + ": /spec/" + std::to_string(i));
    plants = std::move(file.plants);
    specs = std::move(file.specs);
    controllable = std::move(file.controllable);
    forbidden = std::move(file.forbidden);
    problem.closed |= file.closed;
    problem.minimize |= file.minimize;
    if (problem.max_states == 0) problem.max_states = file.max_states;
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

  std::vector<const Automaton*> all = pointers(plants);
  for (const Automaton& spec : specs) all.push_back(&spec);
  problem.alphabet = union_alphabet(all);
  if (controllable) set_controllable(problem.alphabet, *controllable);

  // The problem's patterns name its own components; a --plant component of one of those
  // names would make the pattern ambiguous.
  for (std::size_t i = 0; i < forbidden.size(); ++i)
    for (const auto& component_state : forbidden[i])
      for (std::size_t c = problem_plants; c < plants.size(); ++c)
        if (plants[c].name() == plants[component_state.first].name())
          throw InputError(args.problem, "/forbidden/" + std::to_string(i),
                           "two plant components are named '" + plants[c].name() + "'");
  return problem;
}

// A file name from a specification's name: characters outside [A-Za-z0-9_.-] become
// '_', and a repeated name gets a suffix, so that every local supervisor has its file.
std::string file_stem(const std::string& name, std::size_t index, std::vector<std::string>& used) {
  std::string stem = name.empty() ? "spec" + std::to_string(index) : name;
  for (char& c : stem)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-')) c = '_';
  if (stem.front() == '.') stem.front() = '_';
  std::string unique = stem;
  for (int n = 2; std::find(used.begin(), used.end(), unique) != used.end(); ++n)
    unique = stem + "-" + std::to_string(n);
  used.push_back(unique);
  return unique;
}

const char* const kManifest = "modular.json";

int run_modular(const SynthArgs& args, Problem& problem, const Stopwatch& clock) {
  if (args.output.empty() || args.output == kStdio)
    throw InputError("--modular", "", "needs -o DIR, the directory of the local supervisors");
  if (args.reduce || !args.dot.empty())
    throw InputError("--modular", "", "--reduce and --dot apply to one supervisor; not with --modular");
  if (problem.closed)
    throw InputError("--modular", "", "the local supervisors are nonblocking ones; not with --closed");
  if (!problem.forbidden.empty())
    throw InputError(args.problem, "/forbidden", "forbidden states need the monolithic des synth");
  if (problem.specs.empty())
    throw InputError("--modular", "", "no specification: give --spec FILE,... or a problem file");
  // Checked now, written after the synthesis and the check: a run that stops creates nothing.
  OutputDirectory output(args.output, OutputOwnership::manifest(kManifest));

  ModularOptions options;
  options.max_states = problem.max_states;
  options.naming = parse_naming(args.names);
  options.alphabet = &problem.alphabet;
  options.threads = args.threads;
  std::vector<LocalSupervisor> locals =
      modular_supcon(pointers(problem.plants), pointers(problem.specs), options);
  if (problem.minimize)
    for (LocalSupervisor& local : locals)
      if (local.supervisor.num_states() > 0) {
        std::string name = local.supervisor.name();
        local.supervisor = minimize(local.supervisor);
        local.supervisor.set_name(std::move(name));
      }
  const double synthesis_ms = clock.elapsed_ms();

  // Jointly optimal iff nonconflicting (de Queiroz & Cury 2000): the whole plant with
  // every local supervisor must be nonblocking.
  std::vector<const Automaton*> closed_loop = pointers(problem.plants);
  for (const LocalSupervisor& local : locals) closed_loop.push_back(&local.supervisor);
  NonconflictOptions check;
  check.max_states = problem.max_states;
  // --engine picks the check's engine only: the local supervisors are explicit ones.
  // Symbolic (or auto on a large product) decides on BDDs first; otherwise the symbolic
  // step still decides what the explicit and compositional checks leave open.
  const EngineChoice engine = engine_choice(args.engine);
  std::string note;
  if (use_symbolic(engine.engine, closed_loop, &note))
    check.engines = NonconflictEngines::symbolic_first;
  if (!note.empty()) std::cerr << "des: synth --modular: " << note << '\n';
  check.symbolic = engine.symbolic;
  const NonconflictResult verdict = check_nonconflict(closed_loop, check);
  const auto component_name = [&](std::size_t i) {
    return i < problem.plants.size()
               ? "plant " + problem.plants[i].name()
               : "supervisor " + problem.specs[locals[i - problem.plants.size()].spec].name();
  };
  const char* verdict_name = verdict.verdict == ConflictVerdict::nonconflicting ? "nonconflicting"
                             : verdict.verdict == ConflictVerdict::conflicting  ? "conflicting"
                                                                                : "unknown";

  nlohmann::json manifest = {{"supervisors", nlohmann::json::array()},
                             {"nonconflict", verdict_name}};
  std::vector<std::string> used{kManifest};
  const std::string extension = args.format == "gen" ? ".gen" : ".json";
  for (std::size_t s = 0; s < locals.size(); ++s) {
    const LocalSupervisor& local = locals[s];
    const std::string file = file_stem(problem.specs[s].name(), s, used) + extension;
    nlohmann::json plants = nlohmann::json::array();
    for (std::size_t p : local.plants) plants.push_back(problem.plants[p].name());
    manifest["supervisors"].push_back({{"spec", problem.specs[s].name()},
                                       {"file", file},
                                       {"plants", plants},
                                       {"states", local.supervisor.num_states()},
                                       {"transitions", local.supervisor.num_transitions()},
                                       {"product_states", local.stats.product_states}});
    write_result(output.stage(file), local.supervisor, {}, args.format);
    if (local.supervisor.num_states() == 0)
      std::cerr << "des: warning: the local supervisor of '" << problem.specs[s].name()
                << "' is empty\n";
  }
  output.commit(manifest);  // adds "files"

  std::vector<std::string> subset;
  for (std::size_t i : verdict.subset) subset.push_back(component_name(i));
  if (args.stats) {
    nlohmann::json stats = {{"supervisors", locals.size()},
                            {"local_states", nlohmann::json::array()},
                            {"nonconflict", verdict_name},
                            {"nonconflict_method", verdict.method},
                            {"largest_check_product", verdict.largest_product},
                            {"bdd_nodes_peak", verdict.bdd_nodes_peak},
                            {"synthesis_ms", synthesis_ms}};
    for (const LocalSupervisor& local : locals)
      stats["local_states"].push_back(local.supervisor.num_states());
    if (verdict.verdict == ConflictVerdict::conflicting) {
      stats["witness"] =
          verdict.witness_known ? nlohmann::json(verdict.detail.witness) : nlohmann::json();
      stats["conflicting_subset"] = subset;
    }
    stats["time_ms"] = clock.elapsed_ms();
    stats["peak_rss_mib"] = peak_rss_mib();
    std::cout << stats.dump() << '\n';
  }
  if (verdict.verdict == ConflictVerdict::unknown) {
    std::cerr << "des: stopped: the nonconflict of the local supervisors is undecided: "
              << verdict.detail.explanation << '\n';
    return kResourceLimit;
  }
  if (verdict.verdict == ConflictVerdict::conflicting) {
    std::cerr << "des: the local supervisors conflict, so together they are not optimal: "
              << verdict.detail.explanation;
    if (!subset.empty()) {
      std::cerr << "; conflicting subset:";
      for (std::size_t k = 0; k < subset.size(); ++k) std::cerr << (k ? ", " : " ") << subset[k];
    }
    std::cerr << '\n';
    return kPropertyFails;
  }
  return kSuccess;
}

// With the symbolic engine, -o writes the supervisor as an automaton only up to this many
// states when --max-states does not say.
constexpr std::size_t kDefaultExplicitStates = 10000000;
// --engine auto runs the explicit engine up to this many product states.
constexpr std::size_t kAutoExplicitStates = 4096;

int run_synth(const SynthArgs& args) {
  const Stopwatch clock;
  Problem problem = read_problem(args);
  const bool wants_guards = !args.guards.empty() || !args.guards_dot.empty();
  if (!args.observation.empty()) {
    if (args.modular || wants_guards || args.engine.engine != "explicit")
      throw InputError("--observation", "", "synthesis under partial observation is explicit and "
                                             "monolithic; not with --modular, --engine or --guards");
    if (!problem.forbidden.empty())
      throw InputError(args.problem, "/forbidden", "forbidden states are not supported with --observation");
  }
  if (args.observable_option->count() > 0) {
    if (args.observation.empty())
      throw InputError("--observable", "", "applies to --observation normal|relative");
    set_observable(problem.alphabet, args.observable);
  }
  if (args.modular) {
    if (wants_guards)
      throw InputError("--modular", "", "local supervisors come from the explicit engine; not with "
                                        "--guards");
    return run_modular(args, problem, clock);
  }
  if (wants_guards && args.engine.engine == "explicit")
    throw InputError("--guards", "", "guards come from the symbolic engine: add --engine symbolic");
  const std::vector<const Automaton*> plant_ptrs = pointers(problem.plants),
                                      spec_ptrs = pointers(problem.specs);
  std::vector<const Automaton*> components = plant_ptrs;
  components.insert(components.end(), spec_ptrs.begin(), spec_ptrs.end());
  const bool closed = problem.closed, minimize_result = problem.minimize;
  const std::size_t max_states = problem.max_states;
  Alphabet& alphabet = problem.alphabet;
  // The supervisor as an automaton is wanted unless only guards or statistics are.
  const bool needs_automaton = !args.output.empty() || !args.dot.empty() || args.reduce ||
                               minimize_result || (!args.stats && !wants_guards);

  std::optional<SupconResult> explicit_result;
  std::optional<SymbolicSupconResult> symbolic_result;
  std::optional<ObservationSynthesisResult> observed_result;
  std::optional<Automaton> supervisor;
  bool symbolic = wants_guards || args.engine.engine == "symbolic";
  if (!args.observation.empty()) {
    ObservationSynthesisOptions options;
    options.observation = args.observation == "normal" ? Observation::normal : Observation::relative;
    options.prefix_closed = closed;
    options.max_states = max_states;
    options.naming = parse_naming(args.names);
    options.alphabet = &alphabet;
    observed_result = supcon_observed(plant_ptrs, spec_ptrs, options);
    supervisor = std::move(observed_result->supervisor);
  } else if (!symbolic) {
    SupconOptions options;
    options.prefix_closed = closed;
    options.max_states = max_states;
    options.naming = parse_naming(args.names);
    options.alphabet = &alphabet;
    options.forbidden = problem.forbidden;
    // auto: the explicit engine while the product stays small, where it is the faster
    // one (docs/benchmarks.md, crossover); beyond that the symbolic engine starts over.
    const bool trial = args.engine.engine == "auto" && (max_states == 0 || max_states > kAutoExplicitStates);
    if (trial) options.max_states = kAutoExplicitStates;
    try {
      explicit_result = supcon(plant_ptrs, spec_ptrs, options);
      supervisor = std::move(explicit_result->supervisor);
    } catch (const ResourceLimit&) {
      if (!trial) throw;
      std::cerr << "des: synth: the product passed " << kAutoExplicitStates
                << " states: the symbolic engine takes over\n";
      symbolic = true;
    }
  }
  if (symbolic) {
    SymbolicSupconOptions options;
    options.prefix_closed = closed;
    options.alphabet = &alphabet;
    options.forbidden = std::move(problem.forbidden);
    options.engine = engine_choice(args.engine).symbolic;
    options.naming = parse_naming(args.names);
    const std::size_t limit = max_states != 0 ? max_states : kDefaultExplicitStates;
    options.explicit_states = needs_automaton ? limit : 0;
    symbolic_result = symbolic_supcon(plant_ptrs, spec_ptrs, options);
    if (needs_automaton && !symbolic_result->explicit_supervisor)
      throw ResourceLimit("the supervisor has " + symbolic_result->stats.states +
                          " states, more than the " + std::to_string(limit) +
                          " that --max-states allows as an automaton: write it as guards with "
                          "--guards FILE (and no -o)");
    if (needs_automaton) supervisor = std::move(*symbolic_result->explicit_supervisor);
  }
  if (minimize_result && supervisor && supervisor->num_states() > 0) {
    std::string name = supervisor->name();
    supervisor = minimize(*supervisor);
    supervisor->set_name(std::move(name));
  }
  std::optional<ReductionResult> reduced;
  if (args.reduce) {
    ReductionOptions reduction;
    reduction.max_states = max_states;
    reduction.alphabet = &alphabet;
    reduced = reduce_supervisor(plant_ptrs, *supervisor, reduction);
    std::swap(*supervisor, reduced->supervisor);  // the original stays for --stats
  }
  if (symbolic ? symbolic_result->empty : supervisor->num_states() == 0)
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
        if (supervisor->alphabet()[e].controllable()) kept.push_back(e);
    }
  } else if (!args.dot.empty()) {
    // Plant events the inputs declare controllable are what condat may report disabled.
    std::vector<Automaton> controlled_plants(problem.plants);
    for (Automaton& p : controlled_plants)
      for (EventId e = 0; e < p.alphabet().size(); ++e)
        p.alphabet()[e].control = alphabet[alphabet.find(p.alphabet()[e].name)].control;
    disabled = control_data(pointers(controlled_plants), *supervisor, max_states);
  }
  nlohmann::json stats;
  if (args.stats) {
    if (symbolic) {
      const SymbolicSupconStats& s = symbolic_result->stats;
      const SymbolicProductSize plant_size = symbolic_product_size(plant_ptrs, engine_choice(args.engine).symbolic);
      stats = {{"plant_states", count_json(plant_size.states)},
               {"plant_transitions", count_json(plant_size.transitions)},
               {"product_states", count_json(s.product_states)},
               {"product_transitions", count_json(s.product_transitions)},
               {"bad_states", count_json(s.bad_states)},
               {"states", supervisor ? nlohmann::json(supervisor->num_states()) : count_json(s.states)},
               {"transitions", supervisor ? nlohmann::json(supervisor->num_transitions()) : count_json(s.transitions)},
               {"marked", supervisor ? nlohmann::json(supervisor->num_marked()) : count_json(s.marked)},
               {"rounds", s.rounds},
               {"engine", "symbolic"},
               {"reachable_states", count_json(s.product_states)},
               {"supervisor_states", count_json(s.states)},
               {"bdd_nodes_peak", s.bdd_nodes_peak},
               {"bdd_vars", s.bdd_vars},
               {"guard_nodes", s.guard_nodes}};
      nlohmann::json& order = stats["bdd_order"] = nlohmann::json::array();
      for (std::size_t c : s.order) order.push_back(components[c]->name());
    } else if (observed_result) {
      const ObservationSynthesisStats& s = observed_result->stats;
      stats = {{"plant_states", s.plant_states},
               {"product_states", s.product_states},
               {"observer_states", s.observer_states},
               {"estimate_states", s.estimate_states},
               {"states", supervisor->num_states()},
               {"transitions", supervisor->num_transitions()},
               {"marked", supervisor->num_marked()},
               {"rounds", s.rounds},
               {"engine", "explicit"},
               {"observation", args.observation},
               {"supervisor_states", (reduced ? reduced->supervisor : *supervisor).num_states()}};
    } else {
      const SupconStats& s = explicit_result->stats;
      const ProductSize plant_size = product_size(plant_ptrs, max_states);
      stats = {{"plant_states", plant_size.states},
               {"plant_transitions", plant_size.transitions},
               {"product_states", s.product_states},
               {"product_transitions", s.product_transitions},
               {"bad_states", s.bad_states},
               {"states", supervisor->num_states()},
               {"transitions", supervisor->num_transitions()},
               {"marked", supervisor->num_marked()},
               {"rounds", s.rounds},
               {"engine", "explicit"},
               {"reachable_states", s.product_states},
               {"supervisor_states", (reduced ? reduced->supervisor : *supervisor).num_states()}};
    }
    if (reduced) stats["unreduced_states"] = reduced->supervisor.num_states();
    stats["synthesis_ms"] = clock.elapsed_ms();
  }

  if (!args.output.empty()) write_result(args.output, *supervisor, {}, args.format);
  if (disabled) {
    DotOptions dot;
    dot.disabled = &disabled->disabled;
    write_file_atomically(args.dot, [&](std::ostream& out) { write_dot(out, *supervisor, dot); });
  }
  if (!args.guards.empty())
    write_file_atomically(args.guards, [&](std::ostream& out) {
      write_guards_json(out, symbolic_result->supervisor, components);
    });
  if (!args.guards_dot.empty())
    write_file_atomically(args.guards_dot, [&](std::ostream& out) {
      write_guards_dot(out, symbolic_result->supervisor);
    });
  if (args.stats) {
    stats["time_ms"] = clock.elapsed_ms();
    stats["peak_rss_mib"] = peak_rss_mib();
    std::cout << stats.dump() << '\n';
  } else if (args.output.empty() && supervisor) {
    write_result(kStdio, *supervisor, {}, args.format);
  }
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
  app->add_option("-o,--output", args->output, "Supervisor file (.json, .gen or .dot; - for stdout); with --modular, a directory");
  app->add_option("--dot", args->dot, "Also write the supervisor as Graphviz DOT, with disabled events");
  app->add_flag("--stats", args->stats, "Print one JSON line of sizes, time and memory to stdout");
  app->add_flag("--closed", args->closed, "Prefix-closed variant: controllable, blocking allowed");
  app->add_flag("--minimize", args->minimize, "Write the minimal automaton of the supervisor");
  app->add_flag("--reduce", args->reduce,
                "Write a control-equivalent reduced supervisor (see des reduce); after --minimize");
  add_max_states_option(*app, args->max_states,
                        "Stop (exit 3) beyond this many product states; with the symbolic engine, "
                        "beyond this many supervisor states in an automaton (default 10^7)");
  app->add_flag("--modular", args->modular,
                "Local modular synthesis: one supervisor per spec over the plants sharing its "
                "events, written to -o DIR, then a nonconflict check (exit 1 on conflict)");
  app->add_option("--threads", args->threads, "Worker threads of --modular (0: one per core)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  add_engine_options(*app, args->engine);
  app->add_option("--observation", args->observation,
                  "Partial observation: the supremal controllable and normal (normal) or "
                  "relatively observable (relative) sublanguage, nonblocking unless --closed")
      ->check(CLI::IsMember({"normal", "relative"}));
  args->observable_option = add_list_option(
      *app, "--observable", args->observable,
      "With --observation: exactly these events are observable (comma-separated, repeatable; "
      "empty: none); else the events' observable attribute");
  app->add_option("--guards", args->guards,
                  "Symbolic engine: write the supervisor as control data, per controllable event "
                  "the guard BDD over the components' state bits (JSON; docs/formats.md)");
  app->add_option("--guards-dot", args->guards_dot, "Symbolic engine: the guard BDDs as Graphviz DOT");
  add_naming_option(*app, args->names);
  add_format_option(*app, args->format, Stdio::input_and_output);
  return {app, [args] { return run_synth(*args); }};
}

}  // namespace des::cli
