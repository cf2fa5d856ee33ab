// Supervisor reduction and the control-equivalence check: textbook problems, seeded
// random instances judged by a brute-force enumeration of closed-loop strings (no
// product, no reduction bookkeeping), and deliberately broken reductions.

#include <catch2/catch.hpp>

#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "des/build_automaton.h"
#include "des/checks/control_equivalence.h"
#include "des/io/automaton_io.h"
#include "des/io/synthesis_problem.h"
#include "des/random_automata.h"
#include "des/support/error.h"
#include "des/synthesis/supcon.h"
#include "des/synthesis/supervisor_reduction.h"
#include "families.h"

using namespace des;
using namespace des::test;

namespace {

std::string spec_file(const std::string& name) {
  return std::string(DES_SOURCE_DIR) + "/specs/des/" + name;
}

struct Loop {
  std::set<Word> closed, marked;
};

// Every string of at most `max_length` events that the components (deterministic) run
// together, each moving on its own events only, and those at which all are marked.
Loop closed_loop_strings(const std::vector<const Automaton*>& components, std::size_t max_length) {
  std::set<std::string> names;
  for (const Automaton* c : components)
    for (const Event& e : c->alphabet()) names.insert(e.name);
  Loop loop;
  for (const Automaton* c : components)
    if (c->initial_states().empty()) return loop;
  struct Item {
    Word word;
    std::vector<StateId> states;
  };
  std::vector<Item> stack{{{}, {}}};
  for (const Automaton* c : components) stack[0].states.push_back(c->initial_state());
  while (!stack.empty()) {
    Item item = std::move(stack.back());
    stack.pop_back();
    bool marked = true;
    for (std::size_t c = 0; c < components.size(); ++c)
      marked &= components[c]->is_marked(item.states[c]);
    loop.closed.insert(item.word);
    if (marked) loop.marked.insert(item.word);
    if (item.word.size() == max_length) continue;
    for (const std::string& name : names) {
      Item next{item.word, item.states};
      next.word.push_back(name);
      bool moves = true;
      for (std::size_t c = 0; c < components.size() && moves; ++c) {
        const EventId e = components[c]->alphabet().find(name);
        if (e == Alphabet::kNoEvent) continue;
        next.states[c] = components[c]->successor(item.states[c], e);
        moves = next.states[c] != kNoState;
      }
      if (moves) stack.push_back(std::move(next));
    }
  }
  return loop;
}

Loop with_supervisor(std::vector<const Automaton*> plants, const Automaton& supervisor,
                     std::size_t max_length) {
  plants.push_back(&supervisor);
  return closed_loop_strings(plants, max_length);
}

// The independent judge: both closed loops agree on every string up to `max_length`.
void require_control_equivalent_up_to(const std::vector<const Automaton*>& plants,
                                      const Automaton& supervisor, const Automaton& reduced,
                                      std::size_t max_length) {
  const Loop a = with_supervisor(plants, supervisor, max_length);
  const Loop b = with_supervisor(plants, reduced, max_length);
  REQUIRE(a.closed == b.closed);
  REQUIRE(a.marked == b.marked);
}

struct Instance {
  std::vector<Automaton> plants;
  Automaton supervisor;
  std::vector<const Automaton*> plant_ptrs() const {
    std::vector<const Automaton*> out;
    for (const Automaton& p : plants) out.push_back(&p);
    return out;
  }
};

Instance problem_instance(const std::string& file) {
  SynthesisProblem problem = read_synthesis_problem_file(spec_file(file));
  Instance instance;
  instance.plants = std::move(problem.plants);
  std::vector<const Automaton*> specs;
  for (const Automaton& s : problem.specs) specs.push_back(&s);
  SupconOptions options;
  options.forbidden = problem.forbidden;
  instance.supervisor = supcon(instance.plant_ptrs(), specs, options).supervisor;
  return instance;
}

}  // namespace

TEST_CASE("small factory: the supremal supervisor reduces to the two states of the buffer") {
  // Wonham's lecture notes ("Supervisory Control of Discrete-Event Systems", the small
  // factory) reduce this supervisor with TCT's supreduce; rather than a figure quoted
  // from there, the test rests on a bound: two states are the fewest any
  // control-equivalent supervisor can have, as a1 is enabled initially and disabled
  // after a1 b1, both times with both machines idle. The buffer itself has two.
  const Instance in = problem_instance("small_factory/problem.json");
  REQUIRE(in.supervisor.num_states() == 12);
  const ReductionResult r = reduce_supervisor(in.plant_ptrs(), in.supervisor);
  CHECK(r.supervisor.num_states() == 2);
  CHECK(r.stats.supervisor_states == 12);
  CHECK(r.stats.states == 2);
  CHECK(r.supervisor.is_deterministic());
  CHECK(control_equivalent(in.plant_ptrs(), in.supervisor, r.supervisor).holds);
  require_control_equivalent_up_to(in.plant_ptrs(), in.supervisor, r.supervisor, 8);
}

