// des compose: synchronous product of automata.

#include <memory>

#include "command.h"
#include "des/operations/synchronous_product.h"

namespace des::cli {

namespace {
struct ComposeArgs {
  std::vector<std::string> inputs;
  std::string output = "-", names = "auto", format;
  std::size_t max_states = 0;
};
}  // namespace

Subcommand add_compose(CLI::App& parent) {
  auto args = std::make_shared<ComposeArgs>();
  CLI::App* app = parent.add_subcommand("compose", "Synchronous product over the union alphabet");
  app->add_option("inputs", args->inputs, "Automata (.json, .gen, .ads or .fsm; - for stdin)")->required()->check(input_file());
  app->add_option("-o,--output", args->output, "Result file (.json, .gen, .ads, .fsm, .dot; - for stdout)")
      ->capture_default_str();
  add_max_states_option(*app, args->max_states, "Stop (exit 3) beyond this many states");
  add_naming_option(*app, args->names);
  add_format_option(*app, args->format, Stdio::input_and_output);
  return {app, [args] {
            const std::vector<Automaton> inputs = read_automata(args->inputs, args->format);
            ProductOptions options;
            options.max_states = args->max_states;
            options.naming = parse_naming(args->names);
            write_result(args->output, synchronous_product(pointers(inputs), options), {}, args->format);
            return kSuccess;
          }};
}

}  // namespace des::cli
