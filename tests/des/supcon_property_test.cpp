// Property tests of supcon, is_controllable and is_nonblocking on thousands of seeded
// random small instances, checked against brute_force_supervisor.h: subset enumeration
// over products of at most 12 states, never a second copy of the fixpoint.

#include <catch2/catch.hpp>

#include <cstdint>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "des/automaton_difference.h"
#include "des/brute_force_supervisor.h"
#include "des/checks/controllability.h"
#include "des/checks/nonblocking.h"
#include "des/operations/synchronous_product.h"
#include "des/operations/trim.h"
#include "des/random_automata.h"
#include "des/symbolic/symbolic_checks.h"
#include "des/symbolic/symbolic_supcon.h"
#include "des/synthesis/supcon.h"

using namespace des;
using namespace des::test;

namespace {

constexpr std::uint64_t kFirstSeed = 0x5c0d'0000;
constexpr std::size_t kInstances = 2000;
constexpr std::size_t kPrunedInstances = 200;
constexpr std::size_t kMaxTries = 40000;
constexpr StateId kMaxProductStates = 12;

std::string describe(const Automaton& a) {
  std::string out = a.name() + ": " + std::to_string(a.num_states()) + " states; initial";
  for (StateId s : a.initial_states()) out += " " + std::to_string(s);
  out += "; marked";
  for (StateId s = 0; s < a.num_states(); ++s)
    if (a.is_marked(s)) out += " " + std::to_string(s);
  out += "; events";
  for (const Event& e : a.alphabet()) out += " " + e.name + (e.controllable() ? "(c)" : "(u)");
  out += "; transitions";
  for (StateId s = 0; s < a.num_states(); ++s)
    for (const Transition& t : a.transitions_from(s))
      out += " " + std::to_string(s) + "-" + a.alphabet()[t.event].name + "->" +
             std::to_string(t.target);
  return out;
}

/// Events are "e<i>" in every component; one draw per instance decides each event's
/// controllability so that components never contradict each other.
void apply_controls(Automaton& a, const std::vector<Control>& controls) {
  for (EventId e = 0; e < a.alphabet().size(); ++e)
    a.alphabet()[e].control = controls.at(std::stoul(a.alphabet()[e].name.substr(1)));
}

Automaton component(std::mt19937_64& rng, const std::string& name, StateId states,
                    EventId events, double density, double marked,
                    const std::vector<Control>& controls) {
  RandomAutomatonOptions o;
  o.states = states;
  o.events = events;
  o.density = density;
  o.marked_probability = marked;
  Automaton a = random_automaton(rng, o);
  a.set_name(name);
  apply_controls(a, controls);
  return a;
}

struct Instance {
  std::uint64_t seed = 0;
  bool tight = false;  // the draw of make_instance
  std::vector<Automaton> plants, specs;

