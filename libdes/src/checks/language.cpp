// Language inclusion and equality by a breadth-first walk of the product of two
// deterministic automata, each completed by an absent state "none" (Cassandras &
// Lafortune, 2.2 and 2.3.3); parents give shortest counterexamples. O(pairs * |Sigma|).
#include "des/checks/language.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>

#include "des/operations/determinize.h"
#include "des/support/error.h"
#include "des/support/hash_mix.h"
#include "des/support/id_index.h"

namespace des {

namespace {

enum class Check { closed_included, marked_included, equal };

enum class Violation { none, closed_a_only, closed_b_only, marked_a_only, marked_b_only };

/// One automaton's transitions with events renumbered into the joint alphabet, each row
/// sorted by joint id so that two rows can be merged.
struct JointRows {
  std::vector<std::uint64_t> offsets;
  std::vector<Transition> transitions;
  const Transition* begin(StateId s) const { return transitions.data() + offsets[s]; }
  const Transition* end(StateId s) const { return transitions.data() + offsets[s + 1]; }
};

JointRows joint_rows(const Automaton& x, const Alphabet& joint) {
  std::vector<EventId> to_joint(x.alphabet().size());
  for (EventId e = 0; e < x.alphabet().size(); ++e) to_joint[e] = joint.find(x.alphabet()[e].name);
  JointRows rows;
  rows.offsets = x.offsets();
  rows.transitions.reserve(x.num_transitions());
  for (const Transition& t : x.transitions()) rows.transitions.push_back({to_joint[t.event], t.target});
  for (StateId s = 0; s < x.num_states(); ++s)
    std::sort(rows.transitions.begin() + static_cast<std::ptrdiff_t>(rows.offsets[s]),
              rows.transitions.begin() + static_cast<std::ptrdiff_t>(rows.offsets[s + 1]),
              [](const Transition& l, const Transition& r) { return l.event < r.event; });
  return rows;
}

std::string display(const Automaton& x, const char* fallback) {
  return x.name().empty() ? std::string(fallback) : "'" + x.name() + "'";
}

std::string explain(Violation v, const Automaton& a, const Automaton& b,
                    const std::vector<std::string>& word, bool missing_entirely) {
  const bool a_side = v == Violation::closed_a_only || v == Violation::marked_a_only;
  const Automaton& has = a_side ? a : b;
  const Automaton& lacks = a_side ? b : a;
  const std::string has_name = display(has, a_side ? "the first automaton" : "the second automaton");
  const std::string lacks_name = display(lacks, a_side ? "the second automaton" : "the first automaton");
  std::string reason;
  if (v == Violation::closed_a_only || v == Violation::closed_b_only) {
    reason = "the string is in the closed language of " + has_name + " but not of " + lacks_name;
    if (!word.empty() && !lacks.alphabet().contains(word.back()))
      reason += " (event '" + word.back() + "' is not in its alphabet)";
  } else {
    reason = "the string is in the marked language of " + has_name + " but not of " + lacks_name;
    if (missing_entirely) reason += " (not even in its closed language)";
  }
  return reason;
}

Verdict product_walk(const Automaton& a_in, const Automaton& b_in, Check check,
                            const LanguageOptions& options) {
  Automaton a_det, b_det;
  const Automaton* a = &a_in;
  const Automaton* b = &b_in;
  if (!a_in.is_deterministic()) a = &(a_det = determinize(a_in, options.max_states));
  if (!b_in.is_deterministic()) b = &(b_det = determinize(b_in, options.max_states));

  Alphabet joint;
  for (const Event& e : a->alphabet()) joint.add(e.name);
  for (const Event& e : b->alphabet()) joint.add(e.name);
  const JointRows rows_a = joint_rows(*a, joint);
  const JointRows rows_b = joint_rows(*b, joint);

  // "none" is one past the last state: the string has left that automaton's closed language.
  const StateId none_a = a->num_states(), none_b = b->num_states();
  auto violation = [&](StateId p, StateId q) {
    const bool in_a = p != none_a, in_b = q != none_b;
    const bool marked_a = in_a && a->is_marked(p), marked_b = in_b && b->is_marked(q);
    switch (check) {
      case Check::closed_included:
        return in_a && !in_b ? Violation::closed_a_only : Violation::none;
      case Check::marked_included:
        return marked_a && !marked_b ? Violation::marked_a_only : Violation::none;
      case Check::equal:
        if (in_a != in_b) return in_a ? Violation::closed_a_only : Violation::closed_b_only;
        if (marked_a != marked_b) return marked_a ? Violation::marked_a_only : Violation::marked_b_only;
        return Violation::none;
    }
    return Violation::none;
  };

  constexpr std::uint32_t kRoot = std::numeric_limits<std::uint32_t>::max();
  std::vector<StateId> pair_a, pair_b;
  std::vector<std::uint32_t> parent;
  std::vector<EventId> via;
  // Pairs are their own keys, found again through pair_a and pair_b.
  detail::IdIndex index;
  const std::uint64_t width = static_cast<std::uint64_t>(none_b) + 1;

  auto result_for = [&](std::uint32_t at, Violation v) {
    Verdict result;
    result.holds = false;
    for (std::uint32_t i = at; parent[i] != kRoot; i = parent[i])
      result.witness.push_back(joint[via[i]].name);
    std::reverse(result.witness.begin(), result.witness.end());
    const bool missing = v == Violation::marked_a_only ? pair_b[at] == none_b
                                                       : pair_a[at] == none_a;
    result.explanation = explain(v, a_in, b_in, result.witness, missing);
    return result;
  };

  // Records the pair if it is new; returns its violation (none for pairs seen before).
  auto visit = [&](StateId p, StateId q, std::uint32_t from, EventId event) {
    const auto next = static_cast<std::uint32_t>(pair_a.size());
    const auto same = [&](std::uint32_t k) { return pair_a[k] == p && pair_b[k] == q; };
    if (!index.insert(detail::mix64(p * width + q), next, same).second) return Violation::none;
    if ((options.max_states != 0 && pair_a.size() >= options.max_states) ||
        pair_a.size() >= std::numeric_limits<std::uint32_t>::max() - 1)
      throw ResourceLimit("language check: the product of " + display(a_in, "the first automaton") +
                          " and " + display(b_in, "the second automaton") + " exceeds " +
                          std::to_string(pair_a.size()) + " state pairs");
    pair_a.push_back(p);
    pair_b.push_back(q);
    parent.push_back(from);
    via.push_back(event);
    return violation(p, q);
  };

  const StateId start_a = a->initial_state() == kNoState ? none_a : a->initial_state();
  const StateId start_b = b->initial_state() == kNoState ? none_b : b->initial_state();
  if (start_a == none_a && start_b == none_b) return {};
  if (Violation v = visit(start_a, start_b, kRoot, 0); v != Violation::none) return result_for(0, v);

  for (std::uint32_t i = 0; i < pair_a.size(); ++i) {
    const StateId p = pair_a[i], q = pair_b[i];
    // Pairs with one side gone are either violations already or, for inclusion, pairs
    // whose a side alone decides; b-only moves never matter for inclusion.
    if (p == none_a || (check == Check::equal && q == none_b)) continue;
    const Transition* x = rows_a.begin(p);
    const Transition* const x_end = rows_a.end(p);
    const Transition* y = q == none_b ? nullptr : rows_b.begin(q);
    const Transition* const y_end = q == none_b ? nullptr : rows_b.end(q);
    while (x != x_end || (check == Check::equal && y != y_end)) {
      StateId next_a = none_a, next_b = none_b;
      EventId event;
      if (y == y_end || (x != x_end && x->event < y->event)) {
        event = x->event;
        next_a = (x++)->target;
      } else if (x == x_end || y->event < x->event) {
        event = y->event;
        next_b = (y++)->target;
        if (check != Check::equal) continue;
      } else {
        event = x->event;
        next_a = (x++)->target;
        next_b = (y++)->target;
      }
      const auto at = static_cast<std::uint32_t>(pair_a.size());
      if (Violation v = visit(next_a, next_b, i, event); v != Violation::none)
        return result_for(at, v);
    }
  }
  return {};
}

}  // namespace

Verdict closed_language_included(const Automaton& a, const Automaton& b,
                                        const LanguageOptions& options) {
  return product_walk(a, b, Check::closed_included, options);
}

Verdict marked_language_included(const Automaton& a, const Automaton& b,
                                        const LanguageOptions& options) {
  return product_walk(a, b, Check::marked_included, options);
}

Verdict languages_equal(const Automaton& a, const Automaton& b,
                               const LanguageOptions& options) {
  return product_walk(a, b, Check::equal, options);
}

}  // namespace des