TEST_CASE("small factory with repair priority and the transfer line reduce control-equivalently") {
  for (const auto& [file, reduced] : std::map<std::string, StateId>{
           {"small_factory/forbid_both_down.json", 2}, {"transfer_line/problem.json", 8}}) {
    INFO(file);
    const Instance in = problem_instance(file);
    const ReductionResult r = reduce_supervisor(in.plant_ptrs(), in.supervisor);
    CHECK(r.supervisor.num_states() == reduced);
    CHECK(control_equivalent(in.plant_ptrs(), in.supervisor, r.supervisor).holds);
    require_control_equivalent_up_to(in.plant_ptrs(), in.supervisor, r.supervisor, 8);
    // A reduced supervisor reduces again to one that is still equivalent; no smaller,
    // as no two of its states can be merged (its states carry the control data of
    // their cells).
    const ReductionResult again = reduce_supervisor(in.plant_ptrs(), r.supervisor);
    CHECK(again.supervisor.num_states() == r.supervisor.num_states());
    CHECK(control_equivalent(in.plant_ptrs(), in.supervisor, again.supervisor).holds);
  }
}

TEST_CASE("philosophers: the reverse order beats the paper's, and is kept") {
  // The paper's breadth-first order alone reduces philosophers 6 to 99 states and 8 to
  // 612 (measured, docs/benchmarks.md); the reverse order finds 96 and 468.
  for (const auto& [n, paper] : std::map<unsigned, StateId>{{6, 99}, {8, 612}}) {
    INFO("philosophers " << n);
    const bench::Problem p = bench::philosophers(n);
    std::vector<const Automaton*> plants, specs;
    for (const Automaton& a : p.plants) plants.push_back(&a);
    for (const Automaton& a : p.specs) specs.push_back(&a);
    const Automaton sup = supcon(plants, specs).supervisor;
    const ReductionResult r = reduce_supervisor(plants, sup);
    CHECK(r.supervisor.num_states() < paper);
    CHECK(std::string(r.stats.order) == "reverse breadth-first");
    CHECK(control_equivalent(plants, sup, r.supervisor).holds);
  }
}

