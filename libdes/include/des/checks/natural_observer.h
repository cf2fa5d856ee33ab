#pragma once
// Whether the natural projection P onto kept events is an Lm(G)-observer (Wong & Wonham
// 1996) or an L(G)-observer. The test is a congruence closure: O(m log n + n + m) for n
// states and m transitions; a counterexample is then searched among pairs of states
// reached by strings of one projection, O(n m) in the worst case.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "des/core/automaton.h"
#include "des/core/verdict.h"

namespace des {

/// One flag per event of `a`'s alphabet, 1 for the events named in `keep` (empty names
/// skipped). Throws InputError(source, "", ...) naming the first name `a` does not have.
std::vector<std::uint8_t> kept_event_mask(const Automaton& a, const std::vector<std::string>& keep,
                                          const std::string& source);

/// The verdict of a check on a projection, with the counterexample's projected parts.
struct ProjectionVerdict {
  /// witness: the string s; look_alike (observer only): a string s' with P(s') = P(s)
  /// that goes on to complete the continuation; explanation: what they show.
  Verdict verdict;
  /// P(s).
  std::vector<std::string> projection;
  /// observer: t, the projected continuation that P(s)t in P(Lm(G)) promises and no
  /// continuation of s gives; lcc: the string u sigma of the definition.
  std::vector<std::string> continuation;
};

/// Which language the observer property is about. marked: the Lm(G)-observer, for every
/// s in L(G) and t in kept*, P(s)t in P(Lm(G)) implies su in Lm(G) and P(su) = P(s)t for
/// some u. closed: the same with L(G) in place of Lm(G) (every state taken as marked).
enum class ObserverLanguage { marked, closed };

/// The observer test without a counterexample: O(m log n). `a` deterministic
/// (ModelError otherwise); `kept` as kept_event_mask gives it.
bool is_natural_observer(const Automaton& a, const std::vector<std::uint8_t>& kept,
                         ObserverLanguage language = ObserverLanguage::marked);

/// A counterexample as event ids of `a`: P(string) = P(look_alike); look_alike followed
/// by `completion` is in Lm(G) (in L(G) for the closed language), and `continuation`, the
/// kept events of `completion`, is the t that no continuation of `string` projects to.
struct ObserverViolation {
  std::vector<EventId> string, look_alike, completion, continuation;
};

/// A counterexample, or none when P is an observer. Searches the pairs of states reached
/// by strings with one projection, breadth-first, so `string` is among the shortest;
/// `max_pairs` > 0 bounds them (ResourceLimit beyond).
std::optional<ObserverViolation> find_observer_violation(const Automaton& a,
                                                         const std::vector<std::uint8_t>& kept,
                                                         ObserverLanguage language,
                                                         std::size_t max_pairs = 0);

/// is_natural_observer and, when it fails, find_observer_violation in names.
ProjectionVerdict check_natural_observer(const Automaton& a, const std::vector<std::uint8_t>& kept,
                                         ObserverLanguage language = ObserverLanguage::marked,
                                         std::size_t max_pairs = 0);

}  // namespace des
