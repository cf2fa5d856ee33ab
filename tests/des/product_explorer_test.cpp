// The product explorer's two ways of finding a tuple's events, per-state bitsets and
// row walks from each event's driver, must explore the same product: same states in the
// same order, same rows, same bad states blamed on the same events. The bitset way is
// the one the supcon property tests check against brute force.

#include <catch2/catch.hpp>

#include <random>
#include <string>
#include <vector>

#include "des/random_automata.h"
#include "des/support/error.h"
#include "operations/product_explorer.h"

namespace des {
namespace {

using detail::EventSets;
using detail::ExplorerOptions;
using detail::ProductExplorer;

struct Instance {
  std::vector<Automaton> components;
  std::size_t num_plants = 1;
  Alphabet alphabet;
  std::vector<ForbiddenStates> forbidden;
};

// Components over random subsets of one pool of event names, so that events are shared,
// private to a plant or private to a specification; controllability is per name.
Instance random_instance(std::mt19937_64& rng, EventId pool) {
  Instance instance;
  const std::size_t k = 2 + test::random_below(rng, 3);
  instance.num_plants = 1 + test::random_below(rng, k);  // sometimes no specification
  std::vector<Control> control(pool);
  for (auto& c : control)
    c = test::random_chance(rng, 0.5) ? Control::controllable : Control::uncontrollable;
  for (std::size_t c = 0; c < k; ++c) {
    test::RandomAutomatonOptions options;
    options.states = static_cast<StateId>(1 + test::random_below(rng, 6));
    options.density = pool > 16 ? 0.05 : 0.45;
    options.deterministic = test::random_chance(rng, 0.7);
    options.initial_states = static_cast<StateId>(1 + test::random_below(rng, 2));
    for (EventId e = 0; e < pool; ++e)
      if (test::random_chance(rng, 0.6)) options.event_names.push_back("a" + std::to_string(e));
    if (options.event_names.empty()) options.event_names.push_back("a0");
    Automaton a = test::random_automaton(rng, options);
    for (EventId e = 0; e < a.alphabet().size(); ++e)
      a.alphabet()[e].control = control[std::stoul(a.alphabet()[e].name.substr(1))];
    instance.components.push_back(std::move(a));
  }
  for (const Automaton& a : instance.components)
    for (const Event& event : a.alphabet()) instance.alphabet.add(event);
  if (test::random_chance(rng, 0.3)) {
    const std::size_t c = test::random_below(rng, instance.num_plants);
    const StateId q =
        static_cast<StateId>(test::random_below(rng, instance.components[c].num_states()));
    instance.forbidden.push_back({{c, q}});
  }
  return instance;
}

struct Exploration {
  std::vector<std::uint64_t> offsets;
  std::vector<std::pair<EventId, StateId>> transitions;
  std::vector<std::uint8_t> marked, bad;
  std::vector<StateId> initial;
  std::pair<StateId, EventId> first_bad;
  std::size_t num_bad = 0;
  std::vector<EventId> path_to_first_bad;
  bool limit_hit = false;
};

Exploration explore(const Instance& instance, EventSets event_sets, bool stop_at_first_bad) {
  std::vector<const Automaton*> components;
  for (const Automaton& a : instance.components) components.push_back(&a);
  ExplorerOptions options;
  options.event_sets = event_sets;
  options.record_parents = true;
  options.stop_at_first_bad = stop_at_first_bad;
  options.forbidden = instance.forbidden;
  options.max_states = 150;
  ProductExplorer explorer(components, instance.num_plants, instance.alphabet, options);
  Exploration result;
  try {
    explorer.run();
  } catch (const ResourceLimit&) {
    result.limit_hit = true;
    return result;
  }
  result.offsets = explorer.offsets();
  for (const Transition& t : explorer.transitions()) result.transitions.emplace_back(t.event, t.target);
  result.marked = explorer.marked();
  result.bad = explorer.bad();
  result.initial = explorer.initial();
  result.first_bad = explorer.first_bad();
  result.num_bad = explorer.num_bad();
  if (result.first_bad.first != kNoState)
    result.path_to_first_bad = explorer.path_to(result.first_bad.first);
  return result;
}

void require_same(const Exploration& a, const Exploration& b) {
  REQUIRE(a.limit_hit == b.limit_hit);
  REQUIRE(a.offsets == b.offsets);
  REQUIRE(a.transitions == b.transitions);
  REQUIRE(a.marked == b.marked);
  REQUIRE(a.bad == b.bad);
  REQUIRE(a.initial == b.initial);
  REQUIRE(a.first_bad == b.first_bad);
  REQUIRE(a.num_bad == b.num_bad);
  REQUIRE(a.path_to_first_bad == b.path_to_first_bad);
}

TEST_CASE("Row walks explore the same product as event bitsets", "[explorer]") {
  std::mt19937_64 rng(20261213);
  std::size_t with_bad = 0, with_transitions = 0;
  for (int instance_index = 0; instance_index < 2000; ++instance_index) {
    const EventId pool = instance_index % 4 == 3 ? 300 : 6;
    const Instance instance = random_instance(rng, pool);
    const bool stop = instance_index % 5 == 0;
    INFO("instance " << instance_index);
    const Exploration dense = explore(instance, EventSets::bitsets, stop);
    const Exploration sparse = explore(instance, EventSets::sparse, stop);
    require_same(dense, sparse);
    with_bad += dense.num_bad > 0;
    with_transitions += !dense.transitions.empty();
  }
  // The instances must exercise what is compared.
  INFO(with_bad << " with bad states, " << with_transitions << " with transitions");
  CHECK(with_bad > 800);
  CHECK(with_transitions > 700);
}

TEST_CASE("Large alphabets take the row walks", "[explorer]") {
  // One event per state of a long chain: bitsets would cost n * E / 8 bytes.
  AutomatonBuilder chain("chain");
  const StateId n = 20000;
  chain.add_states(n + 1);
  chain.add_initial(0);
  chain.set_marked(n);
  for (StateId s = 0; s < n; ++s) {
    const EventId e = chain.add_event(Event{"d" + std::to_string(s), Control::uncontrollable});
    chain.add_transition(s, e, s + 1);
  }
  const Automaton plant = std::move(chain).build();
  AutomatonBuilder any("any");
  any.add_states(1);
  any.add_initial(0);
  any.set_marked(0);
  for (const Event& event : plant.alphabet()) any.add_transition(0, any.add_event(event), 0);
  const Automaton spec = std::move(any).build();
  Alphabet alphabet = plant.alphabet();
  ProductExplorer explorer({&plant, &spec}, 1, alphabet, ExplorerOptions{});
  explorer.run();
  REQUIRE(explorer.num_states() == n + 1);
  REQUIRE(explorer.transitions().size() == n);
  REQUIRE(explorer.num_bad() == 0);
}

}  // namespace
}  // namespace des
