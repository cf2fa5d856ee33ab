// Symbolic attractor ranks against the explicit ones: on a hand-made product with known
// ranks, on random products of 2-3 components explored tuple by tuple here (every tuple
// of the Cartesian product, reachable or not, compared), and on symbolic supervisors,
// random and of the benchmark families, whose explicit closed loop is paired with the
// components' tuples by running a GuardedSupervisor in lockstep.

#include <catch2/catch.hpp>

#include "build_automaton.h"

#include <algorithm>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "des/operations/synchronous_product.h"
#include "des/random_automata.h"
#include "des/support/error.h"
#include "des/symbolic/symbolic_attractor.h"
#include "des/symbolic/symbolic_supcon.h"
#include "des/synthesis/attractor.h"
#include "des/synthesis/supcon.h"
#include "des/synthesis/supervisor.h"
#include "families.h"

using namespace des;

namespace {


// A closed loop and the local states of each of its states.
struct TupleLoop {
  Automaton loop;
  std::vector<std::vector<StateId>> tuples;
};

// The synchronous product by breadth-first search over tuples, written out here so that
// the tuple of each state is known: an event moves every component that has it, when
// all of them can.
TupleLoop tuple_product(const std::vector<const Automaton*>& components) {
  const Alphabet alphabet = union_alphabet(components);
  std::vector<std::vector<std::pair<std::size_t, EventId>>> participants(alphabet.size());
  for (std::size_t c = 0; c < components.size(); ++c)
    for (EventId g = 0; g < alphabet.size(); ++g) {
      const EventId local = components[c]->alphabet().find(alphabet[g].name);
      if (local != Alphabet::kNoEvent) participants[g].emplace_back(c, local);
    }
  TupleLoop out;
  std::map<std::vector<StateId>, StateId> id;
  std::vector<std::vector<StateId>> queue;
  std::vector<std::vector<StateId>> initial(1);
  for (const Automaton* c : components) {
    if (c->initial_states().empty()) return {AutomatonBuilder("empty", alphabet).build(), {}};
    initial[0].push_back(c->initial_state());
  }
  AutomatonBuilder b("loop", alphabet);
  const auto intern = [&](const std::vector<StateId>& tuple) {
    const auto [it, added] = id.emplace(tuple, b.num_states());
    if (added) {
      b.add_states(1);
      out.tuples.push_back(tuple);
      bool marked = true;
      for (std::size_t c = 0; c < components.size(); ++c)
        marked = marked && components[c]->is_marked(tuple[c]);
      b.set_marked(it->second, marked);
    }
    return it->second;
  };
  b.add_initial(intern(initial[0]));
  for (StateId s = 0; s < out.tuples.size(); ++s) {
    for (EventId g = 0; g < alphabet.size(); ++g) {
      if (participants[g].empty()) continue;
      std::vector<StateId> next = out.tuples[s];
      bool enabled = true;
      for (const auto& [c, local] : participants[g]) {
        const StateId t = components[c]->successor(next[c], local);
        enabled = enabled && t != kNoState;
        if (enabled) next[c] = t;
      }
      if (enabled) b.add_transition(s, g, intern(next));
    }
  }
  out.loop = std::move(b).build();
  return out;
}

// Events are "e<i>" everywhere, each with one controllability for the whole instance;
// a component has each event with probability 0.75 (at least one).
Automaton component(std::mt19937_64& rng, const std::string& name,
                    const std::vector<Control>& controls, StateId states, double density,
                    double marked) {
  test::RandomAutomatonOptions o;
  o.states = states;
  o.density = density;
  o.marked_probability = marked;
  for (std::size_t e = 0; e < controls.size(); ++e)
    if (test::random_chance(rng, 0.75)) o.event_names.push_back("e" + std::to_string(e));
  if (o.event_names.empty()) o.event_names.push_back("e0");
  Automaton a = test::random_automaton(rng, o);
  a.set_name(name);
  for (EventId e = 0; e < a.alphabet().size(); ++e)
    a.alphabet()[e].control = controls.at(std::stoul(a.alphabet()[e].name.substr(1)));
  return a;
}

std::vector<Control> random_controls(std::mt19937_64& rng, std::size_t events) {
  std::vector<Control> controls;
  for (std::size_t e = 0; e < events; ++e)
    controls.push_back(test::random_chance(rng, 0.5) ? Control::controllable
                                                     : Control::uncontrollable);
  return controls;
}

SymbolicOptions engine(std::size_t i) {
  SymbolicOptions o;
  o.order = i % 2 == 0 ? VariableOrder::given : VariableOrder::force;
  o.schedule = i / 2 % 2 == 0 ? ImageSchedule::chaining : ImageSchedule::breadth_first;
  o.reorder = i % 5 == 4;
  return o;
}

std::optional<std::size_t> ranked(std::size_t rank) {
  return rank == kNoRank ? std::nullopt : std::optional<std::size_t>(rank);
}

std::size_t num_ranked(const std::vector<std::size_t>& ranks) {
  std::size_t n = 0;
  for (std::size_t r : ranks) n += r != kNoRank;
  return n;
}

struct Problem {
  std::vector<Automaton> plants, specs;
  std::vector<const Automaton*> components() const {
    std::vector<const Automaton*> out = pointers(plants);
    for (const Automaton& a : specs) out.push_back(&a);
    return out;
  }
};

// One or two plants of 3-6 and 2-3 states, one or two specifications of 2-4 and 1-2.
Problem random_problem(std::mt19937_64& rng) {
  const std::vector<Control> controls =
      random_controls(rng, static_cast<std::size_t>(3 + test::random_below(rng, 3)));
  Problem p;
  p.plants.push_back(component(rng, "G1", controls,
                               static_cast<StateId>(3 + test::random_below(rng, 4)), 0.7, 0.3));
  if (test::random_chance(rng, 0.3))
    p.plants.push_back(component(rng, "G2", controls,
                                 static_cast<StateId>(2 + test::random_below(rng, 2)), 0.6, 0.6));
  p.specs.push_back(component(rng, "E1", controls,
                              static_cast<StateId>(2 + test::random_below(rng, 3)), 0.7, 0.7));
  if (test::random_chance(rng, 0.2))
    p.specs.push_back(component(rng, "E2", controls,
                                static_cast<StateId>(1 + test::random_below(rng, 2)), 0.7, 0.7));
  return p;
}

// The closed loop that a GuardedSupervisor runs, from the initial state, with the tuple
// of each state: the reference semantics of the guards.
TupleLoop guarded_loop(const std::vector<const Automaton*>& components,
                       const SymbolicSupervisor& supervisor) {
  GuardedSupervisor run(components, supervisor);
  AutomatonBuilder b("guarded", supervisor.alphabet);
  TupleLoop out;
  std::map<std::vector<StateId>, StateId> id;
  // `run` stands at the tuple being interned.
  const auto intern = [&]() {
    const auto [it, added] = id.emplace(run.local_states(), b.num_states());
    if (added) {
      b.add_states(1);
      b.set_marked(it->second, run.is_marked());
      out.tuples.push_back(run.local_states());
    }
    return it->second;
  };
  if (supervisor.diagram.contains(supervisor.states, run.local_states().data()))
    b.add_initial(intern());
  for (StateId s = 0; s < out.tuples.size(); ++s)
    for (EventId g = 0; g < supervisor.alphabet.size(); ++g) {
      run.set_local_states(out.tuples[s]);
      if (run.step(g)) b.add_transition(s, g, intern());
    }
  out.loop = std::move(b).build();
  return out;
}

// Pairs each state of `supervisor` (the explicit one built from `symbolic`) with the
// components' tuple by running the guarded supervisor along every transition from the
// initial state; requires that both enable the same events everywhere.
std::vector<std::vector<StateId>> supervisor_tuples(const std::vector<const Automaton*>& components,
                                                    const SymbolicSupervisor& symbolic,
                                                    const Automaton& supervisor) {
  std::vector<std::vector<StateId>> tuples(supervisor.num_states());
  if (supervisor.num_states() == 0) return tuples;
  GuardedSupervisor run(components, symbolic);
  std::vector<std::uint8_t> seen(supervisor.num_states(), 0);
  std::vector<StateId> queue{supervisor.initial_state()};
  tuples[queue[0]] = run.local_states();
  seen[queue[0]] = 1;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const StateId s = queue[head];
    for (EventId g = 0; g < symbolic.alphabet.size(); ++g) {
      run.set_local_states(tuples[s]);
      const StateId t = supervisor.successor(s, g);
      REQUIRE(run.is_enabled(g) == (t != kNoState));
      if (t == kNoState) continue;
      REQUIRE(run.step(g));
      if (!seen[t]) {
        seen[t] = 1;
        tuples[t] = run.local_states();
        queue.push_back(t);
      } else {
        REQUIRE(tuples[t] == run.local_states());
      }
    }
  }
  REQUIRE(queue.size() == supervisor.num_states());
  return tuples;
}

