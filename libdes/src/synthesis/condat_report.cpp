// des condat's workflow: the supervisor's events take the controllability in force, then
// its control data and, when asked, its P-supervisor, reported with events named.

#include "des/synthesis/condat_report.h"

#include "des/support/error.h"

namespace des {

CondatResult condat(const CondatRequest& request) {
  if (!request.supervisor) throw ModelError("condat needs a supervisor");
  const SupervisedPlant plant = supervised_plant(request.plants, {request.supervisor});
  const Alphabet alphabet = supervision_alphabet(plant.plants, *request.supervisor, request.events);
  CondatResult result{*request.supervisor, {}, {}};
  Automaton& supervisor = result.supervisor;
  for (EventId e = 0; e < supervisor.alphabet().size(); ++e)
    supervisor.alphabet()[e].control = alphabet[alphabet.find(supervisor.alphabet()[e].name)].control;
  result.data = control_data(plant.plants, supervisor, request.max_states);
  if (request.observer) {
    ObservationOptions options;
    options.max_states = request.max_states;
    options.alphabet = &alphabet;
    result.observer = observer_control(plant.plants, supervisor, options);
  }
  return result;
}

namespace {

// The "observer" object: states are the observer's ids, events named.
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

nlohmann::json to_json(const CondatResult& result) {
  const Automaton& supervisor = result.supervisor;
  nlohmann::json disabled = nlohmann::json::object();
  for (StateId s = 0; s < supervisor.num_states(); ++s) {
    if (result.data.disabled[s].empty()) continue;
    nlohmann::json events = nlohmann::json::array();
    for (EventId e : result.data.disabled[s]) events.push_back(supervisor.alphabet()[e].name);
    disabled[supervisor.state_label(s)] = std::move(events);
  }
  nlohmann::json report = {{"supervisor", supervisor.name()}, {"disabled", disabled}};
  if (result.observer) report["observer"] = observer_json(*result.observer);
  return report;
}

}  // namespace des
