#pragma once
// Test helpers: seeded random automata for property tests, and brute-force language
// references (explicit state sets, strings enumerated depth-first up to a length bound)
// to check algorithms against. Exponential in the length bound; for small inputs only.

#include <cstdint>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "des/core/automaton.h"

namespace des::test {

struct RandomAutomatonOptions {
  StateId states = 4;
  EventId events = 2;
  /// Probability that a (state, event) pair has a transition.
  double density = 0.5;
  double marked_probability = 0.3;
  /// Deterministic: one initial state (state 0) and at most one target per pair.
  bool deterministic = true;
  /// Nondeterministic only: after a pair's first target, each further one is added with
  /// this probability (repeatedly, so the count is geometric), and the number of initial
  /// states (distinct, at least one when there are states).
  double extra_target_probability = 0.4;
  StateId initial_states = 1;
  double controllable_probability = 0.5;
  double observable_probability = 1.0;
  /// Name states "q0", "q1", ...; otherwise anonymous.
  bool named_states = false;
  /// Events are named prefix + index ("e0", "e1", ...).
  std::string event_prefix = "e";
  /// When not empty: the event names, in id order, overriding `events` and `event_prefix`
  /// (a repeated name is one event).
  std::vector<std::string> event_names;
};

/// Uniform in [0, bound); written out so that results do not depend on the standard
/// library's distributions.
inline std::uint64_t random_below(std::mt19937_64& rng, std::uint64_t bound) {
  return rng() % bound;
}

inline bool random_chance(std::mt19937_64& rng, double probability) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53 < probability;
}

inline Automaton random_automaton(std::mt19937_64& rng, const RandomAutomatonOptions& o) {
  AutomatonBuilder b("random");
  const auto num_events = o.event_names.empty() ? o.events
                                                : static_cast<EventId>(o.event_names.size());
  for (EventId e = 0; e < num_events; ++e) {
    Event event{o.event_names.empty() ? o.event_prefix + std::to_string(e) : o.event_names[e]};
    event.control = random_chance(rng, o.controllable_probability) ? Control::controllable
                                                                    : Control::uncontrollable;
    event.observable = random_chance(rng, o.observable_probability);
    b.add_event(event);
  }
  const auto alphabet_size = static_cast<EventId>(b.alphabet().size());  // names may repeat
  if (o.named_states)
    for (StateId s = 0; s < o.states; ++s) b.add_state("q" + std::to_string(s));
  else
    b.add_states(o.states);
  if (o.states == 0) return std::move(b).build();
  for (StateId s = 0; s < o.states; ++s)
    if (random_chance(rng, o.marked_probability)) b.set_marked(s);
  b.add_initial(0);
  if (!o.deterministic)
    for (StateId i = 1; i < o.initial_states && i < o.states; ++i)
      b.add_initial(static_cast<StateId>(random_below(rng, o.states)));
  for (StateId s = 0; s < o.states; ++s)
    for (EventId e = 0; e < alphabet_size; ++e) {
      if (!random_chance(rng, o.density)) continue;
      b.add_transition(s, e, static_cast<StateId>(random_below(rng, o.states)));
      if (o.deterministic) continue;
      for (StateId extra = 1; extra < o.states && random_chance(rng, o.extra_target_probability);
           ++extra)
        b.add_transition(s, e, static_cast<StateId>(random_below(rng, o.states)));
    }
  return std::move(b).build();
}

using Word = std::vector<std::string>;

/// The closure of `states` under transitions on events named in `silent`.
inline std::set<StateId> silent_closure(const Automaton& a, std::set<StateId> states,
                                        const std::set<std::string>& silent) {
  std::vector<StateId> stack(states.begin(), states.end());
  while (!stack.empty()) {
    const StateId s = stack.back();
    stack.pop_back();
    for (const Transition& t : a.transitions_from(s))
      if (silent.count(a.alphabet()[t.event].name) && states.insert(t.target).second)
        stack.push_back(t.target);
  }
  return states;
}

/// The states reachable from `from` by one transition on the event named `name` followed
/// by silent transitions.
inline std::set<StateId> step(const Automaton& a, const std::set<StateId>& from,
                              const std::string& name, const std::set<std::string>& silent) {
  std::set<StateId> next;
  for (StateId s : from)
    for (const Transition& t : a.transitions_from(s))
      if (a.alphabet()[t.event].name == name) next.insert(t.target);
  return silent_closure(a, std::move(next), silent);
}

/// The states reached from the initial states by strings whose non-silent events spell
/// `word`; events named in `silent` may occur anywhere. Plain sets, no cleverness.
inline std::set<StateId> reached(const Automaton& a, const Word& word,
                                 const std::set<std::string>& silent = {}) {
  std::set<StateId> current = silent_closure(
      a, std::set<StateId>(a.initial_states().begin(), a.initial_states().end()), silent);
  for (const std::string& name : word) {
    if (silent.count(name)) return {};
    current = step(a, current, name, silent);
  }
  return current;
}

inline bool in_closed(const Automaton& a, const Word& word,
                      const std::set<std::string>& silent = {}) {
  return !reached(a, word, silent).empty();
}

inline bool in_marked(const Automaton& a, const Word& word,
                      const std::set<std::string>& silent = {}) {
  for (StateId s : reached(a, word, silent))
    if (a.is_marked(s)) return true;
  return false;
}

struct BoundedLanguage {
  std::set<Word> closed, marked;
};

/// Every string of at most `max_length` non-silent events in the closed and marked
/// languages of `a` (projected when `silent` is not empty), by depth-first extension of
/// the strings still in the closed language, each carrying the set of states it reaches.
inline BoundedLanguage bounded_language(const Automaton& a, std::size_t max_length,
                                        const std::set<std::string>& silent = {}) {
  BoundedLanguage language;
  std::vector<std::string> names;
  for (const Event& e : a.alphabet())
    if (!silent.count(e.name)) names.push_back(e.name);
  struct Item {
    Word word;
    std::set<StateId> states;
  };
  std::vector<Item> stack{{Word{}, reached(a, Word{}, silent)}};
  while (!stack.empty()) {
    Item item = std::move(stack.back());
    stack.pop_back();
    if (item.states.empty()) continue;
    language.closed.insert(item.word);
    for (StateId s : item.states)
      if (a.is_marked(s)) {
        language.marked.insert(item.word);
        break;
      }
    if (item.word.size() == max_length) continue;
    for (const std::string& name : names) {
      Word longer = item.word;
      longer.push_back(name);
      stack.push_back({std::move(longer), step(a, item.states, name, silent)});
    }
  }
  return language;
}

}  // namespace des::test
