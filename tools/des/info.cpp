// des info: sizes and properties of an automaton.

#include <iostream>
#include <memory>

#include "command.h"
#include "des/operations/automaton_info.h"

namespace des::cli {

namespace {
struct InfoArgs {
  std::string input, format;
  bool json = false;
};
}  // namespace

Subcommand add_info(CLI::App& parent) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* app = parent.add_subcommand("info", "States, transitions, marked states, events, determinism, components");
  app->add_option("input", args->input, "Automaton (.json, .gen, .ads or .fsm; - for stdin)")->required()->check(input_file());
  add_format_option(*app, args->format, Stdio::input);
  app->add_flag("--json", args->json, "One JSON object on stdout");
  return {app, [args] {
            const Automaton a = read_automata({args->input}, args->format).front();
            const nlohmann::ordered_json info = to_json(automaton_info(a));
            if (args->json) {
              std::cout << info.dump() << '\n';
            } else {
              for (const auto& [key, value] : info.items())
                std::cout << key << ": " << (value.is_string() ? value.get<std::string>() : value.dump()) << '\n';
            }
            return kSuccess;
          }};
}

}  // namespace des::cli
