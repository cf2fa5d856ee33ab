// des minimize: the minimal automaton of the closed and marked languages.

#include <memory>

#include "command.h"
#include "des/minimize.h"

namespace des::cli {

namespace {
struct MinimizeArgs {
  std::string input, output = "-";
};
}  // namespace

Subcommand add_minimize(CLI::App& parent) {
  auto args = std::make_shared<MinimizeArgs>();
  CLI::App* app = parent.add_subcommand(
      "minimize", "Minimal deterministic automaton (Valmari-Lehtinen), same closed and marked languages");
  app->add_option("input", args->input, "Deterministic automaton")->required()->check(CLI::ExistingFile);
  app->add_option("-o,--output", args->output, "Result file (- for stdout)")->capture_default_str();
  return {app, [args] {
            const Automaton input = read_automata({args->input}).front();
            Automaton result = minimize(input);
            result.set_name(input.name());
            write_result(args->output, result);
            return kSuccess;
          }};
}

}  // namespace des::cli
