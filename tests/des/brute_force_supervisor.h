#pragma once
// Reference answers for supcon and the checks on tiny instances, built without the
// library's product, trim or fixpoint: the reachable product by a plain BFS over tuples,
// the maximal admissible state set by enumerating all 2^n subsets of the product
// (Wonham & Ramadge 1987: the supremal controllable sublanguage is the union of the
// controllable ones). O(2^n * n^2) for a product of n <= 16 states.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "des/core/automaton.h"

namespace des::test {

/// The reachable synchronous product of deterministic components [0, num_plants) plant,
/// the rest specification, with what the plant alone could do at each tuple.
struct BruteProduct {
  std::vector<std::string> events;    // union alphabet, first occurrence order
  std::vector<bool> uncontrollable;   // no component declares the event controllable
  std::vector<std::vector<StateId>> tuples;  // local states per product state
  std::vector<std::string> names;     // "(a,b,...)" from the components' labels
  std::vector<std::vector<StateId>> next;  // [state][event]: successor or kNoState
  std::vector<std::vector<bool>> plant_can;  // [state][event]: plant part executes it
  std::vector<bool> marked;           // every component marked
  std::vector<bool> bad;              // an uncontrollable plant event is refused
  std::vector<std::size_t> depth;     // BFS distance from the initial tuple
  std::size_t num_transitions = 0;

