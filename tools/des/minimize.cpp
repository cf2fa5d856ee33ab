// des minimize: the minimal automaton of the closed and marked languages; a
// nondeterministic input is determinized (subset construction) first. With --bisim, the
// bisimulation quotient instead.

#include <memory>

#include "command.h"
#include "des/checks/bisimulation.h"
#include "des/operations/determinize.h"
#include "des/operations/minimize.h"

namespace des::cli {

namespace {
struct MinimizeArgs {
  std::string input, output = "-", format;
  std::size_t max_states = 0;
  bool bisim = false;
};
}  // namespace

Subcommand add_minimize(CLI::App& parent) {
  auto args = std::make_shared<MinimizeArgs>();
  CLI::App* app = parent.add_subcommand(
      "minimize", "Minimal deterministic automaton (Valmari-Lehtinen), same closed and marked languages");
  app->add_option("input", args->input, "Automaton (.json, .gen, .ads or .fsm; - for stdin)")->required()->check(input_file());
  app->add_option("-o,--output", args->output, "Result file (.json, .gen, .ads, .fsm, .dot; - for stdout)")
      ->capture_default_str();
  add_max_states_option(*app, args->max_states,
                        "Stop (exit 3) beyond this many subsets when the input is nondeterministic");
  app->add_flag("--bisim", args->bisim,
                "Bisimulation quotient instead (Paige-Tarjan): keeps nondeterminism, initial and "
                "unreachable states");
  add_format_option(*app, args->format, Stdio::input_and_output);
  return {app, [args] {
            const Automaton input = read_automata({args->input}, args->format).front();
            Automaton result = args->bisim ? bisimulation_quotient(input)
                               : input.is_deterministic()
                                   ? minimize(input)
                                   : minimize(determinize(input, args->max_states));
            result.set_name(input.name());
            write_result(args->output, result, {}, args->format);
            return kSuccess;
          }};
}

}  // namespace des::cli
