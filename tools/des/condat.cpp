// des condat: the controllable events a supervisor disables in each of its states and,
// with --observer, the controller that runs on observations (the P-supervisor).

#include <iostream>
#include <memory>

#include "command.h"
#include "des/io/automaton_io.h"
#include "des/synthesis/control_data.h"
#include "des/synthesis/observer_control.h"

namespace des::cli {

namespace {
struct CondatArgs {
  std::vector<std::string> plants, controllable, observable;
  std::string supervisor, output = "-", format, observer_output;
  std::size_t max_states = 0;
  bool observer = false;
  CLI::Option* observable_option = nullptr;
};

// The "observer" object of the result: states are the observer's ids, events named.
nlohmann::json observer_json(const ObserverControl& control) {
  const Automaton& observer = control.observer;
  nlohmann::json transitions = nlohmann::json::array();
  for (StateId x = 0; x < observer.num_states(); ++x)
    for (const Transition& t : observer.transitions_from(x))
      transitions.push_back({x, observer.alphabet()[t.event].name, t.target});
  // Per state, the named events of `sets`; states with none are left out.
  auto per_state = [&](const std::vector<std::vector<EventId>>& sets) {
    nlohmann::json object = nlohmann::json::object();
    for (StateId x = 0; x < observer.num_states(); ++x) {
      if (sets[x].empty()) continue;
      nlohmann::json events = nlohmann::json::array();
      for (EventId e : sets[x]) events.push_back(control.events[e].name);
      object[std::to_string(x)] = std::move(events);
    }
    return object;
  };
  nlohmann::json marked = nlohmann::json::array();
  for (StateId x = 0; x < observer.num_states(); ++x)
    if (observer.is_marked(x)) marked.push_back(x);
  return {{"states", observer.num_states()},
          {"initial", observer.num_states() == 0 ? nlohmann::json() : nlohmann::json(0)},
          {"marked", marked},
          {"transitions", transitions},
          {"disabled", per_state(control.disabled)},
          {"ambiguous", per_state(control.ambiguous)},
          {"exact", control.exact()}};
}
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
            Supervision read =
                read_supervision(args->plants, args->supervisor, args->controllable, args->format);
            Alphabet& alphabet = read.alphabet;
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
            nlohmann::json result = {{"supervisor", supervisor.name()}, {"disabled", disabled}};
            ObserverControl control;
            if (args->observer) {
              require_plant_events(read.plants, supervisor, args->supervisor);
              if (args->observable_option->count() > 0) set_observable(alphabet, args->observable);
              ObservationOptions options;
              options.max_states = args->max_states;
              options.alphabet = &alphabet;
              control = observer_control(pointers(read.plants), supervisor, options);
              result["observer"] = observer_json(control);
            }
            if (!args->observer_output.empty()) write_result(args->observer_output, control.observer);
            if (args->output == kStdio)
              std::cout << result.dump(1) << '\n';
            else
              write_file_atomically(args->output,
                                    [&](std::ostream& out) { out << result.dump(1) << '\n'; });
            return kSuccess;
          }};
}

}  // namespace des::cli