  std::vector<const Automaton*> plant_list() const {
    std::vector<const Automaton*> list;
    for (const Automaton& a : plants) list.push_back(&a);
    return list;
  }
  std::vector<const Automaton*> spec_list() const {
    std::vector<const Automaton*> list;
    for (const Automaton& a : specs) list.push_back(&a);
    return list;
  }
  std::vector<const Automaton*> components() const {
    std::vector<const Automaton*> list = plant_list();
    for (const Automaton& a : specs) list.push_back(&a);
    return list;
  }
  std::string description;  // seed and components, for failure messages
};

std::string describe(const Instance& in) {
  std::string out = "seed " + std::to_string(in.seed) + (in.tight ? " (tight)" : "");
  for (const Automaton* a : in.components()) out += "\n  " + describe(*a);
  return out;
}

/// A plant of one or two components over 2-4 shared events, and a specification whose
/// alphabet is the plant's, one event short (plant-private event) or one event more
/// (spec-private event), sometimes with a second specification component. Densities
/// and marking vary per instance so that results range from empty to everything;
/// `tight` fixes dense plants, sparser 3-4 state specifications and heavy marking, which
/// makes supcon prune without emptying the result three times as often.
Instance make_instance(std::uint64_t seed, bool tight) {
  std::mt19937_64 rng(seed);
  Instance in;
  in.seed = seed;
  in.tight = tight;
  const auto events = static_cast<EventId>(2 + random_below(rng, 3));
  std::vector<Control> controls;
  for (EventId e = 0; e <= events; ++e)
    controls.push_back(random_chance(rng, 0.5) ? Control::controllable : Control::uncontrollable);
  const double plant_density = tight ? 0.8 : 0.5 + 0.1 * static_cast<double>(random_below(rng, 5));
  const double spec_density = tight ? 0.7 : 0.6 + 0.1 * static_cast<double>(random_below(rng, 5));
  const double marked = tight ? 0.9 : random_chance(rng, 0.5) ? 0.5 : 0.8;
  in.plants.push_back(component(rng, "G1", static_cast<StateId>(2 + random_below(rng, 3)),
                                events, plant_density, marked, controls));
  if (random_chance(rng, 0.25))
    in.plants.push_back(component(rng, "G2", static_cast<StateId>(2 + random_below(rng, 2)),
                                  static_cast<EventId>(events - random_below(rng, 2)),
                                  plant_density, marked, controls));
  const std::uint64_t shape = random_below(rng, 4);
  const EventId spec_events = shape == 0 ? events + 1 : shape == 1 ? events - 1 : events;
  const auto spec_states =
      static_cast<StateId>(tight ? 3 + random_below(rng, 2) : 1 + random_below(rng, 4));
  in.specs.push_back(
      component(rng, "E1", spec_states, spec_events, spec_density, marked, controls));
  if (random_chance(rng, 0.15))
    in.specs.push_back(component(rng, "E2", static_cast<StateId>(1 + random_below(rng, 2)),
                                 static_cast<EventId>(1 + random_below(rng, events)),
                                 spec_density, marked, controls));
  return in;
}

bool any_bad(const BruteProduct& p) {
  for (StateId s = 0; s < p.size(); ++s)
    if (p.bad[s]) return true;
  return false;
}

/// The first kInstances seeds from kFirstSeed whose full reachable product (every
/// reachable tuple, bad or not) has at most kMaxProductStates states, then, from tight
/// instances of the seeds after them, kPrunedInstances more where a bad state is
/// reachable and yet the brute-force supervisor is not empty: they are where the
/// fixpoint has the most to get wrong. Built once for all test cases.
const std::vector<Instance>& instances() {
  static const std::vector<Instance> pool = [] {
    std::vector<Instance> accepted;
    for (std::uint64_t seed = kFirstSeed;
         seed < kFirstSeed + kMaxTries && accepted.size() < kInstances + kPrunedInstances;
         ++seed) {
      const bool tight = accepted.size() >= kInstances;
      Instance in = make_instance(seed, tight);
      if (tight) {
        // The reference product is as large as synchronous_product's (first test case).
        const BruteProduct p = brute_force_product(in.components(), in.plants.size());
        if (p.size() > kMaxProductStates || !any_bad(p) ||
            brute_force_supervisor(p, false).states == 0)
          continue;
      }
      if (synchronous_product(in.components()).num_states() > kMaxProductStates) continue;
      in.description = describe(in);
      accepted.push_back(std::move(in));
    }
    return accepted;
  }();
  return pool;
}

template <typename Check>
void for_each_instance(Check&& check) {
  REQUIRE(instances().size() == kInstances + kPrunedInstances);
  for (const Instance& in : instances()) {
    INFO(in.description);
    check(in);
  }
}

std::size_t event_index(const BruteProduct& p, const std::string& name) {
  for (std::size_t g = 0; g < p.events.size(); ++g)
    if (p.events[g] == name) return g;
  return p.events.size();
}

/// The product states that `result`'s states stand for, as a bit set, after checking
/// that `result` is a sub-automaton of the product: each state's name is a product
/// tuple (at most once), the initial state is the product's, markings agree and each
/// transition is a product transition.
std::uint32_t embed(const Automaton& result, const BruteProduct& p) {
  if (result.num_states() == 0) return 0;
  REQUIRE(result.has_state_names());
  std::vector<StateId> image(result.num_states(), kNoState);
  std::uint32_t states = 0;
  for (StateId r = 0; r < result.num_states(); ++r) {
    const std::string& name = result.state_names()[r];
    CAPTURE(name);
    for (StateId s = 0; s < p.size(); ++s)
      if (p.names[s] == name) image[r] = s;
    REQUIRE(image[r] != kNoState);
    CHECK_FALSE(states >> image[r] & 1u);
    states |= 1u << image[r];
    CHECK(result.is_marked(r) == p.marked[image[r]]);
  }
  REQUIRE(result.initial_states().size() == 1);
  CHECK(image[result.initial_state()] == 0);
  for (StateId r = 0; r < result.num_states(); ++r)
    for (const Transition& t : result.transitions_from(r)) {
      const std::size_t g = event_index(p, result.alphabet()[t.event].name);
      REQUIRE(g < p.events.size());
      CHECK(p.next[image[r]][g] == image[t.target]);
    }
  return states;
}

/// Walks `result` jointly with the components from their initial states: every string
/// of the result must be a string of each component (events outside a component's
/// alphabet leave it in place), each result state must always meet the same tuple, and
/// a marked result state must meet marked specification states, so that
/// L(result) is in L(plant || spec) and Lm(result) in Lm(spec).
void check_contained(const Automaton& result, const Instance& in) {
  if (result.num_states() == 0) return;
  const std::vector<const Automaton*> components = in.components();
  std::vector<std::vector<StateId>> tuple(result.num_states());
  std::vector<StateId> stack{result.initial_state()};
  for (const Automaton* c : components) tuple[stack.front()].push_back(c->initial_state());
  while (!stack.empty()) {
    const StateId r = stack.back();
    stack.pop_back();
    if (result.is_marked(r))
      for (std::size_t c = in.plants.size(); c < components.size(); ++c)
        CHECK(components[c]->is_marked(tuple[r][c]));
    for (const Transition& t : result.transitions_from(r)) {
      const std::string& name = result.alphabet()[t.event].name;
      CAPTURE(r, name);
      std::vector<StateId> next = tuple[r];
      bool known = false;
      for (std::size_t c = 0; c < components.size(); ++c) {
        const EventId local = components[c]->alphabet().find(name);
        if (local == Alphabet::kNoEvent) continue;
        known = true;
        next[c] = kNoState;
        for (const Transition& u : components[c]->transitions_from(tuple[r][c]))
          if (u.event == local) next[c] = u.target;
        REQUIRE(next[c] != kNoState);
      }
      CHECK(known);
      if (tuple[t.target].empty()) {
        tuple[t.target] = next;
        stack.push_back(t.target);
      } else {
        CHECK(tuple[t.target] == next);
      }
    }
  }
}

SupconResult run_supcon(const Instance& in, bool prefix_closed) {
  SupconOptions options;
  options.naming = StateNaming::always;
  options.prefix_closed = prefix_closed;
  return supcon(in.plant_list(), in.spec_list(), options);
}

std::uint32_t accessible_bits(const BruteProduct& p) {
  return p.size() == 0 ? 0u : static_cast<std::uint32_t>((1u << p.size()) - 1);
}

}  // namespace

