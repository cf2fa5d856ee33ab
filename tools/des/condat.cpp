// des condat: the controllable events a supervisor disables in each of its states.

#include <iostream>
#include <memory>

#include "command.h"
#include "des/automaton_io.h"
#include "des/control_data.h"

namespace des::cli {

namespace {
struct CondatArgs {
  std::vector<std::string> plants, controllable;
  std::string supervisor, output = "-", format;
  std::size_t max_states = 0;
};
}  // namespace

Subcommand add_condat(CLI::App& parent) {
  auto args = std::make_shared<CondatArgs>();
  CLI::App* app = parent.add_subcommand(
      "condat", "Control data: per supervisor state, the controllable events it disables");
  add_supervision_options(*app, args->plants, args->supervisor, args->controllable);
  app->add_option("-o,--output", args->output, "JSON result (- for stdout)")->capture_default_str();
  add_max_states_option(*app, args->max_states,
                        "Stop (exit 3) beyond this many supervisor x plant state pairs");
  add_format_option(*app, args->format, Stdio::input);
  return {app, [args] {
            Supervision read =
                read_supervision(args->plants, args->supervisor, args->controllable, args->format);
            const Alphabet& alphabet = read.alphabet;
            Automaton& supervisor = read.supervisor;
            for (EventId e = 0; e < supervisor.alphabet().size(); ++e)
              supervisor.alphabet()[e].control =
                  alphabet[alphabet.find(supervisor.alphabet()[e].name)].control;
            const ControlData data = control_data(pointers(read.plants), supervisor, args->max_states);
            nlohmann::json disabled = nlohmann::json::object();
            for (StateId s = 0; s < supervisor.num_states(); ++s) {
              if (data.disabled[s].empty()) continue;
              nlohmann::json events = nlohmann::json::array();
              for (EventId e : data.disabled[s]) events.push_back(supervisor.alphabet()[e].name);
              disabled[supervisor.state_label(s)] = std::move(events);
            }
            const nlohmann::json result = {{"supervisor", supervisor.name()}, {"disabled", disabled}};
            if (args->output == "-")
              std::cout << result.dump(1) << '\n';
            else
              write_file_atomically(args->output,
                                    [&](std::ostream& out) { out << result.dump(1) << '\n'; });
            return kSuccess;
          }};
}

}  // namespace des::cli
