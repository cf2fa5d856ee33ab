#pragma once
// Test references for the observation checks: the strings of a plant G and of the
// supervised language K = L(G || S), enumerated up to a length bound, and normality and
// observability decided on them by definition; plus replays of the checks' witnesses.
// Exponential in the bound; for a handful of events only. Also the small fixtures that
// the normality and observability tests share.

#include <map>
#include <set>
#include <string>
#include <vector>

#include "des/automaton.h"
#include "des/build_automaton.h"

namespace des::test {

using Word = std::vector<std::string>;

/// Whether `a` can execute `word`; events outside a's alphabet are self-loops when
/// `self_loop_foreign` (a supervisor), impossible otherwise (a plant).
inline bool accepts(const Automaton& a, const Word& word, bool self_loop_foreign) {
  StateId s = a.initial_state();
  if (s == kNoState) return false;
  for (const std::string& name : word) {
    const EventId e = a.alphabet().find(name);
    if (e == Alphabet::kNoEvent) {
      if (self_loop_foreign) continue;
      return false;
    }
    s = a.successor(s, e);
    if (s == kNoState) return false;
  }
  return true;
}

/// The setting of one instance: plant G (one component), supervisor S, the events and
/// which of them are observable and controllable.
struct ObservationInstance {
  const Automaton* plant;
  const Automaton* supervisor;
  std::vector<std::string> events;
  std::set<std::string> observable, controllable;

  bool in_plant(const Word& w) const { return accepts(*plant, w, false); }
  bool in_k(const Word& w) const { return in_plant(w) && accepts(*supervisor, w, true); }
  Word project(const Word& w) const {
    Word p;
    for (const std::string& e : w)
      if (observable.count(e)) p.push_back(e);
    return p;
  }
  /// Every string of L(G) up to `length` events (L(G) is prefix-closed, so extending
  /// the strings of L(G) only finds them all).
  std::vector<Word> plant_strings(std::size_t length) const {
    std::vector<Word> all, frontier;
    if (plant->initial_state() == kNoState) return all;
    frontier.push_back({});
    all.push_back({});
    for (std::size_t n = 0; n < length; ++n) {
      std::vector<Word> next;
      for (const Word& w : frontier)
        for (const std::string& e : events) {
          Word x = w;
          x.push_back(e);
          if (in_plant(x)) next.push_back(x);
        }
      all.insert(all.end(), next.begin(), next.end());
      frontier = std::move(next);
    }
    return all;
  }
  /// A violation of normality among strings of at most `length` events: s in L(G) \ K
  /// and t in K with P(s) = P(t).
  bool normality_violation(std::size_t length) const {
    std::set<Word> k_projections;
    const std::vector<Word> strings = plant_strings(length);
    for (const Word& w : strings)
      if (in_k(w)) k_projections.insert(project(w));
    for (const Word& w : strings)
      if (!in_k(w) && k_projections.count(project(w))) return true;
    return false;
  }
  /// A violation of observability with s, s' of at most `length` - 1 events: s, s' in K,
  /// P(s) = P(s'), sigma controllable, s sigma in K, s' sigma in L(G) \ K.
  bool observability_violation(std::size_t length) const {
    // For each projection and controllable sigma: is sigma enabled in K after some
    // string of that projection, and disabled by K but not G after another?
    std::map<std::pair<Word, std::string>, int> seen;  // bit 1: enabled in K, bit 2: cut
    for (const Word& s : plant_strings(length - 1)) {
      if (!in_k(s)) continue;
      for (const std::string& sigma : controllable) {
        Word x = s;
        x.push_back(sigma);
        int& bits = seen[{project(s), sigma}];
        if (in_k(x)) bits |= 1;
        else if (in_plant(x)) bits |= 2;
        if (bits == 3) return true;
      }
    }
    return false;
  }
};

/// Attributes for the checks: exactly `observable` observable, `controllable` controllable.
inline Alphabet attributes(const std::vector<std::string>& events,
                           const std::set<std::string>& observable,
                           const std::set<std::string>& controllable) {
  Alphabet alphabet;
  for (const std::string& name : events) {
    Event e{name};
    e.observable = observable.count(name) != 0;
    e.control = controllable.count(name) ? Control::controllable : Control::uncontrollable;
    alphabet.add(e);
  }
  return alphabet;
}

/// L(G) = {e, a, ab, b} and K = {e, a, ab}.
inline Automaton plant_ab_b() {
  return build("G", 4, {{0, "a", 1}, {1, "b", 2}, {0, "b", 3}}, {2, 3});
}
inline Automaton spec_ab() { return build("K", 3, {{0, "a", 1}, {1, "b", 2}}, {2}); }

}  // namespace des::test
