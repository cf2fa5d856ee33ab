// Nonconflict of several automata (de Queiroz & Cury 2000; Wonham 3.6), see
// des/checks/nonconflict.h: explicit product within a bound, else compositional abstraction by
// observation equivalence (Flordal & Malik 2009), O(k) abstraction steps; else, or
// first when asked, the symbolic check on BDDs.

#include "des/checks/nonconflict.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "des/checks/bisimulation.h"
#include "des/checks/nonblocking.h"
#include "des/operations/synchronous_product.h"
#include "des/operations/trim.h"
#include "des/support/error.h"
#include "des/symbolic/symbolic_checks.h"

namespace des {

namespace {

// Saturation is quadratic in the states of an abstraction; beyond this many saturated
// transitions the compositional check gives up rather than exhaust memory.
constexpr std::size_t kMaxSaturated = std::size_t{1} << 25;

std::vector<std::string> event_names(const Automaton& a) {
  std::vector<std::string> names;
  names.reserve(a.alphabet().size());
  for (EventId e = 0; e < a.alphabet().size(); ++e) names.push_back(a.alphabet()[e].name);
  return names;
}

// States reachable by hidden moves alone, the state itself first.
std::vector<std::vector<StateId>> tau_closures(const Automaton& a, EventId tau) {
  const StateId n = a.num_states();
  std::vector<std::vector<StateId>> closure(n);
  std::vector<StateId> seen(n, kNoState);
  std::size_t total = 0;
  for (StateId x = 0; x < n; ++x) {
    std::vector<StateId>& reached = closure[x];
    reached.push_back(x);
    seen[x] = x;
    for (std::size_t head = 0; head < reached.size(); ++head)
      for (const Transition& t : a.transitions_from(reached[head]))
        if (t.event == tau && seen[t.target] != x) {
          seen[t.target] = x;
          reached.push_back(t.target);
        }
    total += reached.size();
    if (total > kMaxSaturated)
      throw ResourceLimit("the hidden-move closure of an abstraction exceeds " +
                          std::to_string(kMaxSaturated) + " pairs");
  }
  return closure;
}

ConflictVerdict explicit_verdict(const std::vector<const Automaton*>& components,
                                 std::size_t bound, Verdict* detail, std::size_t& largest) {
  ProductOptions options;
  options.max_states = bound;
  const Automaton product = synchronous_product(components, options);
  largest = std::max<std::size_t>(largest, product.num_states());
  Verdict verdict = is_nonblocking(product);
  const bool holds = verdict.holds;
  if (detail) *detail = std::move(verdict);
  return holds ? ConflictVerdict::nonconflicting : ConflictVerdict::conflicting;
}

}  // namespace

Automaton hide_and_merge(const Automaton& input, const std::vector<std::string>& keep,
                         const std::string& tau_name) {
  // Unreachable states never matter in a product; states that cannot reach a marked
  // state block in every product, and so do all their successors: their outgoing moves
  // are dropped, so that they all merge into one deadlock.
  const Automaton a = accessible(input);
  const std::vector<std::uint8_t> coreachable = coaccessible_states(a);
  const std::unordered_set<std::string> kept(keep.begin(), keep.end());
  Alphabet alphabet;
  std::vector<EventId> renamed(a.alphabet().size());
  for (EventId e = 0; e < a.alphabet().size(); ++e)
    if (kept.count(a.alphabet()[e].name)) renamed[e] = alphabet.add(a.alphabet()[e]);
  const EventId tau = alphabet.add({tau_name, Control::uncontrollable, false});
  for (EventId e = 0; e < a.alphabet().size(); ++e)
    if (!kept.count(a.alphabet()[e].name)) renamed[e] = tau;

  const StateId n = a.num_states();
  AutomatonBuilder hidden_builder(a.name(), alphabet);
  hidden_builder.add_states(n);
  for (StateId x : a.initial_states()) hidden_builder.add_initial(x);
  for (StateId x = 0; x < n; ++x) {
    hidden_builder.set_marked(x, a.is_marked(x));
    if (!coreachable[x]) continue;
    for (const Transition& t : a.transitions_from(x))
      if (!(renamed[t.event] == tau && t.target == x))
        hidden_builder.add_transition(x, renamed[t.event], t.target);
  }
  const Automaton hidden = std::move(hidden_builder).build();

  // Observation equivalence is strong bisimulation of the saturated moves (x =tau=> y for
  // tau* paths, empty ones included; x =a=> y for tau* a tau*), with "can reach a marked
  // state by hidden moves" as the proposition: the products of equivalent automata
  // with any automaton over the kept events reach the same blocking verdict.
  const std::vector<std::vector<StateId>> closure = tau_closures(hidden, tau);
  AutomatonBuilder saturated_builder(a.name(), alphabet);
  saturated_builder.add_states(n);
  std::size_t saturated = 0;
  for (StateId x = 0; x < n; ++x) {
    bool weakly_marked = false;
    for (StateId y : closure[x]) {
      weakly_marked |= hidden.is_marked(y);
      saturated_builder.add_transition(x, tau, y);
      for (const Transition& t : hidden.transitions_from(y)) {
        if (t.event == tau) continue;
        for (StateId w : closure[t.target]) saturated_builder.add_transition(x, t.event, w);
        saturated += closure[t.target].size();
      }
    }
    saturated += closure[x].size();
    if (saturated > kMaxSaturated)
      throw ResourceLimit("the saturated moves of an abstraction exceed " +
                          std::to_string(kMaxSaturated));
    saturated_builder.set_marked(x, weakly_marked);
  }
  const BisimulationClasses classes = bisimulation_classes(std::move(saturated_builder).build());

  AutomatonBuilder quotient(a.name(), alphabet);
  quotient.add_states(classes.count);
  for (StateId x : hidden.initial_states()) quotient.add_initial(classes.class_of[x]);
  for (StateId x = 0; x < n; ++x) {
    const StateId from = classes.class_of[x];
    if (hidden.is_marked(x)) quotient.set_marked(from);
    for (const Transition& t : hidden.transitions_from(x)) {
      const StateId to = classes.class_of[t.target];
      if (!(t.event == tau && to == from)) quotient.add_transition(from, t.event, to);
    }
  }
  return std::move(quotient).build();
}

ConflictVerdict compositional_nonconflict(const std::vector<const Automaton*>& components,
                                          std::size_t max_states, std::size_t* largest_product) {
  std::size_t largest = 0;
  std::unordered_set<std::string> taken;
  for (const Automaton* c : components)
    for (const std::string& name : event_names(*c)) taken.insert(name);
  std::size_t next_tau = 0;
  const auto fresh_tau = [&] {
    std::string name;
    do name = "tau:" + std::to_string(next_tau++);
    while (taken.count(name));
    return name;
  };
  // How many of the current parts have each event: an event of one part only is local.
  std::unordered_map<std::string, std::size_t> owners;
  const auto count = [&](const Automaton& a, int delta) {
    for (const std::string& name : event_names(a)) owners[name] += static_cast<std::size_t>(delta);
  };
  const auto shared = [&](const Automaton& a) {
    std::vector<std::string> keep;
    for (const std::string& name : event_names(a))
      if (owners[name] > 1) keep.push_back(name);
    return keep;
  };

  std::vector<Automaton> parts;
  for (const Automaton* c : components) {
    if (c->initial_states().empty()) return ConflictVerdict::nonconflicting;  // empty product
    parts.push_back(*c);
    count(*c, +1);
  }
  for (Automaton& part : parts) {
    Automaton merged = hide_and_merge(part, shared(part), fresh_tau());
    count(part, -1);
    count(merged, +1);
    part = std::move(merged);
  }

  while (parts.size() > 1) {
    // The pair with the smallest product bound, ties to the one that hides most events:
    // small abstractions keep every step cheap.
    std::size_t best_i = 0, best_j = 0;
    std::uint64_t best_size = std::numeric_limits<std::uint64_t>::max();
    std::size_t best_hidden = 0;
    bool found = false;
    std::vector<std::unordered_set<std::string>> names(parts.size());
    for (std::size_t i = 0; i < parts.size(); ++i)
      for (const std::string& name : event_names(parts[i])) names[i].insert(name);
    for (std::size_t i = 0; i < parts.size(); ++i)
      for (std::size_t j = i + 1; j < parts.size(); ++j) {
        std::size_t common = 0, hidden = 0;
        for (const std::string& name : names[i])
          if (names[j].count(name)) {
            ++common;
            if (owners[name] == 2) ++hidden;
          }
        if (common == 0) continue;
        const std::uint64_t size =
            std::uint64_t{parts[i].num_states()} * std::uint64_t{parts[j].num_states()};
        if (!found || size < best_size || (size == best_size && hidden > best_hidden)) {
          found = true;
          best_i = i, best_j = j, best_size = size, best_hidden = hidden;
        }
      }
    if (!found) {
      // No events shared: the product is the Cartesian one, nonblocking iff every part
      // is (no part is empty here).
      if (largest_product) *largest_product = largest;
      for (const Automaton& part : parts)
        if (!is_nonblocking(part).holds) return ConflictVerdict::conflicting;
      return ConflictVerdict::nonconflicting;
    }
    ProductOptions options;
    options.max_states = max_states;
    options.naming = StateNaming::never;
    Automaton product = synchronous_product(parts[best_i], parts[best_j], options);
    largest = std::max<std::size_t>(largest, product.num_states());
    count(parts[best_i], -1);
    count(parts[best_j], -1);
    parts.erase(parts.begin() + static_cast<std::ptrdiff_t>(best_j));
    parts.erase(parts.begin() + static_cast<std::ptrdiff_t>(best_i));
    if (product.initial_states().empty()) {
      if (largest_product) *largest_product = largest;
      return ConflictVerdict::nonconflicting;
    }
    count(product, +1);
    Automaton merged = hide_and_merge(product, shared(product), fresh_tau());
    count(product, -1);
    count(merged, +1);
    parts.push_back(std::move(merged));
  }
  if (largest_product) *largest_product = largest;
  return is_nonblocking(parts.front()).holds ? ConflictVerdict::nonconflicting
                                             : ConflictVerdict::conflicting;
}

NonconflictResult check_nonconflict(const std::vector<const Automaton*>& components,
                                    const NonconflictOptions& options) {
  NonconflictResult result;
  const std::size_t explicit_bound =
      options.explicit_states == 0 ? 0
      : options.max_states == 0    ? options.explicit_states
                                   : std::min(options.max_states, options.explicit_states);
  std::string last_limit, symbolic_limit;
  // The symbolic check of one set, with a shortest witness when it conflicts; nothing
  // when it cannot run (`symbolic_limit` says why).
  const auto symbolic = [&](const std::vector<const Automaton*>& set,
                            Verdict* detail) -> std::optional<ConflictVerdict> {
    const auto deterministic = [](const Automaton* a) { return a->is_deterministic(); };
    if (!std::all_of(set.begin(), set.end(), deterministic)) {
      symbolic_limit = "the symbolic check needs deterministic components";
      return std::nullopt;
    }
    try {
      std::size_t peak = 0;
      Verdict verdict = symbolic_is_nonconflicting(set, options.symbolic, &peak);
      result.bdd_nodes_peak = std::max(result.bdd_nodes_peak, peak);
      const bool holds = verdict.holds;
      if (detail) *detail = std::move(verdict);
      return holds ? ConflictVerdict::nonconflicting : ConflictVerdict::conflicting;
    } catch (const ResourceLimit& limit) {
      symbolic_limit = limit.what();
      return std::nullopt;
    }
  };
  // One subset decided, by the engines in the order asked; `method` says which decided.
  // With symbolic_first, the symbolic check is not tried again after the others.
  const auto decide = [&](const std::vector<const Automaton*>& set, Verdict* detail,
                          std::string* method) {
    const auto by = [&](ConflictVerdict verdict, const char* name) {
      if (method) *method = name;
      return verdict;
    };
    if (options.engines == NonconflictEngines::symbolic_first)
      if (const std::optional<ConflictVerdict> v = symbolic(set, detail)) return by(*v, "symbolic");
    if (explicit_bound != 0) {
      try {
        return by(explicit_verdict(set, explicit_bound, detail, result.largest_product), "explicit");
      } catch (const ResourceLimit&) {
      }
    }
    try {
      return by(compositional_nonconflict(set, options.max_states, &result.largest_product),
                "compositional");
    } catch (const ResourceLimit& limit) {
      last_limit = limit.what();
    }
    if (options.engines == NonconflictEngines::staged)
      if (const std::optional<ConflictVerdict> v = symbolic(set, detail)) return by(*v, "symbolic");
    return by(ConflictVerdict::unknown, "compositional");
  };
  // What the symbolic check could not do, appended to an explanation.
  const auto symbolic_note = [&] {
    return options.engines == NonconflictEngines::without_symbolic ? std::string()
                                                                   : "; " + symbolic_limit;
  };
  // A blocking string for a conflict the compositional check found: from the explicit
  // product when it fits the larger witness bound, else from the symbolic check (unless
  // it already failed on this set, first).
  const auto witness = [&](const std::vector<const Automaton*>& set, Verdict& detail) -> bool {
    const std::size_t bound = options.max_states != 0 ? options.max_states : options.witness_states;
    if (bound > explicit_bound) {
      try {
        explicit_verdict(set, bound, &detail, result.largest_product);
        return true;
      } catch (const ResourceLimit&) {
      }
    }
    if (options.engines == NonconflictEngines::staged && symbolic(set, &detail)) return true;
    detail.holds = false;
    detail.witness.clear();
    detail.explanation = "the product blocks (found by composing abstractions); it has more than " +
                         std::to_string(bound) + " states, too many for an explicit blocking string" +
                         symbolic_note();
    return false;
  };

  result.verdict = decide(components, &result.detail, &result.method);
  if (result.verdict == ConflictVerdict::unknown) {
    result.detail.holds = false;
    result.detail.explanation = "undecided: " + last_limit + symbolic_note();
    return result;
  }
  if (result.verdict == ConflictVerdict::nonconflicting) {
    result.detail = {};
    return result;
  }
  if (result.method == "compositional") result.witness_known = witness(components, result.detail);
  if (!options.find_subset) return result;

  // The smallest conflicting subset found: a component blocking by itself, else the
  // first conflicting pair of components sharing an event (pairs without one conflict
  // only through a blocking component), else the inputs reduced one at a time while
  // what is left still conflicts (irreducible for the checks that were decided).
  for (std::size_t i = 0; i < components.size(); ++i) {
    Verdict verdict = is_nonblocking(*components[i]);
    if (!verdict.holds) {
      result.subset = {i};
      result.subset_detail = std::move(verdict);
      return result;
    }
  }
  if (components.size() > 2) {
    std::vector<std::unordered_set<std::string>> names(components.size());
    for (std::size_t i = 0; i < components.size(); ++i)
      for (const std::string& name : event_names(*components[i])) names[i].insert(name);
    for (std::size_t i = 0; i < components.size(); ++i)
      for (std::size_t j = i + 1; j < components.size(); ++j) {
        if (std::none_of(names[i].begin(), names[i].end(),
                         [&](const std::string& name) { return names[j].count(name) != 0; }))
          continue;
        Verdict verdict;
        std::string method;
        if (decide({components[i], components[j]}, &verdict, &method) == ConflictVerdict::conflicting) {
          if (method == "compositional") witness({components[i], components[j]}, verdict);
          result.subset = {i, j};
          result.subset_detail = std::move(verdict);
          return result;
        }
      }
  }
  std::vector<std::size_t> kept(components.size());
  for (std::size_t i = 0; i < kept.size(); ++i) kept[i] = i;
  for (std::size_t i = 0; i < components.size() && kept.size() > 2; ++i) {
    std::vector<const Automaton*> trial;
    std::vector<std::size_t> trial_indices;
    for (std::size_t k : kept)
      if (k != i) trial.push_back(components[k]), trial_indices.push_back(k);
    if (decide(trial, nullptr, nullptr) == ConflictVerdict::conflicting) kept = std::move(trial_indices);
  }
  std::vector<const Automaton*> subset;
  for (std::size_t k : kept) subset.push_back(components[k]);
  std::string method;
  decide(subset, &result.subset_detail, &method);
  if (method == "compositional") witness(subset, result.subset_detail);
  result.subset = std::move(kept);
  return result;
}

}  // namespace des
