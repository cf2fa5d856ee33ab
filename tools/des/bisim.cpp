// des bisim: are two automata bisimilar (marked states apart, events matched by name)?
// Exit 0 if so, 1 with a distinguishing formula (and a string when both are
// deterministic) if not.

#include <iostream>
#include <memory>

#include "command.h"
#include "des/checks/bisimulation_report.h"

namespace des::cli {

namespace {

struct BisimArgs {
  std::vector<std::string> inputs;
  std::string format;
  bool json = false;
};

std::string spell(const std::vector<std::string>& word) {
  if (word.empty()) return "(the empty string)";
  std::string text;
  for (const std::string& event : word) text += (text.empty() ? "" : " ") + event;
  return text;
}

}  // namespace

Subcommand add_bisim(CLI::App& parent) {
  auto args = std::make_shared<BisimArgs>();
  CLI::App* app = parent.add_subcommand(
      "bisim",
      "Strong bisimulation of two automata (Paige-Tarjan); exit 0 if bisimilar, 1 with a "
      "Hennessy-Milner formula such as <a>(<b>true & [c]marked) if not");
  app->add_option("inputs", args->inputs, "Two automata (.json, .gen, .ads or .fsm; - for stdin)")
      ->required()
      ->expected(2)
      ->check(input_file());
  add_format_option(*app, args->format, Stdio::input);
  app->add_flag("--json", args->json,
                "One JSON line: bisimilar, formula, witness, explanation, states_a, states_b, "
                "blocks");
  return {app, [args] {
            const std::vector<Automaton> inputs = read_automata(args->inputs, args->format);
            const Automaton& a = inputs[0];
            const Automaton& b = inputs[1];
            const BisimulationVerdict verdict = bisimilar(a, b);
            const nlohmann::ordered_json line = to_json(verdict, a, b);
            if (args->json) {
              std::cout << line.dump() << '\n';
            } else {
              std::cout << "bisimilar: " << (verdict.bisimilar ? "yes" : "no") << '\n';
              if (verdict.formula) std::cout << "formula: " << to_string(*verdict.formula) << '\n';
              if (verdict.witness) std::cout << "witness: " << spell(*verdict.witness) << '\n';
              if (!verdict.bisimilar) std::cout << "explanation: " << verdict.explanation << '\n';
              std::cout << "states: " << a.num_states() << " and " << b.num_states()
                        << ", bisimulation classes of both: " << verdict.blocks << '\n';
            }
            return verdict.bisimilar ? kSuccess : kPropertyFails;
          }};
}

}  // namespace des::cli