// The symbolic ranks of a supervisor's closed loop against attractor_ranks on its
// explicit form, state by state; returns the explicit ranks.
std::vector<std::size_t> require_same_supervisor_ranks(const std::vector<Automaton>& plants,
                                                       const std::vector<Automaton>& specs,
                                                       const SymbolicOptions& synthesis,
                                                       const SymbolicOptions& attraction) {
  SymbolicSupconOptions options;
  options.engine = synthesis;
  options.explicit_states = 1000000;
  options.naming = StateNaming::never;
  const SymbolicSupconResult supervisor =
      symbolic_supcon(pointers(plants), pointers(specs), options);
  REQUIRE(supervisor.explicit_supervisor.has_value());
  const Automaton& loop = *supervisor.explicit_supervisor;
  std::vector<const Automaton*> components = pointers(plants);
  for (const Automaton& a : specs) components.push_back(&a);
  const std::vector<std::vector<StateId>> tuples =
      supervisor_tuples(components, supervisor.supervisor, loop);
  const std::vector<std::size_t> expected = attractor_ranks(loop);
  const SymbolicRanks got = symbolic_attractor(components, supervisor.supervisor, attraction);
  CHECK(got.reachable_states == std::to_string(loop.num_states()));
  CHECK(got.ranked_states == std::to_string(num_ranked(expected)));
  for (StateId s = 0; s < loop.num_states(); ++s) {
    CAPTURE(s);
    REQUIRE(got.rank(tuples[s].data()) == expected[s]);
  }
  CHECK(got.initial_rank ==
        (loop.num_states() == 0 ? std::nullopt : ranked(expected[loop.initial_state()])));
  return expected;
}

}  // namespace

