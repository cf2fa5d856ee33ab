#pragma once
// What every check of a supervisor against its plant components shares, whatever the
// front end (the des command, the Python module): the events' attributes overridden by
// the caller's lists, and the rule that a supervisor has only plant events. O(events).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "des/core/alphabet.h"
#include "des/core/automaton.h"

namespace des {

/// Makes exactly `events` controllable and every other event uncontrollable. Throws
/// InputError(source, "", ...) naming the first event not in `alphabet`; `source` names
/// the list to the user (a flag, an argument).
void set_controllable(Alphabet& alphabet, const std::vector<std::string>& events,
                      const std::string& source);

/// Makes exactly `events` observable, as set_controllable does controllable.
void set_observable(Alphabet& alphabet, const std::vector<std::string>& events,
                    const std::string& source);

/// The caller's lists of controllable and observable events (nullopt keeps the files'
/// attributes), and how messages name each list: a flag of the des command, an argument
/// of the Python module.
struct EventOverrides {
  std::optional<std::vector<std::string>> controllable, observable;
  std::string controllable_source = "controllable", observable_source = "observable";
};

/// The alphabet a supervisor is checked in: the union of the plants' and the
/// supervisor's, with `overrides` applied.
Alphabet supervision_alphabet(const std::vector<const Automaton*>& plants,
                              const Automaton& supervisor, const EventOverrides& overrides);

/// The plant a supervisor runs with: `plants` and, when the supervisors have events no
/// plant component has (a specification's own, which synthesis accepts, as it composes
/// plants and specifications), one more component of one marked state self-looping
/// them with the supervisors' attributes, so that the plant leaves those events to the
/// supervisor, as synthesis does and libFAUDES's SupReduce does. O(events).
struct SupervisedPlant {
  std::vector<const Automaton*> plants;  // into the caller's plants and `own`
  std::unique_ptr<Automaton> own;        // the added component, when any
};
SupervisedPlant supervised_plant(const std::vector<const Automaton*>& plants,
                                 const std::vector<const Automaton*>& supervisors);

/// Throws InputError(source, "", ...) naming the first event of `automaton` that no
/// plant component has: a supervisor of those plants cannot have it.
void require_plant_events(const std::vector<const Automaton*>& plants, const Automaton& automaton,
                          const std::string& source);

}  // namespace des
