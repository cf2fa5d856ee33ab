// des reduce: a control-equivalent supervisor with fewer states (Su & Wonham 2004).

#include <iostream>
#include <memory>

#include "command.h"
#include "des/synthesis/reduction_report.h"

namespace des::cli {

namespace {

struct ReduceArgs {
  std::vector<std::string> plants, controllable;
  std::string supervisor, output, format;
  bool stats = false;
  std::size_t max_states = 0;
};

int run_reduce(const ReduceArgs& args) {
  const Stopwatch clock;
  const Supervision read = read_supervision(args.plants, args.supervisor, args.format);
  ReductionRequest request;
  request.plants = pointers(read.plants);
  request.supervisor = &read.supervisor;
  request.events = event_overrides(args.controllable);
  request.max_states = args.max_states;
  request.supervisor_name = input_name(args.supervisor);
  const ReductionResult result = reduce_supervisor(request);
  const double reduction_ms = clock.elapsed_ms();
  if (!args.output.empty()) write_result(args.output, result.supervisor, {}, args.format);
  if (args.stats) {
    print_stats_line(to_json(result), clock, "reduction_ms", reduction_ms);
  } else if (args.output.empty()) {
    write_result(kStdio, result.supervisor, {}, args.format);
  }
  return kSuccess;
}

}  // namespace

Subcommand add_reduce(CLI::App& parent) {
  auto args = std::make_shared<ReduceArgs>();
  CLI::App* app = parent.add_subcommand(
      "reduce", "Control-equivalent supervisor with fewer states (Su & Wonham supervisor reduction)");
  add_supervision_options(*app, args->plants, args->supervisor, args->controllable);
  app->add_option("-o,--output", args->output,
                  "Reduced supervisor file (.json, .gen, .ads, .fsm or .dot; - for stdout)");
  app->add_flag("--stats", args->stats, "Print one JSON line of sizes, time and memory to stdout");
  add_max_states_option(*app, args->max_states, "Stop (exit 3) beyond this many plant x supervisor states");
  add_format_option(*app, args->format, Stdio::input_and_output);
  return {app, [args] { return run_reduce(*args); }};
}

}  // namespace des::cli