TEST_CASE("symbolic attractor: a vehicle waits for a gust or moves, by hand") {
  // The vehicle V moves by a (controllable) 0 -> 1 -> 2 -> 3; a gust u (uncontrollable),
  // which the environment E has once (0 -> 1), carries it from 0 straight to 3.
  AutomatonBuilder v("V");
  const EventId a = v.add_event({"a", Control::controllable});
  const EventId u = v.add_event({"u", Control::uncontrollable});
  v.add_states(4);
  v.add_initial(0);
  v.set_marked(3);
  v.add_transition(0, a, 1);
  v.add_transition(1, a, 2);
  v.add_transition(2, a, 3);
  v.add_transition(0, u, 3);
  const Automaton vehicle = std::move(v).build();
  for (const bool calm_marked : {true, false}) {
    CAPTURE(calm_marked);
    AutomatonBuilder e("E");
    const EventId gust = e.add_event({"u", Control::uncontrollable});
    e.add_states(2);
    e.add_initial(0);
    e.set_marked(0, calm_marked);
    e.set_marked(1);
    e.add_transition(0, gust, 1);
    const Automaton environment = std::move(e).build();
    const SymbolicRanks got = symbolic_attractor({&vehicle, &environment});
    const auto rank = [&](StateId x, StateId y) {
      const StateId local[] = {x, y};
      return got.rank(local);
    };
    // (0,0): a to (1,0) or the gust to (3,1), marked: waiting wins, rank 1 either way.
    CHECK(rank(0, 0) == 1);
    CHECK(rank(3, 1) == 0);
    CHECK(got.reachable_states == "5");
    if (calm_marked) {
      CHECK(rank(1, 0) == 2);
      CHECK(rank(2, 0) == 1);
      CHECK(rank(3, 0) == 0);
      CHECK(got.ranked_states == "5");
      CHECK(got.layers.size() == 3);
    } else {
      // (3,0) is a deadlock that is not marked, so the vehicle's own way leads nowhere.
      CHECK(rank(1, 0) == kNoRank);
      CHECK(rank(2, 0) == kNoRank);
      CHECK(rank(3, 0) == kNoRank);
      CHECK(got.ranked_states == "2");
      CHECK(got.layers.size() == 2);
    }
    CHECK(rank(1, 1) == kNoRank);  // not reachable
    CHECK(got.initial_rank == std::optional<std::size_t>(1));
  }
}