  std::size_t size() const { return tuples.size(); }
};

namespace detail {

/// The target of `event` (local id) from `state`, by scanning the row: the reference
/// must not lean on the library's search.
inline StateId local_step(const Automaton& a, StateId state, EventId event) {
  for (const Transition& t : a.transitions_from(state))
    if (t.event == event) return t.target;
  return kNoState;
}

inline std::string local_label(const Automaton& a, StateId s) {
  return a.has_state_names() ? a.state_names()[s] : std::to_string(s);
}

}  // namespace detail

/// Throws std::invalid_argument for nondeterministic components; a component without an
/// initial state gives the empty product.
inline BruteProduct brute_force_product(const std::vector<const Automaton*>& components,
                                        std::size_t num_plants) {
  BruteProduct p;
  const std::size_t k = components.size();
  std::vector<std::vector<EventId>> local(k);  // [component][global event]
  for (std::size_t c = 0; c < k; ++c) {
    const Automaton& a = *components[c];
    if (a.initial_states().size() > 1)
      throw std::invalid_argument("brute force: several initial states");
    for (StateId s = 0; s < a.num_states(); ++s) {
      const auto row = a.transitions_from(s);
      for (const Transition* t = row.begin(); t != row.end(); ++t)
        if (t + 1 != row.end() && (t + 1)->event == t->event)
          throw std::invalid_argument("brute force: nondeterministic component");
    }
    for (const Event& e : a.alphabet()) {
      std::size_t g = 0;
      while (g < p.events.size() && p.events[g] != e.name) ++g;
      if (g == p.events.size()) {
        p.events.push_back(e.name);
        p.uncontrollable.push_back(true);
      }
      if (e.controllable()) p.uncontrollable[g] = false;
    }
  }
  const std::size_t m = p.events.size();
  for (std::size_t c = 0; c < k; ++c) {
    local[c].assign(m, Alphabet::kNoEvent);
    const Alphabet& alphabet = components[c]->alphabet();
    for (EventId le = 0; le < alphabet.size(); ++le)
      for (std::size_t g = 0; g < m; ++g)
        if (p.events[g] == alphabet[le].name) local[c][g] = le;
  }
  std::vector<StateId> start;
  for (const Automaton* a : components) {
    if (a->initial_states().empty()) return p;
    start.push_back(a->initial_states().front());
  }
  auto find = [&](const std::vector<StateId>& tuple) {
    for (std::size_t s = 0; s < p.tuples.size(); ++s)
      if (p.tuples[s] == tuple) return static_cast<StateId>(s);
    return kNoState;
  };
  auto add = [&](const std::vector<StateId>& tuple, std::size_t depth) {
    p.tuples.push_back(tuple);
    bool marked = true;
    std::string name = "(";
    for (std::size_t c = 0; c < k; ++c) {
      marked = marked && components[c]->is_marked(tuple[c]);
      name += (c ? "," : "") + detail::local_label(*components[c], tuple[c]);
    }
    p.names.push_back(name + ")");
    p.marked.push_back(marked);
    p.depth.push_back(depth);
    return static_cast<StateId>(p.tuples.size() - 1);
  };
  add(start, 0);
  for (std::size_t s = 0; s < p.tuples.size(); ++s) {
    p.next.emplace_back(m, kNoState);
    p.plant_can.emplace_back(m, true);
    bool bad = false;
    for (std::size_t g = 0; g < m; ++g) {
      std::vector<StateId> target = p.tuples[s];
      bool spec_allows = true;
      for (std::size_t c = 0; c < k; ++c) {
        if (local[c][g] == Alphabet::kNoEvent) continue;  // self-loop
        target[c] = detail::local_step(*components[c], p.tuples[s][c], local[c][g]);
        if (target[c] != kNoState) continue;
        if (c < num_plants)
          p.plant_can[s][g] = false;
        else
          spec_allows = false;
      }
      if (p.plant_can[s][g] && !spec_allows && p.uncontrollable[g]) bad = true;
      if (!p.plant_can[s][g] || !spec_allows) continue;
      StateId t = find(target);
      if (t == kNoState) t = add(target, p.depth[s] + 1);
      p.next[s][g] = t;
      ++p.num_transitions;
    }
    p.bad.push_back(bad);
  }
  return p;
}

/// The union of all admissible state sets of `p` as a bit set over its states, and the
/// product transitions inside it. A nonempty S is admissible when it holds the initial
/// state, no bad state, every uncontrollable successor of its states, every state of S
/// is reachable inside S and (unless prefix_closed) reaches a marked state inside S.
struct BruteSupervisor {
  std::uint32_t states = 0;
  std::size_t transitions = 0;
  std::size_t admissible_sets = 0;  // nonempty ones, to see that instances are varied
};

inline BruteSupervisor brute_force_supervisor(const BruteProduct& p, bool prefix_closed) {
  const std::size_t n = p.size();
  if (n > 16) throw std::invalid_argument("brute force: more than 16 product states");
  BruteSupervisor result;
  if (n == 0) return result;
  std::vector<std::uint32_t> successors(n, 0), required(n, 0);
  std::uint32_t bad = 0, marked = 0;
  for (std::size_t s = 0; s < n; ++s) {
    if (p.bad[s]) bad |= 1u << s;
    if (p.marked[s]) marked |= 1u << s;
    for (std::size_t g = 0; g < p.events.size(); ++g) {
      if (p.next[s][g] == kNoState) continue;
      successors[s] |= 1u << p.next[s][g];
      if (p.uncontrollable[g]) required[s] |= 1u << p.next[s][g];
    }
  }
  // Bit 0 is the initial state (BFS numbering), so only odd subsets are candidates.
  for (std::uint32_t set = 1; set < (1u << n); set += 2) {
    if (set & bad) continue;
    bool closed_under_uncontrollable = true;
    for (std::size_t s = 0; s < n && closed_under_uncontrollable; ++s)
      if ((set >> s & 1u) && (required[s] & ~set)) closed_under_uncontrollable = false;
    if (!closed_under_uncontrollable) continue;
    std::uint32_t reached = 1, before = 0;
    while (reached != before) {
      before = reached;
      for (std::size_t s = 0; s < n; ++s)
        if (reached >> s & 1u) reached |= successors[s] & set;
    }
    if (reached != set) continue;
    if (!prefix_closed) {
      std::uint32_t good = set & marked;
      before = 0;
      while (good != before) {
        before = good;
        for (std::size_t s = 0; s < n; ++s)
          if ((set >> s & 1u) && (successors[s] & good)) good |= 1u << s;
      }
      if (good != set) continue;
    }
    result.states |= set;
    ++result.admissible_sets;
  }
  for (std::size_t s = 0; s < n; ++s)
    if (result.states >> s & 1u)
      for (std::size_t g = 0; g < p.events.size(); ++g)
        if (p.next[s][g] != kNoState && (result.states >> p.next[s][g] & 1u))
          ++result.transitions;
  return result;
}

/// Reachable states of any automaton (nondeterministic too) that cannot reach a marked
/// state, each found by its own depth-first search, with BFS distances from the initial
/// states (kNoState distance for unreachable states).
struct BruteBlocking {
  std::vector<bool> blocking;
  std::vector<std::size_t> depth;
  std::size_t shortest = static_cast<std::size_t>(-1);  // least depth of a blocking state
};

inline BruteBlocking brute_force_blocking(const Automaton& a) {
  const StateId n = a.num_states();
  BruteBlocking result;
  result.blocking.assign(n, false);
  result.depth.assign(n, static_cast<std::size_t>(-1));
  std::vector<StateId> queue;
  for (StateId s : a.initial_states())
    if (result.depth[s] != 0) result.depth[s] = 0, queue.push_back(s);
  for (std::size_t head = 0; head < queue.size(); ++head)
    for (const Transition& t : a.transitions_from(queue[head]))
      if (result.depth[t.target] == static_cast<std::size_t>(-1))
        result.depth[t.target] = result.depth[queue[head]] + 1, queue.push_back(t.target);
  for (StateId s : queue) {
    std::vector<bool> seen(n, false);
    std::vector<StateId> stack{s};
    seen[s] = true;
    bool found = false;
    while (!stack.empty() && !found) {
      const StateId x = stack.back();
      stack.pop_back();
      found = a.is_marked(x);
      for (const Transition& t : a.transitions_from(x))
        if (!seen[t.target]) seen[t.target] = true, stack.push_back(t.target);
    }
    result.blocking[s] = !found;
    if (!found && result.depth[s] < result.shortest) result.shortest = result.depth[s];
  }
  return result;
}

}  // namespace des::test
