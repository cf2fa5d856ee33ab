// The extension of observer_extension.h. A counterexample's strings s, s' have one
// projection and reach different states, so where they part at least one of them has an
// erased event: keeping those events ends every round with more kept events, and after
// at most |Sigma| rounds all are kept, where a deterministic automaton's projection is an
// observer. The observer property is not monotone in the kept events, so the drop pass is
// repeated until a whole pass drops nothing: that pass proves the guarantee.

#include "des/operations/observer_extension.h"

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "des/operations/minimize.h"
#include "des/operations/projection.h"
#include "des/support/error.h"

namespace des {

ObserverExtension extend_to_observer(const ObserverExtensionRequest& request) {
  if (!request.automaton) throw ModelError("observer: no automaton given");
  const Automaton& a = *request.automaton;
  require_deterministic(a, "observer");
  const std::vector<std::uint8_t> given = kept_event_mask(a, request.keep, request.keep_source);
  std::vector<std::uint8_t> kept = given;
  ObserverExtension extension;
  extension.language = request.language;
  const auto observer = [&] {
    ++extension.tests;
    return is_natural_observer(a, kept, request.language);
  };
  while (!observer()) {
    ++extension.searches;
    const std::optional<ObserverViolation> violation =
        find_observer_violation(a, kept, request.language, request.max_states);
    if (!violation)
      throw std::logic_error("observer: the test failed and the search found no counterexample");
    const std::vector<EventId>& s = violation->string;
    const std::vector<EventId>& look_alike = violation->look_alike;
    const std::size_t common =
        static_cast<std::size_t>(std::mismatch(s.begin(), s.end(), look_alike.begin(), look_alike.end()).first -
                                 s.begin());
    for (std::size_t i = common; i < s.size(); ++i) kept[s[i]] = 1;
    for (std::size_t i = common; i < look_alike.size(); ++i) kept[look_alike[i]] = 1;
  }
  std::vector<EventId> added;
  for (EventId e = 0; e < kept.size(); ++e)
    if (kept[e] && !given[e]) added.push_back(e);
  for (bool dropped = true; dropped;) {
    dropped = false;
    for (EventId e : added) {
      if (!kept[e]) continue;
      kept[e] = 0;
      if (observer()) dropped = true;
      else kept[e] = 1;
    }
  }
  std::vector<std::string> kept_names;
  for (EventId e = 0; e < kept.size(); ++e) {
    if (!kept[e]) continue;
    kept_names.push_back(a.alphabet()[e].name);
    if (!given[e]) extension.added.push_back(a.alphabet()[e].name);
  }
  extension.kept = kept_names;
  extension.projection = minimize(project(a, kept_names, request.max_states));
  extension.projection.set_name(a.name());
  return extension;
}

nlohmann::json to_json(const ObserverExtension& extension) {
  return {{"language", extension.language == ObserverLanguage::marked ? "marked" : "closed"},
          {"kept", extension.kept},
          {"added", extension.added},
          {"states", extension.projection.num_states()},
          {"transitions", extension.projection.num_transitions()},
          {"tests", extension.tests},
          {"searches", extension.searches}};
}

}  // namespace des