TEST_CASE("symbolic attractor ranks equal the explicit ones on random products") {
  std::mt19937_64 rng(0x5a77ac7);
  constexpr int kRounds = 2000;
  std::size_t states = 0, unranked = 0, deep = 0, mixed = 0;
  for (int round = 0; round < kRounds; ++round) {
    CAPTURE(round);
    const std::vector<Control> controls =
        random_controls(rng, static_cast<std::size_t>(3 + test::random_below(rng, 3)));
    std::vector<Automaton> automata;
    const auto k = static_cast<std::size_t>(2 + test::random_below(rng, 2));
    for (std::size_t c = 0; c < k; ++c)
      automata.push_back(component(rng, "C" + std::to_string(c), controls,
                                   static_cast<StateId>(2 + test::random_below(rng, 5)),
                                   0.4 + 0.1 * static_cast<double>(test::random_below(rng, 5)),
                                   0.1 + 0.1 * static_cast<double>(test::random_below(rng, 3))));
    const std::vector<const Automaton*> components = pointers(automata);
    const TupleLoop product = tuple_product(components);
    const std::vector<std::size_t> expected = attractor_ranks(product.loop);
    const SymbolicRanks got =
        symbolic_attractor(components, engine(static_cast<std::size_t>(round)));
    CHECK(got.reachable_states == std::to_string(product.loop.num_states()));
    CHECK(got.ranked_states == std::to_string(num_ranked(expected)));
    CHECK(got.initial_rank == ranked(expected[product.loop.initial_state()]));
    std::map<std::vector<StateId>, std::size_t> rank_of;
    for (StateId s = 0; s < product.loop.num_states(); ++s)
      rank_of[product.tuples[s]] = expected[s];
    // Every tuple of the Cartesian product: the unreachable ones have no rank.
    std::vector<StateId> tuple(k, 0);
    while (true) {
      const auto it = rank_of.find(tuple);
      CAPTURE(tuple);
      REQUIRE(got.rank(tuple.data()) == (it == rank_of.end() ? kNoRank : it->second));
      std::size_t c = 0;
      while (c < k && ++tuple[c] == automata[c].num_states()) tuple[c++] = 0;
      if (c == k) break;
    }
    const Automaton& loop = product.loop;
    for (StateId s = 0; s < loop.num_states(); ++s) {
      ++states;
      unranked += expected[s] == kNoRank;
      deep += expected[s] != kNoRank && expected[s] >= 3;
      bool controllable = false, uncontrollable = false;
      for (const Transition& t : loop.transitions_from(s))
        (loop.alphabet()[t.event].controllable() ? controllable : uncontrollable) = true;
      mixed += controllable && uncontrollable && expected[s] != kNoRank && expected[s] > 0;
    }
  }
  // The instances exercise every kind of state.
  CHECK(states > 8000);
  CHECK(unranked > 2000);
  CHECK(deep > 200);
  CHECK(mixed > 200);
}

TEST_CASE("symbolic attractor ranks of symbolic supervisors equal the explicit ones") {
  std::mt19937_64 rng(0x9a5d77);
  constexpr int kRounds = 1500;
  std::size_t nonempty = 0, deep = 0;
  for (int round = 0; round < kRounds; ++round) {
    CAPTURE(round);
    const Problem problem = random_problem(rng);
    // The attractor's variable order differs from the synthesis' every other round.
    const std::vector<std::size_t> ranks = require_same_supervisor_ranks(
        problem.plants, problem.specs, engine(static_cast<std::size_t>(round)),
        engine(static_cast<std::size_t>(round) / 2));
    nonempty += !ranks.empty();
    for (std::size_t r : ranks) deep += r != kNoRank && r >= 3;
  }
  CHECK(nonempty > 150);
  CHECK(deep > 70);
}

