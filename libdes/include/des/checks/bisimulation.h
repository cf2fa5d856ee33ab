#pragma once
// Strong bisimulation of labelled automata, deterministic or not, with "marked" as the one
// atomic proposition (Milner, Communication and Concurrency, 1989): coarsest stable
// partition by Paige-Tarjan refinement, O(m log n); distinguishing Hennessy-Milner
// formulas read off the refinement history, O(log n) per explored pair of states.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "des/core/automaton.h"

namespace des {

/// A Hennessy-Milner formula over event names. `marked` holds in marked states, `<e>f` in
/// states with an e-successor satisfying f.
struct HmlFormula {
  enum class Kind : std::uint8_t { truth, marked, negation, conjunction, diamond };
  Kind kind = Kind::truth;
  std::string event;                // diamond only
  std::vector<HmlFormula> operands;  // negation and diamond: one; conjunction: two or more
};

/// `true`, `false`, `marked`, `!f`, `<e>f`, `[e]f` (for !<e>!f), `(f & g & ...)` (no
/// parentheses at the top). Negations are pushed into boxes, except that !<e>true stays.
/// Event names other than [A-Za-z0-9_.]+ are written in double quotes, a backslash
/// before each quote or backslash inside.
std::string to_string(const HmlFormula& formula);

/// The classes of the largest bisimulation on the states of one automaton (marked and
/// unmarked states never related), numbered in the order of their smallest state.
struct BisimulationClasses {
  std::vector<std::uint32_t> class_of;  // one per state
  std::uint32_t count = 0;
};

/// Throws ResourceLimit beyond 2^32 - 2 transitions.
BisimulationClasses bisimulation_classes(const Automaton& a);

/// The bisimulation quotient: one state per class (numbered as in bisimulation_classes,
/// so unreachable states are kept, merged by class), marked when its members are, initial
/// when one of its members is, with the transitions of its members between classes. It is
/// bisimilar to `a` and has a's name and alphabet; states are anonymous.
Automaton bisimulation_quotient(const Automaton& a);

struct BisimulationOptions {
  /// Bound on the search for a distinguishing formula: on the state pairs it explains
  /// and on the operators of the formula. Beyond it the verdict carries no formula.
  std::size_t max_formula_size = 10000;
};

struct BisimulationVerdict {
  bool bisimilar = true;
  /// When not bisimilar: holds in some initial state of one automaton and in no initial
  /// state of the other (of `a` when holds_in_a). Absent beyond max_formula_size.
  std::optional<HmlFormula> formula;
  bool holds_in_a = true;
  /// When not bisimilar and both automata are deterministic: a shortest string in the
  /// closed or marked language of one automaton and not of the other.
  std::optional<std::vector<std::string>> witness;
  /// One sentence on where the formula holds and what the witness shows.
  std::string explanation;
  /// Bisimulation classes of the disjoint union of the two automata.
  std::uint32_t blocks = 0;
};

/// Whether every initial state of `a` is bisimilar to an initial state of `b` and vice
/// versa, events matched by name (an event missing from one alphabet never occurs there).
/// Throws ResourceLimit when the two automata together exceed 2^32 - 2 states or
/// transitions.
BisimulationVerdict bisimilar(const Automaton& a, const Automaton& b,
                              const BisimulationOptions& options = {});

}  // namespace des
