// des observer: the kept events extended until the projection onto them is an observer
// (the library's extend_to_observer). Prints one JSON line; -o writes the projection.

#include <iostream>
#include <memory>

#include "command.h"
#include "des/operations/observer_extension.h"
#include "des/support/error.h"

namespace des::cli {

namespace {

struct ObserverArgs {
  std::string input, output, format;
  std::vector<std::string> keep;
  std::size_t max_states = 0;
  bool closed_only = false, stats = false;
};

int run_observer(const ObserverArgs& args) {
  const Stopwatch clock;
  // Standard output carries the report line, so the projection needs a file of its own.
  if (args.output == kStdio)
    throw InputError("-o", "", "the projection needs a file: standard output carries the report");
  const Automaton input = read_automata({args.input}, args.format).front();
  ObserverExtensionRequest request;
  request.automaton = &input;
  request.keep = args.keep;
  request.keep_source = "--keep";
  request.language = args.closed_only ? ObserverLanguage::closed : ObserverLanguage::marked;
  request.max_states = args.max_states;
  const ObserverExtension extension = extend_to_observer(request);
  if (!args.output.empty()) write_result(args.output, extension.projection, {}, args.format);
  if (args.stats)
    print_stats_line(to_json(extension), clock);
  else
    std::cout << to_json(extension).dump() << '\n';
  return kSuccess;
}

}  // namespace

Subcommand add_observer(CLI::App& parent) {
  auto args = std::make_shared<ObserverArgs>();
  CLI::App* app = parent.add_subcommand(
      "observer", "Extend the kept events until the projection onto them is an observer");
  app->add_option("input", args->input, "Automaton (.json or .gen; - for stdin)")->required()->check(input_file());
  add_list_option(*app, "--keep", args->keep, "Events to keep (comma-separated, repeatable)")->required();
  app->add_option("-o,--output", args->output, "Projection onto the extended events (.json, .gen, .dot)");
  app->add_flag("--closed-only", args->closed_only,
                "An L-observer of the closed language instead of an Lm-observer");
  app->add_flag("--stats", args->stats, "Add the time and memory to the JSON line");
  add_max_states_option(*app, args->max_states,
                        "Stop (exit 3) beyond this many subsets of the projection or pairs of "
                        "states of a counterexample search");
  add_format_option(*app, args->format, Stdio::input);
  return {app, [args] { return run_observer(*args); }};
}

}  // namespace des::cli
