// des synth: supervisor synthesis from plant and specification files or a problem file.

#include <algorithm>
#include <cctype>
#include <iterator>
#include <iostream>
#include <memory>
#include <optional>

#include "command.h"
#include "des/io/automaton_io.h"
#include "des/io/dot_format.h"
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
SynthesisProblem read_problem(const SynthArgs& args) {
  SynthesisProblem problem;
  if (!args.problem.empty()) {
    problem = read_synthesis_problem_file(args.problem);
    for (std::size_t i = 0; i < problem.plants.size(); ++i)
      warn_if_no_initial_state(problem.plants[i], args.problem + ": /plant/" + std::to_string(i));
    for (std::size_t i = 0; i < problem.specs.size(); ++i)
      warn_if_no_initial_state(problem.specs[i], args.problem + ": /spec/" + std::to_string(i));
  }
  std::vector<std::string> paths = args.plants;
  paths.insert(paths.end(), args.specs.begin(), args.specs.end());
  std::vector<Automaton> components = read_automata(paths, args.format);
  std::vector<Automaton> specs(std::make_move_iterator(components.begin() + args.plants.size()),
                               std::make_move_iterator(components.end()));
  components.resize(args.plants.size());
  add_components(problem, std::move(components), std::move(specs), args.problem);
  if (problem.plants.empty())
    throw InputError("des synth", "", "no plant: give --plant FILE,... or a problem file");
  if (!args.controllable.empty()) problem.controllable = args.controllable;
  problem.closed |= args.closed;
  problem.minimize |= args.minimize;
  if (args.max_states != 0) problem.max_states = args.max_states;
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
SynthesisRequest synthesis_request(const SynthArgs& args, const SynthesisProblem& problem) {
  SynthesisRequest request = des::synthesis_request(problem);
  request.events = event_overrides({}, args.observable_option->count() > 0 ? &args.observable : nullptr);
  request.events.controllable = problem.controllable;
  if (!args.observation.empty())
    request.observation = args.observation == "normal" ? Observation::normal : Observation::relative;
  request.modular = args.modular;
  request.threads = args.threads;
  request.reduce = args.reduce;
  request.engine = engine_choice(args.engine);
  request.guards = !args.guards.empty() || !args.guards_dot.empty();
  // The supervisor as an automaton is wanted unless only guards or statistics are.
  request.automaton = !args.output.empty() || !args.dot.empty() || args.reduce ||
                      problem.minimize || (!args.stats && !request.guards);
  request.plant_size = args.stats;
  request.naming = parse_naming(args.names);
  request.names = {"--observation", "--observable", "--guards", "--modular", "--closed", "--reduce",
                   "--spec FILE,...", "--engine", "--engine symbolic", args.problem};
  return request;
}

void say_engine_note(const std::string& command, const std::string& note) {
  if (!note.empty()) std::cerr << "des: " << command << ": " << note << '\n';
}

const char* const kManifest = "modular.json";

int run_modular(const SynthArgs& args, const SynthesisProblem& problem, const Stopwatch& clock) {
  if (args.output.empty() || args.output == kStdio)
    throw InputError("--modular", "", "needs -o DIR, the directory of the local supervisors");
  if (!args.dot.empty())
    throw InputError("--modular", "", "--dot draws one supervisor; not with --modular");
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
  if (args.stats) print_stats_line(stats, clock, "synthesis_ms", synthesis_ms);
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
  const SynthesisProblem problem = read_problem(args);
  if (args.modular) return run_modular(args, problem, clock);
  const SynthesisRequest request = synthesis_request(args, problem);
  SynthesisResult result = synthesize(request);
  say_engine_note("synth", result.engine_note);
  const std::optional<Automaton>& supervisor = result.supervisor;
  if (result.empty)
    std::cerr << "des: warning: the supervisor is empty: no controllable, nonblocking behaviour "
                 "satisfies the specification\n";

  // Everything that can fail is done before the first output, so that a failing command
  // writes nothing.
  std::optional<ControlData> disabled;
  if (!args.dot.empty()) disabled = supervisor_control_data(result, request);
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
  if (!args.guards.empty())
    write_file_atomically(args.guards, [&](std::ostream& out) { write_supervisor_guards(out, result, request); });
  if (!args.guards_dot.empty())
    write_file_atomically(args.guards_dot,
                          [&](std::ostream& out) { write_supervisor_guards_dot(out, result); });
  if (args.stats)
    print_stats_line(std::move(stats), clock, "synthesis_ms", synthesis_ms);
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