TEST_CASE("the brute-force product has the states, names and transitions of synchronous_product") {
  for_each_instance([](const Instance& in) {
    ProductOptions options;
    options.naming = StateNaming::always;
    const Automaton product = synchronous_product(in.components(), options);
    const BruteProduct p = brute_force_product(in.components(), in.plants.size());
    REQUIRE(product.num_states() == p.size());
    // Plant-blocked and spec-blocked events alike are absent from the product.
    CHECK(embed(product, p) == accessible_bits(p));
    CHECK(product.num_transitions() == p.num_transitions);
  });
}

TEST_CASE("supcon equals the union of all controllable, nonblocking state subsets of the product") {
  std::size_t empty = 0, several = 0;
  for_each_instance([&](const Instance& in) {
    const SupconResult r = run_supcon(in, false);
    const BruteProduct p = brute_force_product(in.components(), in.plants.size());
    const BruteSupervisor expected = brute_force_supervisor(p, false);
    CHECK(embed(r.supervisor, p) == expected.states);
    CHECK(r.supervisor.num_transitions() == expected.transitions);
    empty += expected.states == 0;
    several += expected.admissible_sets > 1;
  });
  // The instances must exercise both outcomes, and maximality must have a choice to
  // make, or the comparison proves little.
  CHECK(empty >= 200);
  CHECK(several >= 200);
}

