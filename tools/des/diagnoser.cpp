// des diagnoser: the diagnoser of an automaton for its fault classes, as an automaton whose
// states are named by their (state, label) pairs, with its report and --stats.

#include <iostream>
#include <memory>

#include "command.h"
#include "des/checks/diagnoser.h"
#include "des/support/error.h"

namespace des::cli {

namespace {

struct DiagnoserArgs {
  std::string input, output, report, format;
  std::vector<std::string> faults, observable;
  CLI::Option* observable_option = nullptr;
  std::size_t max_states = 0;
  bool stats = false;
};

int run_diagnoser(const DiagnoserArgs& args) {
  const Stopwatch clock;
  const bool automaton_to_stdout = args.output == kStdio || (args.output.empty() && !args.stats);
  if (args.report == kStdio && (automaton_to_stdout || args.stats))
    throw InputError("--report", "",
                     "standard output takes the diagnoser or --stats; give --report FILE");
  const Automaton input = read_automata({args.input}, args.format).front();
  DiagnoserRequest request;
  request.automaton = &input;
  request.faults = parse_fault_classes(args.faults, "--fault");
  request.fault_source = "--fault";
  request.events = event_overrides({}, args.observable_option->count() > 0 ? &args.observable : nullptr);
  request.max_states = args.max_states;
  const DiagnoserResult result = build_diagnoser(request);
  const double diagnoser_ms = clock.elapsed_ms();
  if (automaton_to_stdout)
    write_result(kStdio, result.diagnoser, {}, args.format);
  else if (!args.output.empty())
    write_result(args.output, result.diagnoser, {}, args.format);
  if (!args.report.empty()) {
    const nlohmann::json report = to_json(result);
    if (args.report == kStdio)
      std::cout << report.dump(1) << '\n';
    else
      write_file_atomically(args.report, [&](std::ostream& out) { out << report.dump(1) << '\n'; });
  }
  if (args.stats) {
    print_stats_line(stats_json(result), clock, "diagnoser_ms", diagnoser_ms);
  }
  return kSuccess;
}

}  // namespace

Subcommand add_diagnoser(CLI::App& parent) {
  auto args = std::make_shared<DiagnoserArgs>();
  CLI::App* app = parent.add_subcommand(
      "diagnoser", "Diagnoser of the fault classes (observer of the fault-labelled automaton)");
  app->add_option("input", args->input, "Automaton (.json or .gen; - for stdin)")->required()->check(input_file());
  app->add_option("--fault", args->faults, "A fault class: NAME=f1,f2 or f1,f2 (repeatable, one class each)")
      ->required()
      ->allow_extra_args(false);
  args->observable_option = add_list_option(
      *app, "--observable", args->observable,
      "Exactly these events are observable (comma-separated, repeatable; empty: none)");
  app->add_option("-o,--output", args->output,
                  "Diagnoser file (.json, .gen, .dot; - for stdout); default stdout, unless --stats");
  app->add_option("--report", args->report,
                  "Write the diagnosis of each diagnoser state as JSON to this file (- for stdout "
                  "when -o names a file and there is no --stats)");
  app->add_flag("--stats", args->stats, "Print one JSON line of sizes, time and memory to stdout");
  add_max_states_option(*app, args->max_states,
                        "Stop (exit 3) beyond this many labelled states or diagnoser states");
  add_format_option(*app, args->format, Stdio::input_and_output);
  return {app, [args] { return run_diagnoser(*args); }};
}

}  // namespace des::cli
