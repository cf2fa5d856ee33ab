// des project: natural projection onto kept events, determinized.

#include <memory>

#include "command.h"
#include "des/operations/projection.h"
#include "des/support/error.h"

namespace des::cli {

namespace {
struct ProjectArgs {
  std::string input, output = "-", format;
  std::vector<std::string> keep;
  std::size_t max_states = 0;
};
}  // namespace

Subcommand add_project(CLI::App& parent) {
  auto args = std::make_shared<ProjectArgs>();
  CLI::App* app = parent.add_subcommand(
      "project", "Natural projection onto the kept events (subset construction)");
  app->add_option("input", args->input, "Automaton (.json, .gen, .ads or .fsm; - for stdin)")->required()->check(input_file());
  add_list_option(*app, "--keep", args->keep, "Events to keep (comma-separated, repeatable)")->required();
  app->add_option("-o,--output", args->output, "Result file (.json, .gen, .ads, .fsm, .dot; - for stdout)")
      ->capture_default_str();
  add_max_states_option(*app, args->max_states, "Stop (exit 3) beyond this many subsets");
  add_format_option(*app, args->format, Stdio::input_and_output);
  return {app, [args] {
            const Automaton input = read_automata({args->input}, args->format).front();
            for (const std::string& name : args->keep)
              if (!input.alphabet().contains(name))
                throw InputError("--keep", "",
                                 "event '" + name + "' is not in the alphabet of " +
                                     (args->input == kStdio ? kStdinName : args->input));
            write_result(args->output, project(input, args->keep, args->max_states), {}, args->format);
            return kSuccess;
          }};
}

}  // namespace des::cli