TEST_CASE("supcon's result is controllable with respect to the plant (is_controllable and brute force)") {
  std::size_t nonempty = 0;
  for_each_instance([&](const Instance& in) {
    const SupconResult r = run_supcon(in, false);
    const Verdict v = is_controllable(in.plant_list(), r.supervisor);
    CAPTURE(v.witness);
    CHECK(v.holds);
    std::vector<const Automaton*> against = in.plant_list();
    against.push_back(&r.supervisor);
    const BruteProduct p = brute_force_product(against, in.plants.size());
    for (StateId s = 0; s < p.size(); ++s) CHECK_FALSE(p.bad[s]);
    nonempty += r.supervisor.num_states() != 0;
  });
  CHECK(nonempty >= 500);
}

TEST_CASE("supcon's result is nonblocking (is_nonblocking and brute force)") {
  for_each_instance([](const Instance& in) {
    const SupconResult r = run_supcon(in, false);
    const Verdict v = is_nonblocking(r.supervisor);
    CAPTURE(v.witness);
    CHECK(v.holds);
    const BruteBlocking b = brute_force_blocking(r.supervisor);
    for (StateId s = 0; s < r.supervisor.num_states(); ++s) {
      CHECK(b.depth[s] != static_cast<std::size_t>(-1));  // trim: every state reachable
      CHECK_FALSE(b.blocking[s]);
    }
  });
}

TEST_CASE("supcon's result is contained in the spec: L(result) in L(plant || spec), Lm(result) in Lm(spec)") {
  for_each_instance([](const Instance& in) {
    check_contained(run_supcon(in, false).supervisor, in);
    check_contained(run_supcon(in, true).supervisor, in);
  });
}

TEST_CASE("closed supcon equals the union of all controllable, accessible state subsets of the product") {
  std::size_t blocking_kept = 0;
  for_each_instance([&](const Instance& in) {
    const SupconResult r = run_supcon(in, true);
    const BruteProduct p = brute_force_product(in.components(), in.plants.size());
    const BruteSupervisor expected = brute_force_supervisor(p, true);
    CHECK(embed(r.supervisor, p) == expected.states);
    CHECK(r.supervisor.num_transitions() == expected.transitions);
    CHECK(is_controllable(in.plant_list(), r.supervisor).holds);
    // Dropping nonblocking can only enlarge the supervisor.
    const BruteSupervisor nonblocking = brute_force_supervisor(p, false);
    CHECK((nonblocking.states & ~expected.states) == 0);
    blocking_kept += nonblocking.states != expected.states;
  });
  CHECK(blocking_kept >= 200);
}

TEST_CASE("the symbolic engine gives supcon's supervisor on every instance, in every order and schedule") {
  std::size_t index = 0;
  for_each_instance([&](const Instance& in) {
    for (const bool closed : {false, true}) {
      CAPTURE(closed);
      const SupconResult expected = run_supcon(in, closed);
      SymbolicSupconOptions options;
      options.prefix_closed = closed;
      options.naming = StateNaming::always;
      options.explicit_states = kMaxProductStates;
      options.engine.order = index % 2 == 0 ? VariableOrder::force : VariableOrder::given;
      options.engine.schedule = index / 2 % 2 == 0 ? ImageSchedule::chaining : ImageSchedule::breadth_first;
      const SymbolicSupconResult got = symbolic_supcon(in.plant_list(), in.spec_list(), options);
      REQUIRE(got.explicit_supervisor.has_value());
      CHECK(first_difference_up_to_numbering(expected.supervisor, *got.explicit_supervisor) == "");
      CHECK(got.stats.states == std::to_string(expected.supervisor.num_states()));
      CHECK(got.stats.transitions == std::to_string(expected.supervisor.num_transitions()));
      CHECK(got.stats.product_states == std::to_string(expected.stats.product_states));
      CHECK(got.stats.product_transitions == std::to_string(expected.stats.product_transitions));
      CHECK(got.stats.bad_states == std::to_string(expected.stats.bad_states));
      CHECK(got.stats.rounds == expected.stats.rounds);
    }
    ++index;
  });
}

TEST_CASE("the symbolic nonconflict check agrees with the explicit one, with a shortest witness") {
  std::size_t holds = 0, fails = 0;
  for_each_instance([&](const Instance& in) {
    const Verdict expected = is_nonconflicting(in.components());
    const Verdict got = symbolic_is_nonconflicting(in.components());
    CAPTURE(expected.witness, got.witness);
    REQUIRE(got.holds == expected.holds);
    (got.holds ? holds : fails) += 1;
    if (got.holds) return;
    CHECK(got.witness.size() == expected.witness.size());
    // The witness is a string of the product that ends where no marked state is reachable.
    ProductOptions options;
    options.naming = StateNaming::always;
    const Automaton product = synchronous_product(in.components(), options);
    StateId s = product.initial_state();
    for (const std::string& event : got.witness) {
      s = product.successor(s, product.alphabet().find(event));
      REQUIRE(s != kNoState);
    }
    CHECK(coaccessible_states(product)[s] == 0);
    CHECK(got.explanation.find(product.state_names()[s]) != std::string::npos);
  });
  CHECK(holds >= 200);
  CHECK(fails >= 200);
}

