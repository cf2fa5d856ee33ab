#pragma once
// The scalable synthesis families of the benchmarks, as automata: Wonham's transfer
// line of machines and buffers generalised to N machines, Dijkstra's dining
// philosophers, and users of a shared resource (docs/benchmarks.md gives the closed
// forms of their supervisors). Shared by the generator and the tests. O(N * K).

#include <string>
#include <utility>
#include <vector>

#include "des/core/automaton.h"

namespace des::bench {

struct Problem {
  std::string name;
  std::vector<Automaton> plants, specs;
};

inline std::string indexed(const std::string& prefix, unsigned i) { return prefix + std::to_string(i); }

using Events = std::vector<std::pair<std::string, Control>>;

/// A counter 0..capacity: `up` events increment it, `down` events decrement it, 0 is
/// initial and marked. Buffers and the resource are such counters.
inline Automaton counter(const std::string& name, unsigned capacity, const Events& up,
                  const Events& down) {
  AutomatonBuilder b(name);
  std::vector<EventId> up_ids, down_ids;
  for (const auto& [event, control] : up) up_ids.push_back(b.add_event({event, control}));
  for (const auto& [event, control] : down) down_ids.push_back(b.add_event({event, control}));
  for (unsigned c = 0; c <= capacity; ++c) b.add_state(std::to_string(c));
  b.add_initial(0);
  b.set_marked(0);
  for (StateId c = 0; c < capacity; ++c) {
    for (EventId e : up_ids) b.add_transition(c, e, c + 1);
    for (EventId e : down_ids) b.add_transition(c + 1, e, c);
  }
  return std::move(b).build();
}

/// States in a cycle, the i-th event leading from state i to state i+1; the first state
/// is initial and marked.
inline Automaton cycle(const std::string& name, const std::vector<std::string>& states,
                const Events& events) {
  AutomatonBuilder b(name);
  for (const std::string& s : states) b.add_state(s);
  b.add_initial(0);
  b.set_marked(0);
  const auto n = static_cast<StateId>(states.size());
  for (StateId s = 0; s < n; ++s)
    b.add_transition(s, b.add_event({events[s].first, events[s].second}), (s + 1) % n);
  return std::move(b).build();
}

// Machine i starts (s_i, controllable) by taking a part from buffer i-1 and finishes
// (f_i, uncontrollable) by putting it into buffer i; machine 1 takes its parts from
// outside and machine N delivers them outside. The specification: no buffer underflows
// (s_i disabled on an empty buffer) or overflows (f_i would, so s_i must not start it).
inline Problem transfer_line(unsigned n, unsigned k) {
  Problem p{"transfer line of " + std::to_string(n) + " machines, buffers of capacity " +
                std::to_string(k),
            {},
            {}};
  for (unsigned i = 1; i <= n; ++i)
    p.plants.push_back(cycle(indexed("M", i), {"idle", "working"},
                             {{indexed("s", i), Control::controllable},
                              {indexed("f", i), Control::uncontrollable}}));
  for (unsigned i = 1; i < n; ++i)
    p.specs.push_back(counter(indexed("B", i), k, {{indexed("f", i), Control::uncontrollable}},
                              {{indexed("s", i + 1), Control::controllable}}));
  return p;
}

// Philosopher i (plant) takes fork i on the left (l_i), then fork i+1 on the right (r_i),
// eats, and puts both back (p_i, uncontrollable). The specification is the forks: fork j
// is held by philosopher j (left) or j-1 (right), never both. When every philosopher
// holds a left fork nobody can go on; the nonblocking requirement removes that state.
inline Problem philosophers(unsigned n) {
  Problem p{std::to_string(n) + " dining philosophers", {}, {}};
  const auto l = [](unsigned i) { return indexed("l", i); };
  const auto r = [](unsigned i) { return indexed("r", i); };
  const auto put = [](unsigned i) { return indexed("p", i); };
  for (unsigned i = 1; i <= n; ++i)
    p.plants.push_back(cycle(indexed("P", i), {"think", "has_left", "eating"},
                             {{l(i), Control::controllable},
                              {r(i), Control::controllable},
                              {put(i), Control::uncontrollable}}));
  for (unsigned j = 1; j <= n; ++j) {
    const unsigned prev = j == 1 ? n : j - 1;  // fork j is the right fork of philosopher j-1
    AutomatonBuilder b(indexed("F", j));
    const EventId take_left = b.add_event({l(j), Control::controllable}),
                  take_right = b.add_event({r(prev), Control::controllable}),
                  put_left = b.add_event({put(j), Control::uncontrollable}),
                  put_right = b.add_event({put(prev), Control::uncontrollable});
    const StateId free = b.add_state("free"), mine = b.add_state(indexed("held_by_", j)),
                  theirs = b.add_state(indexed("held_by_", prev));
    b.add_initial(free);
    b.set_marked(free);
    b.add_transition(free, take_left, mine);
    b.add_transition(mine, put_left, free);
    b.add_transition(free, take_right, theirs);
    b.add_transition(theirs, put_right, free);
    p.specs.push_back(std::move(b).build());
  }
  return p;
}

// User i requests the resource (r_i, controllable); the resource grants it on its own
// (g_i, uncontrollable) and the user releases it (e_i, uncontrollable). The
// specification is the capacity: at most k users hold it. A grant cannot be refused, so
// the supervisor must keep requests from outnumbering the free capacity.
inline Problem shared_resource(unsigned n, unsigned k) {
  Problem p{std::to_string(n) + " users of a resource of capacity " + std::to_string(k), {}, {}};
  Events grants, releases;
  for (unsigned i = 1; i <= n; ++i) {
    p.plants.push_back(cycle(indexed("U", i), {"idle", "waiting", "using"},
                             {{indexed("r", i), Control::controllable},
                              {indexed("g", i), Control::uncontrollable},
                              {indexed("e", i), Control::uncontrollable}}));
    grants.emplace_back(indexed("g", i), Control::uncontrollable);
    releases.emplace_back(indexed("e", i), Control::uncontrollable);
  }
  p.specs.push_back(counter("RESOURCE", k, grants, releases));
  return p;
}

}  // namespace des::bench
