#pragma once
// The kept events extended until the natural projection is an observer, in the manner of
// Feng & Wonham's natural observer (2010, TCT's natobs): each round a counterexample's
// erased events where its two strings part become kept, then added events are dropped
// while the rest stays an observer. At most |Sigma| rounds and |added|^2 drop tests, each
// an O(m log n) test; a round's counterexample search O(n m) in the worst case. The
// projection is a subset construction, bounded by max_states.

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "des/checks/natural_observer.h"
#include "des/core/automaton.h"

namespace des {

struct ObserverExtensionRequest {
  const Automaton* automaton = nullptr;  // deterministic (ModelError otherwise)
  std::vector<std::string> keep;
  /// How messages name the list of kept events (a flag, an argument).
  std::string keep_source = "keep";
  ObserverLanguage language = ObserverLanguage::marked;
  /// 0: none. Bounds the subsets of the projection and the pairs of each counterexample
  /// search (ResourceLimit beyond).
  std::size_t max_states = 0;
};

struct ObserverExtension {
  ObserverLanguage language = ObserverLanguage::marked;
  /// The kept events and those of them that were added, in the automaton's event order.
  std::vector<std::string> kept, added;
  /// The minimal deterministic automaton of the projections of L(G) and Lm(G) onto kept.
  Automaton projection;
  /// How many observer tests and counterexample searches ran.
  std::size_t tests = 0, searches = 0;
};

/// A superset of the kept events whose projection is an observer (of Lm(G), or of L(G)
/// for the closed language) and from which no single added event can be removed without
/// losing that; not necessarily a smallest one, which is NP-hard to find.
ObserverExtension extend_to_observer(const ObserverExtensionRequest& request);

/// des observer's JSON line: language, kept, added, states and transitions of the
/// projection, tests, searches.
nlohmann::json to_json(const ObserverExtension& extension);

}  // namespace des