TEST_CASE("is_controllable agrees with enumerating the product, and its witness is a shortest one") {
  std::size_t holds = 0, fails = 0;
  std::size_t accepted = 0;
  for (std::uint64_t seed = kFirstSeed; accepted < kInstances; ++seed) {
    const Instance in = make_instance(seed, false);
    // The specification component becomes the candidate supervisor.
    if (in.specs.size() != 1) continue;
    ++accepted;
    INFO(describe(in));
    const Automaton& supervisor = in.specs.front();
    const Verdict v = is_controllable(in.plant_list(), supervisor);
    std::vector<const Automaton*> against = in.plant_list();
    against.push_back(&supervisor);
    const BruteProduct p = brute_force_product(against, in.plants.size());
    std::size_t shortest = static_cast<std::size_t>(-1);
    for (StateId s = 0; s < p.size(); ++s)
      if (p.bad[s] && p.depth[s] < shortest) shortest = p.depth[s];
    const bool brute_holds = shortest == static_cast<std::size_t>(-1);
    // The explicit check and the symbolic one, each against the brute force.
    SymbolicOptions engine;
    engine.order = accepted % 2 == 0 ? VariableOrder::force : VariableOrder::given;
    const Verdict symbolic = symbolic_is_controllable(in.plant_list(), supervisor, {}, engine);
    for (const Verdict* w : {&v, &symbolic}) {
      CAPTURE(w->witness);
      REQUIRE(w->holds == brute_holds);
      if (w->holds) continue;
      REQUIRE(w->witness.size() == shortest + 1);
      StateId s = 0;
      for (std::size_t i = 0; i + 1 < w->witness.size(); ++i) {
        const std::size_t g = event_index(p, w->witness[i]);
        REQUIRE(g < p.events.size());
        s = p.next[s][g];
        REQUIRE(s != kNoState);  // a string of plant and supervisor
      }
      const std::size_t last = event_index(p, w->witness.back());
      REQUIRE(last < p.events.size());
      CHECK(p.uncontrollable[last]);
      CHECK(p.plant_can[s][last]);
      CHECK(p.next[s][last] == kNoState);  // so the supervisor refuses it
    }
    (v.holds ? holds : fails) += 1;
  }
  CHECK(holds >= 200);
  CHECK(fails >= 200);
}

TEST_CASE("is_nonblocking agrees with a search from every reachable state, and its witness is a shortest one") {
  std::size_t holds = 0, fails = 0;
  for (std::uint64_t seed = kFirstSeed; seed < kFirstSeed + kInstances; ++seed) {
    std::mt19937_64 rng(seed);
    RandomAutomatonOptions o;
    o.states = static_cast<StateId>(1 + random_below(rng, 6));
    o.events = static_cast<EventId>(1 + random_below(rng, 3));
    o.density = 0.45;
    o.marked_probability = 0.3;
    o.deterministic = random_chance(rng, 0.5);
    o.initial_states = static_cast<StateId>(1 + random_below(rng, 2));
    const Automaton a = random_automaton(rng, o);
    CAPTURE(seed);
    INFO(describe(a));
    const Verdict v = is_nonblocking(a);
    const BruteBlocking b = brute_force_blocking(a);
    const bool brute_holds = b.shortest == static_cast<std::size_t>(-1);
    CAPTURE(v.witness);
    REQUIRE(v.holds == brute_holds);
    if (v.holds) {
      ++holds;
      continue;
    }
    ++fails;
    CHECK(v.witness.size() == b.shortest);
    bool leads_to_blocking = false;
    for (StateId s : reached(a, v.witness)) leads_to_blocking = leads_to_blocking || b.blocking[s];
    CHECK(leads_to_blocking);
  }
  CHECK(holds >= 200);
  CHECK(fails >= 200);
}