TEST_CASE("symbolic attractor honours guards that restrict the loop within its states") {
  // Supervisors of supcon disable only events that would leave their states, which no
  // rank can see; here every guard is narrowed by one bit of G1's state (3 or more
  // states, so the least and the most significant bit differ).
  std::mt19937_64 rng(0x6a4d);
  std::size_t narrowed = 0;
  for (int round = 0; round < 800; ++round) {
    CAPTURE(round);
    const Problem problem = random_problem(rng);
    const std::vector<const Automaton*> components = problem.components();
    SymbolicSupconOptions options;
    options.explicit_states = 1000000;
    options.naming = StateNaming::never;
    const SymbolicSupconResult result =
        symbolic_supcon(pointers(problem.plants), pointers(problem.specs), options);
    if (result.empty) continue;
    SymbolicSupervisor supervisor = result.supervisor;
    DecisionDiagram& d = supervisor.diagram;
    d.variables.push_back({0, 0});
    const auto bit = static_cast<std::uint32_t>(d.variables.size() - 1);
    for (std::size_t i = 0; i < supervisor.guards.size(); ++i) {
      std::uint32_t& root = supervisor.guards[i].root;
      d.nodes.push_back(i % 2 == 0 ? DecisionDiagram::Node{bit, DecisionDiagram::kFalse, root}
                                   : DecisionDiagram::Node{bit, root, DecisionDiagram::kFalse});
      root = static_cast<std::uint32_t>(d.nodes.size() + 1);
    }
    const TupleLoop loop = guarded_loop(components, supervisor);
    narrowed += loop.loop.num_transitions() < result.explicit_supervisor->num_transitions();
    const std::vector<std::size_t> expected = attractor_ranks(loop.loop);
    const SymbolicRanks got =
        symbolic_attractor(components, supervisor, engine(static_cast<std::size_t>(round)));
    for (StateId s = 0; s < loop.loop.num_states(); ++s) {
      CAPTURE(s);
      REQUIRE(got.rank(loop.tuples[s].data()) == expected[s]);
    }
    CHECK(got.initial_rank == ranked(expected[loop.loop.initial_state()]));
    CHECK(got.reachable_states == result.stats.states);
  }
  CHECK(narrowed > 100);
}

TEST_CASE("symbolic attractor ranks of the benchmark families' supervisors") {
  std::vector<bench::Problem> problems;
  problems.push_back(bench::transfer_line(3, 2));
  problems.push_back(bench::philosophers(4));
  problems.push_back(bench::shared_resource(4, 2));
  for (const bench::Problem& p : problems) {
    CAPTURE(p.name);
    const std::vector<std::size_t> ranks =
        require_same_supervisor_ranks(p.plants, p.specs, engine(0), engine(1));
    // Every state of these supervisors can be forced into the marked states, several
    // layers deep.
    CHECK(num_ranked(ranks) == ranks.size());
    CHECK(*std::max_element(ranks.begin(), ranks.end()) >= 4);
  }
}

TEST_CASE("symbolic attractor refuses what it cannot run") {
  const Automaton nondeterministic = des::test::build("N", 2, {{0, "a", 0}, {0, "a", 1}}, {}, {"a"});
  CHECK_THROWS_AS(symbolic_attractor({&nondeterministic}), ModelError);

  const bench::Problem line = bench::transfer_line(2, 2);
  const SymbolicSupconResult supervisor =
      symbolic_supcon(pointers(line.plants), pointers(line.specs));
  std::vector<const Automaton*> components = pointers(line.plants);
  CHECK_THROWS_AS(symbolic_attractor(components, supervisor.supervisor), ModelError);  // no spec
  components.push_back(&line.plants.front());  // a machine (2 states), not the buffer (3)
  CHECK_THROWS_AS(symbolic_attractor(components, supervisor.supervisor), ModelError);
}

TEST_CASE("an empty supervisor has nothing to rank") {
  // The plant can only do an uncontrollable event the specification forbids.
  AutomatonBuilder p("P");
  const EventId u = p.add_event({"u", Control::uncontrollable});
  p.add_states(2);
  p.add_initial(0);
  p.set_marked(1);
  p.add_transition(0, u, 1);
  const Automaton plant = std::move(p).build();
  AutomatonBuilder s("S");
  s.add_event({"u", Control::uncontrollable});
  s.add_states(1);
  s.add_initial(0);
  s.set_marked(0);
  const Automaton spec = std::move(s).build();
  const SymbolicSupconResult supervisor = symbolic_supcon({&plant}, {&spec});
  REQUIRE(supervisor.empty);
  const SymbolicRanks got = symbolic_attractor({&plant, &spec}, supervisor.supervisor);
  CHECK_FALSE(got.initial_rank.has_value());
  CHECK(got.reachable_states == "0");
  CHECK(got.ranked_states == "0");
  const StateId initial[] = {0, 0};
  CHECK(got.rank(initial) == kNoRank);
}
