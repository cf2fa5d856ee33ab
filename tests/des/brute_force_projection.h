#pragma once
// Test references for the properties of a natural projection, by their definitions on
// enumerated strings (Wong & Wonham 1996 for the observer, Zhong & Wonham 1990 for OCC,
// Schmidt & Breindl 2008 for LCC). Exponential; for automata of a few states only. Each
// says why the strings it enumerates stand for all of them.

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "build_automaton.h"
#include "des/core/automaton.h"
#include "des/random_automata.h"

namespace des::test {

inline std::set<std::string> erased_events(const Automaton& a, const std::set<std::string>& keep) {
  std::set<std::string> erased;
  for (const Event& e : a.alphabet())
    if (!keep.count(e.name)) erased.insert(e.name);
  return erased;
}

inline Word projected(const Word& word, const std::set<std::string>& keep) {
  Word result;
  for (const std::string& name : word)
    if (keep.count(name)) result.push_back(name);
  return result;
}

/// Every word over `names` of at most `length` events.
inline std::vector<Word> words_up_to(const std::vector<std::string>& names, std::size_t length) {
  std::vector<Word> words{Word{}};
  for (std::size_t at = 0; at < words.size(); ++at)
    if (words[at].size() < length)
      for (const std::string& name : names) {
        Word longer = words[at];
        longer.push_back(name);
        words.push_back(std::move(longer));
      }
  return words;
}

/// The observer definition: for every s in L(G) and t in keep*, P(s)t in P(Lm(G)) (in
/// P(L(G)) when `closed`) implies some u with su in Lm(G) (L(G)) and P(su) = P(s)t, for a
/// deterministic automaton. Whether P(s)t is in P(Lm(G)) depends on t and the set E of
/// states that the strings of projection P(s) reach, whether some u fits on t and the
/// state x that s reaches: s is enumerated breadth-first once per (x, E), and for each t
/// once per pair of state sets it leads E and x's silent closure to. Exact: every string
/// is represented.
inline bool observer_by_definition(const Automaton& a, const std::set<std::string>& keep, bool closed) {
  if (a.initial_state() == kNoState) return true;
  const std::set<std::string> silent = erased_events(a, keep);
  const auto accepts = [&](const std::set<StateId>& states) {
    if (closed) return !states.empty();
    for (StateId x : states)
      if (a.is_marked(x)) return true;
    return false;
  };
  using Sets = std::pair<std::set<StateId>, std::set<StateId>>;  // (promised, given)
  const auto violated = [&](const std::set<StateId>& estimate, StateId x) {
    std::set<Sets> seen{{estimate, silent_closure(a, {x}, silent)}};
    std::vector<Sets> queue(seen.begin(), seen.end());
    for (std::size_t at = 0; at < queue.size(); ++at) {
      const Sets sets = queue[at];
      if (accepts(sets.first) && !accepts(sets.second)) return true;
      for (const std::string& name : keep) {
        Sets next{step(a, sets.first, name, silent), step(a, sets.second, name, silent)};
        if (!next.first.empty() && seen.insert(next).second) queue.push_back(std::move(next));
      }
    }
    return false;
  };
  using Item = std::pair<StateId, std::set<StateId>>;  // (x, E)
  std::set<Item> seen{{a.initial_state(), reached(a, Word{}, silent)}};
  std::vector<Item> queue(seen.begin(), seen.end());
  for (std::size_t at = 0; at < queue.size(); ++at) {
    const Item item = queue[at];
    if (violated(item.second, item.first)) return false;
    for (const Transition& move : a.transitions_from(item.first)) {
      const std::string& name = a.alphabet()[move.event].name;
      Item next{move.target, keep.count(name) ? step(a, item.second, name, silent) : item.second};
      if (seen.insert(next).second) queue.push_back(std::move(next));
    }
  }
  return true;
}

/// OCC by its definition on every string of L(G) (nondeterministic automata too): each
/// one ending with a kept uncontrollable event has no controllable event among the erased
/// ones just before it. Strings are enumerated breadth-first once per (set of states
/// reached, "a controllable erased event since the last kept one"), which fixes their
/// futures here; exact.
inline bool occ_by_definition(const Automaton& a, const std::set<std::string>& keep) {
  const std::set<std::string> none;
  using Key = std::pair<std::set<StateId>, bool>;
  std::set<Key> seen;
  std::vector<Key> queue{{reached(a, Word{}, none), false}};
  seen.insert(queue.front());
  for (std::size_t at = 0; at < queue.size(); ++at) {
    const Key item = queue[at];
    for (const Event& e : a.alphabet()) {
      const std::set<StateId> next = step(a, item.first, e.name, none);
      if (next.empty()) continue;
      const bool kept = keep.count(e.name) != 0;
      if (kept && !e.controllable() && item.second) return false;
      const Key key{next, kept ? false : item.second || e.controllable()};
      if (seen.insert(key).second) queue.push_back(key);
    }
  }
  return true;
}

/// LCC by its definition for a deterministic automaton: after every s in L(G), a kept
/// uncontrollable sigma that follows some erased string u also follows some erased
/// uncontrollable string v. The state reached decides, so s ranges over one string per
/// state; u and v up to n events, enough as a shortest path has fewer than n. Exact.
inline bool lcc_by_definition(const Automaton& a, const std::set<std::string>& keep) {
  if (a.initial_state() == kNoState) return true;
  const std::set<std::string> none;
  std::vector<std::string> erased, erased_uncontrollable;
  for (const Event& e : a.alphabet())
    if (!keep.count(e.name)) {
      erased.push_back(e.name);
      if (!e.controllable()) erased_uncontrollable.push_back(e.name);
    }
  const std::size_t n = a.num_states();
  const std::vector<Word> any = words_up_to(erased, n), uncontrollable = words_up_to(erased_uncontrollable, n);
  const auto follows = [&](StateId x, const std::vector<Word>& words, const std::string& sigma) {
    for (const Word& u : words) {
      std::set<StateId> states{x};
      for (const std::string& name : u) states = step(a, states, name, none);
      if (!step(a, states, sigma, none).empty()) return true;
    }
    return false;
  };
  std::set<std::string> every;
  for (const Event& e : a.alphabet()) every.insert(e.name);
  for (StateId x : silent_closure(a, {a.initial_state()}, every))
    for (const Event& e : a.alphabet())
      if (keep.count(e.name) && !e.controllable() && follows(x, any, e.name) &&
          !follows(x, uncontrollable, e.name))
        return false;
  return true;
}

/// MACH1 of Wonham's small factory: idle -a1-> working -b1-> idle, working -l1-> down
/// -m1-> idle; idle marked, a1 and m1 controllable.
inline Automaton small_factory_machine() {
  return build("MACH1", 3, {{0, "a1", 1}, {1, "b1", 0}, {1, "l1", 2}, {2, "m1", 0}}, {0}, {"a1", "m1"});
}

}  // namespace des::test
