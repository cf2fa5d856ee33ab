// des synth: supervisor synthesis from plant and specification files or a problem file.

#include <algorithm>
#include <cctype>
#include <iostream>
#include <memory>
#include <optional>

#include "command.h"
#include "des/io/automaton_io.h"
#include "des/io/dot_format.h"
#include "des/io/guards_format.h"
#include "des/io/synthesis_problem.h"
#include "des/support/error.h"
#include "des/support/output_directory.h"
#include "des/synthesis/control_data.h"
#include "des/synthesis/synthesis_request.h"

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
  /// Exactly these events controllable, as --controllable or the problem file says.
  std::optional<std::vector<std::string>> controllable;
};

Problem read_problem(const SynthArgs& args) {
  Problem problem;
  std::vector<Automaton>& plants = problem.plants;
  std::vector<Automaton>& specs = problem.specs;
  std::vector<ForbiddenStates>& forbidden = problem.forbidden;
  std::optional<std::vector<std::string>>& controllable = problem.controllable;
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

// The request of the arguments and the problem file together.
SynthesisRequest synthesis_request(const SynthArgs& args, const Problem& problem) {
  SynthesisRequest request;
  request.plants = pointers(problem.plants);
  request.specs = pointers(problem.specs);
  request.forbidden = problem.forbidden;
  request.events = event_overrides({}, args.observable_option->count() > 0 ? &args.observable : nullptr);
  request.events.controllable = problem.controllable;
  request.closed = problem.closed;
  if (!args.observation.empty())
    request.observation = args.observation == "normal" ? Observation::normal : Observation::relative;
  request.modular = args.modular;
  request.threads = args.threads;
  request.minimize = problem.minimize;
  request.reduce = args.reduce;
  request.max_states = problem.max_states;
  request.engine = engine_choice(args.engine);
  request.guards = !args.guards.empty() || !args.guards_dot.empty();
  // The supervisor as an automaton is wanted unless only guards or statistics are.
  request.automaton = !args.output.empty() || !args.dot.empty() || args.reduce ||
                      problem.minimize || (!args.stats && !request.guards);
  request.plant_size = args.stats;
  request.naming = parse_naming(args.names);
  return request;
}

// Prints --stats: the library's statistics with this process's times and memory.
void print_stats(nlohmann::json stats, double synthesis_ms, const Stopwatch& clock) {
  stats["synthesis_ms"] = synthesis_ms;
  stats["time_ms"] = clock.elapsed_ms();
  stats["peak_rss_mib"] = peak_rss_mib();
  std::cout << stats.dump() << '\n';
}

void say_engine_note(const std::string& command, const std::string& note) {
  if (!note.empty()) std::cerr << "des: " << command << ": " << note << '\n';
}

const char* const kManifest = "modular.json";

int run_modular(const SynthArgs& args, const Problem& problem, const Stopwatch& clock) {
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

  SynthesisRequest request = synthesis_request(args, problem);
  double synthesis_ms = 0;
  request.locals_made = [&] { synthesis_ms = clock.elapsed_ms(); };
  const SynthesisResult result = synthesize(request);
  say_engine_note("synth --modular", result.engine_note);
  const std::vector<LocalSupervisor>& locals = result.locals;
  const NonconflictResult& verdict = result.nonconflict;
  const char* verdict_name = conflict_verdict_name(verdict.verdict);

  std::vector<std::string> used{kManifest}, files;
  const std::string extension = "." + (args.format.empty() ? std::string("json") : args.format);
  for (std::size_t s = 0; s < locals.size(); ++s) {
    files.push_back(file_stem(problem.specs[s].name(), s, used) + extension);
    write_result(output.stage(files.back()), locals[s].supervisor, {}, args.format);
    if (locals[s].supervisor.num_states() == 0)
      std::cerr << "des: warning: the local supervisor of '" << problem.specs[s].name()
                << "' is empty\n";
  }
  output.commit({{"supervisors", local_supervisors_json(result, request, files)},
                 {"nonconflict", verdict_name}});  // adds "files"

  const nlohmann::json stats = to_json(result, request);
  if (args.stats) print_stats(stats, synthesis_ms, clock);
  if (verdict.verdict == ConflictVerdict::unknown) {
    std::cerr << "des: stopped: the nonconflict of the local supervisors is undecided: "
              << verdict.detail.explanation << '\n';
    return kResourceLimit;
  }
  if (verdict.verdict == ConflictVerdict::conflicting) {
    std::cerr << "des: the local supervisors conflict, so together they are not optimal: "
              << verdict.detail.explanation;
    const nlohmann::json& subset = stats.at("conflicting_subset");
    if (!subset.empty()) {
      std::cerr << "; conflicting subset:";
      for (std::size_t k = 0; k < subset.size(); ++k)
        std::cerr << (k ? ", " : " ") << subset[k].get<std::string>();
    }
    std::cerr << '\n';
    return kPropertyFails;
  }
  return kSuccess;
}

int run_synth(const SynthArgs& args) {
  const Stopwatch clock;
  const Problem problem = read_problem(args);
  const bool wants_guards = !args.guards.empty() || !args.guards_dot.empty();
  if (!args.observation.empty()) {
    if (args.modular || wants_guards || args.engine.engine != "explicit")
      throw InputError("--observation", "", "synthesis under partial observation is explicit and "
                                             "monolithic; not with --modular, --engine or --guards");
    if (!problem.forbidden.empty())
      throw InputError(args.problem, "/forbidden", "forbidden states are not supported with --observation");
  }
  if (args.observable_option->count() > 0 && args.observation.empty())
    throw InputError("--observable", "", "applies to --observation normal|relative");
  if (args.modular) {
    if (wants_guards)
      throw InputError("--modular", "", "local supervisors come from the explicit engine; not with "
                                        "--guards");
    return run_modular(args, problem, clock);
  }
  if (wants_guards && args.engine.engine == "explicit")
    throw InputError("--guards", "", "guards come from the symbolic engine: add --engine symbolic");
  const SynthesisRequest request = synthesis_request(args, problem);
  SynthesisResult result = synthesize(request);
  say_engine_note("synth", result.engine_note);
  std::optional<Automaton>& supervisor = result.supervisor;
  if (result.empty)
    std::cerr << "des: warning: the supervisor is empty: no controllable, nonblocking behaviour "
                 "satisfies the specification\n";

  // Everything that can fail is done before the first output, so that a failing command
  // writes nothing.
  std::optional<ControlData> disabled;
  if (!args.dot.empty() && result.reduction) {
    // A reduced supervisor executes strings the plant cannot, which condat refuses; the
    // reduction knows what each of its states disables.
    disabled.emplace();
    for (const std::vector<EventId>& events : result.reduction->disabled) {
      std::vector<EventId>& kept = disabled->disabled.emplace_back();
      for (EventId e : events)
        if (supervisor->alphabet()[e].controllable()) kept.push_back(e);
    }
  } else if (!args.dot.empty()) {
    // Plant events the inputs declare controllable are what condat may report disabled.
    const Alphabet& alphabet = result.alphabet;
    std::vector<Automaton> controlled_plants(problem.plants);
    for (Automaton& p : controlled_plants)
      for (EventId e = 0; e < p.alphabet().size(); ++e)
        p.alphabet()[e].control = alphabet[alphabet.find(p.alphabet()[e].name)].control;
    disabled = control_data(pointers(controlled_plants), *supervisor, problem.max_states);
  }
  nlohmann::json stats;
  double synthesis_ms = 0;
  if (args.stats) {
    stats = to_json(result, request);
    synthesis_ms = clock.elapsed_ms();
  }

  if (!args.output.empty()) write_result(args.output, *supervisor, {}, args.format);
  if (disabled) {
    DotOptions dot;
    dot.disabled = &disabled->disabled;
    write_file_atomically(args.dot, [&](std::ostream& out) { write_dot(out, *supervisor, dot); });
  }
  std::vector<const Automaton*> components = request.plants;
  components.insert(components.end(), request.specs.begin(), request.specs.end());
  if (!args.guards.empty())
    write_file_atomically(args.guards, [&](std::ostream& out) {
      write_guards_json(out, result.symbolic->supervisor, components);
    });
  if (!args.guards_dot.empty())
    write_file_atomically(args.guards_dot, [&](std::ostream& out) {
      write_guards_dot(out, result.symbolic->supervisor);
    });
  if (args.stats)
    print_stats(std::move(stats), synthesis_ms, clock);
  else if (args.output.empty() && supervisor)
    write_result(kStdio, *supervisor, {}, args.format);
  return kSuccess;
}

}  // namespace

Subcommand add_synth(CLI::App& parent) {
  auto args = std::make_shared<SynthArgs>();
  CLI::App* app = parent.add_subcommand(
      "synth", "Supremal controllable and nonblocking supervisor (Wonham & Ramadge)");
  app->add_option("problem", args->problem, "Synthesis problem file (.json)")->check(CLI::ExistingFile);
  add_list_option(*app, "--plant", args->plants,
                  "Plant components (.json, .gen, .ads or .fsm; - for stdin), composed; comma-separated, "
                  "repeatable")
      ->check(input_file());
  add_list_option(*app, "--spec", args->specs,
                  "Specification components (.json, .gen, .ads or .fsm; - for stdin), composed; "
                  "comma-separated, repeatable")
      ->check(input_file());
  add_list_option(*app, "--controllable", args->controllable,
                  "Exactly these events are controllable (comma-separated, repeatable)");
  app->add_option("-o,--output", args->output, "Supervisor file (.json, .gen, .ads, .fsm or .dot; - for stdout); with --modular, a directory");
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
