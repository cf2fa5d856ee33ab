// des condat: the controllable events a supervisor disables in each of its states and,
// with --observer, the controller that runs on observations (the P-supervisor).

#include <iostream>
#include <memory>

#include "command.h"
#include "des/synthesis/condat_report.h"

namespace des::cli {

namespace {
struct CondatArgs {
  std::vector<std::string> plants, controllable, observable;
  std::string supervisor, output = "-", format, observer_output;
  std::size_t max_states = 0;
  bool observer = false;
  CLI::Option* observable_option = nullptr;
};

}  // namespace

Subcommand add_condat(CLI::App& parent) {
  auto args = std::make_shared<CondatArgs>();
  CLI::App* app = parent.add_subcommand(
      "condat", "Control data: per supervisor state, the controllable events it disables");
  add_supervision_options(*app, args->plants, args->supervisor, args->controllable);
  app->add_option("-o,--output", args->output, "JSON result (- for stdout)")->capture_default_str();
  CLI::Option* observer = app->add_flag(
      "--observer", args->observer,
      "Also the controller that runs on observations: the closed loop projected onto the "
      "observable events, determinised, with the events it disables in each state");
  args->observable_option =
      add_list_option(*app, "--observable", args->observable,
                      "With --observer: exactly these events are observable (comma-separated, "
                      "repeatable; empty: none)")
          ->needs(observer);
  app->add_option("--observer-output", args->observer_output,
                  "With --observer: write the observer automaton to this file")
      ->needs(observer);
  add_max_states_option(*app, args->max_states,
                        "Stop (exit 3) beyond this many supervisor x plant state pairs (with "
                        "--observer, also closed-loop and observer states)");
  add_format_option(*app, args->format, Stdio::input);
  return {app, [args] {
            if (args->observer_output == kStdio && args->output == kStdio)
              throw InputError("--observer-output", "",
                               "standard output takes the JSON result; give -o FILE to write the "
                               "observer there");
            const Supervision read = read_supervision(args->plants, args->supervisor, args->format);
            CondatRequest request;
            request.plants = pointers(read.plants);
            request.supervisor = &read.supervisor;
            request.events = event_overrides(
                args->controllable, args->observable_option->count() > 0 ? &args->observable : nullptr);
            request.max_states = args->max_states;
            request.observer = args->observer;
            request.supervisor_name = input_name(args->supervisor);
            const CondatResult condat_result = condat(request);
            const nlohmann::json result = to_json(condat_result);
            if (!args->observer_output.empty())
              write_result(args->observer_output, condat_result.observer->observer);
            if (args->output == kStdio)
              std::cout << result.dump(1) << '\n';
            else
              write_file_atomically(args->output,
                                    [&](std::ostream& out) { out << result.dump(1) << '\n'; });
            return kSuccess;
          }};
}

}  // namespace des::cli
