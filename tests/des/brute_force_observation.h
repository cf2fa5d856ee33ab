#pragma once
// Test references for the observation checks: the strings of a plant G and of the
// supervised language K = L(G || S), enumerated up to a length bound, and normality and
// observability (its closed and its marking condition) decided on them by definition;
// the plant run under a controller that sees only the observable events; plus replays
// of the checks' witnesses.
// Exponential in the bound; for a handful of events only. Also the small fixtures that
// the normality and observability tests share.

#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "des/build_automaton.h"
#include "des/core/automaton.h"
#include "des/random_automata.h"

namespace des::test {

using Word = std::vector<std::string>;

/// The state `a` reaches by `word`, or kNoState when it cannot execute it; events
/// outside a's alphabet are self-loops when `self_loop_foreign` (a supervisor),
/// impossible otherwise (a plant).
inline StateId end_state(const Automaton& a, const Word& word, bool self_loop_foreign) {
  StateId s = a.initial_state();
  if (s == kNoState) return kNoState;
  for (const std::string& name : word) {
    const EventId e = a.alphabet().find(name);
    if (e == Alphabet::kNoEvent) {
      if (self_loop_foreign) continue;
      return kNoState;
    }
    s = a.successor(s, e);
    if (s == kNoState) return kNoState;
  }
  return s;
}

inline bool accepts(const Automaton& a, const Word& word, bool self_loop_foreign) {
  return end_state(a, word, self_loop_foreign) != kNoState;
}

/// Whether `a` executes `word` into a marked state.
inline bool marks(const Automaton& a, const Word& word, bool self_loop_foreign) {
  const StateId s = end_state(a, word, self_loop_foreign);
  return s != kNoState && a.is_marked(s);
}

/// The setting of one instance: plant G (one component), supervisor S, the events and
/// which of them are observable and controllable.
struct ObservationInstance {
  const Automaton* plant;
  const Automaton* supervisor;
  std::vector<std::string> events;
  std::set<std::string> observable, controllable;

  bool in_plant(const Word& w) const { return accepts(*plant, w, false); }
  /// In the closed behaviour L(G || S).
  bool in_k(const Word& w) const { return in_plant(w) && accepts(*supervisor, w, true); }
  bool in_lm_plant(const Word& w) const { return marks(*plant, w, false); }
  /// In the marked behaviour Lm(G || S), the K of the marking condition.
  bool in_lm_k(const Word& w) const { return in_lm_plant(w) && marks(*supervisor, w, true); }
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
  /// Whether a controller that sees only P lets the plant execute the plant string `w`:
  /// `observer` follows w's observable events from its initial state, and a controllable
  /// event is refused in observer state x when disabled[x] names it. Once an allowed
  /// observable event has no observer move the controller has lost track and refuses
  /// nothing more (true): for a P-supervisor that happens only outside K.
  bool allowed_by(const Automaton& observer, const std::vector<std::set<std::string>>& disabled,
                  const Word& w) const {
    StateId x = observer.initial_state();
    for (const std::string& e : w) {
      if (x == kNoState) return true;
      if (controllable.count(e) && disabled[x].count(e)) return false;
      if (observable.count(e)) x = observer.successor(x, observer.alphabet().find(e));
    }
    return true;
  }
  /// A violation of the marking condition of observability among strings of at most
  /// `length` events: s, s' in L(G || S), P(s) = P(s'), s in Lm(G || S) and s' in
  /// Lm(G) \ Lm(G || S).
  bool marking_violation(std::size_t length) const {
    std::map<Word, int> seen;  // bit 1: some s in Lm(G || S), bit 2: some s' marked by G only
    for (const Word& w : plant_strings(length)) {
      if (!in_k(w) || !in_lm_plant(w)) continue;
      int& bits = seen[project(w)];
      bits |= in_lm_k(w) ? 1 : 2;
      if (bits == 3) return true;
    }
    return false;
  }
};

/// A random instance of the property tests: a plant and a supervisor of three states
/// over `events`, each event observable with probability 1/2 and controllable with
/// `controllable_probability`. Owns its automata; instance() points into them.
struct RandomObservation {
  Automaton g, s;
  std::vector<std::string> events;
  std::set<std::string> observable, controllable;
  ObservationInstance instance() const { return {&g, &s, events, observable, controllable}; }
};

inline RandomObservation random_observation(std::mt19937_64& rng, const std::vector<std::string>& events,
                                            double controllable_probability) {
  RandomAutomatonOptions o;
  o.event_names = events;
  o.states = 3;
  o.density = 0.7;
  RandomObservation r;
  r.g = random_automaton(rng, o);
  o.density = 0.8;
  r.s = random_automaton(rng, o);
  r.events = events;
  for (const std::string& e : events) {
    if (random_chance(rng, 0.5)) r.observable.insert(e);
    if (random_chance(rng, controllable_probability)) r.controllable.insert(e);
  }
  return r;
}

/// Whether `a` executes `word` (self-looping events outside its alphabet) into a marked
/// state.
inline bool accepts_marked(const Automaton& a, const Word& word) {
  StateId s = a.initial_state();
  for (const std::string& name : word) {
    if (s == kNoState) return false;
    const EventId e = a.alphabet().find(name);
    if (e != Alphabet::kNoEvent) s = a.successor(s, e);
  }
  return s != kNoState && a.is_marked(s);
}

/// A violation of relative observability (Cai, Zhang & Wonham 2015) of K = Lm(k) with
/// respect to the ambient C whose closure `ambient` accepts, the plant of `instance`
/// (whose supervisor is k) and its observable events, among strings of at most `length`
/// events: s sigma in K̄, s' in C̄, P(s) = P(s') and s' sigma in L(G) \ K̄ (any event
/// sigma); or, when `marking`, s in K, s' in C̄ ∩ Lm(G) \ K, P(s) = P(s').
inline bool relative_observability_violation(const ObservationInstance& instance,
                                             const Automaton& ambient, std::size_t length,
                                             bool marking = true) {
  const Automaton& k = *instance.supervisor;
  // Per projection: the events K̄ keeps after some string, those C̄ loses after another;
  // whether some string is in K, and some string of C̄ ∩ Lm(G) is not.
  struct Seen {
    std::set<std::string> kept, lost;
    bool in_k = false, misses_k = false;
  };
  std::map<Word, Seen> seen;
  for (const Word& s : instance.plant_strings(length)) {
    if (!accepts(ambient, s, false)) continue;
    Seen& here = seen[instance.project(s)];
    const bool in_closure = instance.in_k(s);
    if (in_closure && accepts_marked(k, s)) here.in_k = true;
    if (accepts_marked(*instance.plant, s) && !(in_closure && accepts_marked(k, s))) here.misses_k = true;
    if (s.size() == length) continue;
    for (const std::string& sigma : instance.events) {
      Word x = s;
      x.push_back(sigma);
      if (!instance.in_plant(x)) continue;
      (in_closure && instance.in_k(x) ? here.kept : here.lost).insert(sigma);
    }
  }
  for (const auto& [projection, here] : seen) {
    if (marking && here.in_k && here.misses_k) return true;
    for (const std::string& sigma : here.kept)
      if (here.lost.count(sigma)) return true;
  }
  return false;
}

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
