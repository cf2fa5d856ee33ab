#include "des/checks/supervision.h"

#include "des/core/composition.h"
#include "des/support/error.h"

namespace des {

namespace {

// Checks every name before changing anything, so that a bad list leaves `alphabet` whole.
void require_events(const Alphabet& alphabet, const std::vector<std::string>& events,
                    const std::string& source) {
  for (const std::string& name : events)
    if (!alphabet.contains(name))
      throw InputError(source, "", "event '" + name + "' occurs in no input");
}

}  // namespace

void set_controllable(Alphabet& alphabet, const std::vector<std::string>& events,
                      const std::string& source) {
  require_events(alphabet, events, source);
  for (EventId e = 0; e < alphabet.size(); ++e) alphabet[e].control = Control::uncontrollable;
  for (const std::string& name : events) alphabet[alphabet.find(name)].control = Control::controllable;
}

void set_observable(Alphabet& alphabet, const std::vector<std::string>& events,
                    const std::string& source) {
  require_events(alphabet, events, source);
  for (EventId e = 0; e < alphabet.size(); ++e) alphabet[e].observable = false;
  for (const std::string& name : events) alphabet[alphabet.find(name)].observable = true;
}

Alphabet supervision_alphabet(const std::vector<const Automaton*>& plants,
                              const Automaton& supervisor, const EventOverrides& overrides) {
  std::vector<const Automaton*> all = plants;
  all.push_back(&supervisor);
  Alphabet alphabet = union_alphabet(all);
  if (overrides.controllable)
    set_controllable(alphabet, *overrides.controllable, overrides.controllable_source);
  if (overrides.observable)
    set_observable(alphabet, *overrides.observable, overrides.observable_source);
  return alphabet;
}

SupervisedPlant supervised_plant(const std::vector<const Automaton*>& plants,
                                 const std::vector<const Automaton*>& supervisors) {
  SupervisedPlant result{plants, nullptr};
  std::vector<Event> own;
  for (const Automaton* supervisor : supervisors)
    for (const Event& e : supervisor->alphabet()) {
      bool found = false;
      for (const Automaton* p : plants) found = found || p->alphabet().contains(e.name);
      for (const Event& o : own) found = found || o.name == e.name;
      if (!found) own.push_back(e);
    }
  if (own.empty()) return result;
  AutomatonBuilder builder("supervisor events", Alphabet(own));
  builder.add_states(1);
  builder.add_initial(0);
  builder.set_marked(0);
  for (EventId e = 0; e < own.size(); ++e) builder.add_transition(0, e, 0);
  result.own = std::make_unique<Automaton>(std::move(builder).build());
  result.plants.push_back(result.own.get());
  return result;
}

void require_plant_events(const std::vector<const Automaton*>& plants, const Automaton& automaton,
                          const std::string& source) {
  for (const Event& e : automaton.alphabet()) {
    bool found = false;
    for (const Automaton* p : plants) found = found || p->alphabet().contains(e.name);
    if (!found)
      throw InputError(source, "", "event '" + e.name + "' is in no plant component's alphabet");
  }
}

}  // namespace des