TEST_CASE("random instances: supcon, reduce, and the closed loops agree string by string") {
  std::mt19937_64 rng(0x5eed'2004);
  std::size_t reduced_somewhere = 0, nonempty = 0;
  for (int instance = 0; instance < 300; ++instance) {
    INFO("instance " << instance);
    RandomAutomatonOptions o;
    o.events = 4;
    o.density = 0.6;
    o.marked_probability = 0.6;
    Instance in;
    o.states = 3;
    in.plants.push_back(random_automaton(rng, o));
    in.plants.back().set_name("P1");
    o.event_names = {"e2", "e3", "e4"};
    o.states = 2;
    in.plants.push_back(random_automaton(rng, o));
    in.plants.back().set_name("P2");
    // One controllability per event name across components.
    for (Automaton& p : in.plants)
      for (EventId e = 0; e < p.alphabet().size(); ++e)
        p.alphabet()[e].control = std::stoi(p.alphabet()[e].name.substr(1)) % 2 == 0
                                      ? Control::controllable
                                      : Control::uncontrollable;
    o.event_names = {"e0", "e1", "e2", "e3", "e4"};
    o.states = 4;
    o.density = 0.9;
    Automaton spec = random_automaton(rng, o);
    for (EventId e = 0; e < spec.alphabet().size(); ++e) spec.alphabet()[e].control = Control::unspecified;
    in.supervisor = supcon(in.plant_ptrs(), {&spec}).supervisor;
    if (in.supervisor.num_states() == 0) continue;
    ++nonempty;
    const ReductionResult r = reduce_supervisor(in.plant_ptrs(), in.supervisor);
    CHECK(r.supervisor.num_states() <= in.supervisor.num_states());
    reduced_somewhere += r.supervisor.num_states() < in.supervisor.num_states();
    require_control_equivalent_up_to(in.plant_ptrs(), in.supervisor, r.supervisor, 6);
    REQUIRE(control_equivalent(in.plant_ptrs(), in.supervisor, r.supervisor).holds);
    const ReductionResult again = reduce_supervisor(in.plant_ptrs(), r.supervisor);
    CHECK(again.supervisor.num_states() == r.supervisor.num_states());
    require_control_equivalent_up_to(in.plant_ptrs(), in.supervisor, again.supervisor, 6);
  }
  CHECK(nonempty > 80);
  CHECK(reduced_somewhere > 50);
}

TEST_CASE("random supervisors not from supcon keep their closed loop too") {
  // Any deterministic supervisor over plant events: uncontrollable events disabled and
  // strings outside the plant included, marking anywhere.
  std::mt19937_64 rng(0x5eed'0014);
  for (int instance = 0; instance < 300; ++instance) {
    INFO("instance " << instance);
    RandomAutomatonOptions o;
    o.events = 3;
    o.states = 3;
    o.density = 0.7;
    Instance in;
    in.plants.push_back(random_automaton(rng, o));
    o.states = 6;
    o.marked_probability = 0.5;
    in.supervisor = random_automaton(rng, o);
    in.supervisor.alphabet() = in.plants[0].alphabet();
    const ReductionResult r = reduce_supervisor(in.plant_ptrs(), in.supervisor);
    CHECK(r.supervisor.num_states() <= r.stats.live_states);
    require_control_equivalent_up_to(in.plant_ptrs(), in.supervisor, r.supervisor, 7);
    REQUIRE(control_equivalent(in.plant_ptrs(), in.supervisor, r.supervisor).holds);
  }
}

TEST_CASE("control_equivalent finds a shortest distinguishing string in a broken reduction") {
  const Instance in = problem_instance("small_factory/problem.json");
  const Automaton reduced = reduce_supervisor(in.plant_ptrs(), in.supervisor).supervisor;
  REQUIRE(reduced.num_states() == 2);
  // Each broken variant: one transition redirected to the other state, or one dropped,
  // or the marking of one state flipped.
  std::vector<Automaton> broken;
  for (std::size_t flip = 0; flip < reduced.num_transitions(); ++flip)
    for (bool drop : {false, true}) {
      AutomatonBuilder b(reduced.name(), reduced.alphabet());
      b.add_states(reduced.num_states());
      b.add_initial(0);
      for (StateId s = 0; s < reduced.num_states(); ++s) {
        if (reduced.is_marked(s)) b.set_marked(s);
        for (const Transition& t : reduced.transitions_from(s)) {
          const bool flipped = &t - reduced.transitions().data() == static_cast<std::ptrdiff_t>(flip);
          if (flipped && drop) continue;
          b.add_transition(s, t.event, flipped ? 1 - t.target : t.target);
        }
      }
      broken.push_back(std::move(b).build());
    }
  for (StateId s = 0; s < reduced.num_states(); ++s) {
    AutomatonBuilder b(reduced.name(), reduced.alphabet());
    b.add_states(reduced.num_states());
    b.add_initial(0);
    for (StateId q = 0; q < reduced.num_states(); ++q) {
      if (reduced.is_marked(q) != (q == s)) b.set_marked(q);
      for (const Transition& t : reduced.transitions_from(q)) b.add_transition(q, t.event, t.target);
    }
    broken.push_back(std::move(b).build());
  }
  std::size_t failures = 0;
  for (const Automaton& bad : broken) {
    const Verdict v = control_equivalent(in.plant_ptrs(), in.supervisor, bad);
    const Loop a = with_supervisor(in.plant_ptrs(), in.supervisor, 8);
    const Loop b = with_supervisor(in.plant_ptrs(), bad, 8);
    // A variant may break nothing the plant can reach; the check must then agree.
    if (a.closed == b.closed && a.marked == b.marked) {
      CHECK(v.holds);
      continue;
    }
    REQUIRE_FALSE(v.holds);
    ++failures;
    const Word& w = v.witness;
    REQUIRE(w.size() <= 8);
    CHECK((a.closed.count(w) != b.closed.count(w) || a.marked.count(w) != b.marked.count(w)));
    // Shortest: the loops agree on every shorter string.
    for (const Word& x : a.closed)
      if (x.size() < w.size()) CHECK(b.closed.count(x) == 1);
    for (const Word& x : b.closed)
      if (x.size() < w.size()) CHECK(a.closed.count(x) == 1);
    for (const Word& x : a.marked)
      if (x.size() < w.size()) CHECK(b.marked.count(x) == 1);
    for (const Word& x : b.marked)
      if (x.size() < w.size()) CHECK(a.marked.count(x) == 1);
    CHECK_FALSE(v.explanation.empty());
  }
  CHECK(failures >= broken.size() / 2);
}

TEST_CASE("reduction rejects a supervisor with an event no plant has, and nondeterminism") {
  const Automaton plant = build("P", 2, {{0, "a", 1}, {1, "b", 0}}, {0}, {"a"});
  const Automaton stranger = build("S", 1, {{0, "a", 0}, {0, "z", 0}}, {0}, {"a"});
  CHECK_THROWS_AS(reduce_supervisor({&plant}, stranger), ModelError);
  const Automaton nondeterministic = build("N", 2, {{0, "a", 0}, {0, "a", 1}}, {0}, {"a"});
  CHECK_THROWS_AS(reduce_supervisor({&plant}, nondeterministic), ModelError);
}

TEST_CASE("reduction of a supervisor without initial state is empty") {
  const Automaton plant = build("P", 2, {{0, "a", 1}, {1, "b", 0}}, {0}, {"a"});
  const Automaton empty = build("S", 1, {{0, "a", 0}}, {0}, {"a"}, {});
  const ReductionResult r = reduce_supervisor({&plant}, empty);
  CHECK(r.supervisor.num_states() == 0);
  CHECK(control_equivalent({&plant}, empty, r.supervisor).holds);
}
