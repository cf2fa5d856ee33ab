// check_nonconflict and the compositional check against the explicit product and its
// trim (the brute force: nonconflicting iff every reachable product state is
// coreachable), on seeded random small instances and textbook cases; the symbolic step
// for what the explicit and compositional checks leave open.

#include <catch2/catch.hpp>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "des/build_automaton.h"
#include "des/checks/nonblocking.h"
#include "des/checks/nonconflict.h"
#include "des/operations/synchronous_product.h"
#include "des/operations/trim.h"
#include "des/random_automata.h"

using namespace des;
using namespace des::test;

namespace {

bool brute_force_nonconflicting(const std::vector<const Automaton*>& components) {
  const Automaton product = synchronous_product(components);
  return trim(product).num_states() == product.num_states();
}

// Components over random subsets of a small event pool, so that some share events and
// some do not, deterministic or not.
std::vector<Automaton> random_instance(std::mt19937_64& rng, bool deterministic,
                                      std::size_t max_components = 4, StateId max_states = 4,
                                      double marked = 0.4) {
  const std::size_t k = 2 + random_below(rng, max_components - 1);
  std::vector<Automaton> components;
  for (std::size_t c = 0; c < k; ++c) {
    RandomAutomatonOptions o;
    o.states = static_cast<StateId>(1 + random_below(rng, max_states));
    o.density = 0.5;
    o.marked_probability = marked;
    o.deterministic = deterministic;
    o.initial_states = 2;
    o.controllable_probability = 0;  // one control for every event: never contradictory
    for (int e = 0; e < 5; ++e)
      if (random_chance(rng, 0.5)) o.event_names.push_back("e" + std::to_string(e));
    if (o.event_names.empty()) o.event_names.push_back("e0");
    components.push_back(random_automaton(rng, o));
    components.back().set_name("c" + std::to_string(c));
  }
  return components;
}


// The witness must lead the product into a state that reaches no marked one.
bool witness_blocks(const std::vector<const Automaton*>& components, const Word& witness) {
  const Automaton product = synchronous_product(components);
  const std::vector<std::uint8_t> coreachable = coaccessible_states(product);
  for (StateId s : reached(product, witness))
    if (!coreachable[s]) return true;
  return false;
}

}  // namespace

TEST_CASE("compositional nonconflict agrees with the trimmed product") {
  std::mt19937_64 rng(0x6e0c'0001);
  std::size_t conflicting = 0;
  for (int instance = 0; instance < 3000; ++instance) {
    const std::vector<Automaton> components = random_instance(rng, instance % 3 != 0);
    const std::vector<const Automaton*> ptrs = pointers(components);
    const bool expected = brute_force_nonconflicting(ptrs);
    conflicting += !expected;
    INFO("instance " << instance);
    REQUIRE((compositional_nonconflict(ptrs) == ConflictVerdict::nonconflicting) == expected);
  }
  CHECK(conflicting > 300);  // both verdicts well represented
}

TEST_CASE("compositional nonconflict on more and larger components") {
  // Up to 6 components of up to 6 states: several rounds of composing abstractions.
  std::mt19937_64 rng(0x6e0c'0004);
  std::size_t conflicting = 0;
  for (int instance = 0; instance < 600; ++instance) {
    const std::vector<Automaton> components = random_instance(rng, instance % 3 != 0, 6, 6, 0.7);
    const std::vector<const Automaton*> ptrs = pointers(components);
    const bool expected = brute_force_nonconflicting(ptrs);
    conflicting += !expected;
    INFO("instance " << instance);
    REQUIRE((compositional_nonconflict(ptrs) == ConflictVerdict::nonconflicting) == expected);
  }
  CHECK(conflicting > 50);
  CHECK(conflicting < 550);
}

TEST_CASE("hiding and merging keeps conflicts with any partner over the kept events") {
  std::mt19937_64 rng(0x6e0c'0002);
  for (int instance = 0; instance < 2000; ++instance) {
    std::vector<Automaton> pair = random_instance(rng, instance % 2 == 0);
    pair.resize(2);
    std::vector<std::string> keep;
    for (const Event& e : pair[0].alphabet())
      if (pair[1].alphabet().contains(e.name)) keep.push_back(e.name);
    const Automaton merged = hide_and_merge(pair[0], keep, "tau");
    INFO("instance " << instance);
    REQUIRE(merged.num_states() <= std::max<StateId>(1, pair[0].num_states()));
    REQUIRE(brute_force_nonconflicting({&merged, &pair[1]}) ==
            brute_force_nonconflicting({&pair[0], &pair[1]}));
  }
}

TEST_CASE("check_nonconflict: verdict, shortest witness and conflicting subset") {
  std::mt19937_64 rng(0x6e0c'0003);
  for (int instance = 0; instance < 1500; ++instance) {
    const std::vector<Automaton> components = random_instance(rng, instance % 2 == 0);
    const std::vector<const Automaton*> ptrs = pointers(components);
    const bool expected = brute_force_nonconflicting(ptrs);
    NonconflictOptions options;
    // Every other instance goes the compositional way, its witness from the larger bound.
    if (instance % 2) options.explicit_states = 1;
    const NonconflictResult result = check_nonconflict(ptrs, options);
    INFO("instance " << instance);
    REQUIRE(result.verdict == (expected ? ConflictVerdict::nonconflicting
                                        : ConflictVerdict::conflicting));
    REQUIRE(result.detail.holds == expected);
    if (expected) continue;
    CHECK(witness_blocks(ptrs, result.detail.witness));
    const Automaton product = synchronous_product(ptrs);
    CHECK(result.detail.witness == is_nonblocking(product).witness);  // shortest, as BFS
    REQUIRE(!result.subset.empty());
    std::vector<const Automaton*> subset;
    for (std::size_t i : result.subset) subset.push_back(ptrs.at(i));
    CHECK_FALSE(brute_force_nonconflicting(subset));
    CHECK(witness_blocks(subset, result.subset_detail.witness));
  }
}

TEST_CASE("two orders of the same two events deadlock together, each fine alone") {
  // A wants a then b, B wants b then a: each nonblocking, and their product is stuck in
  // its unmarked initial state, the mutual wait of Cassandras & Lafortune's deadlock
  // examples (Introduction to DES, 2.5: blocking from conflicting components).
  const Automaton a = build("A", 3, {{0, "a", 1}, {1, "b", 2}}, {2});
  const Automaton b = build("B", 3, {{0, "b", 1}, {1, "a", 2}}, {2});
  CHECK(is_nonblocking(a).holds);
  CHECK(is_nonblocking(b).holds);
  const NonconflictResult result = check_nonconflict({&a, &b});
  CHECK(result.verdict == ConflictVerdict::conflicting);
  CHECK(result.detail.witness.empty());
  CHECK(result.subset == std::vector<std::size_t>{0, 1});
  CHECK(compositional_nonconflict({&a, &b}) == ConflictVerdict::conflicting);
}

TEST_CASE("a bound reached by both methods is unknown, not a verdict") {
  const Automaton a = build("A", 3, {{0, "a", 1}, {1, "b", 2}, {2, "c", 0}}, {0});
  const Automaton b = build("B", 3, {{0, "b", 1}, {1, "c", 2}, {2, "a", 0}, {0, "a", 0}}, {0});
  NonconflictOptions options;
  options.max_states = 1;
  options.engines = NonconflictEngines::without_symbolic;
  NonconflictResult result = check_nonconflict({&a, &b}, options);
  CHECK(result.verdict == ConflictVerdict::unknown);
  CHECK_FALSE(result.detail.explanation.empty());
  // The symbolic step, bounded by its node table and not by max_states, decides it as
  // the explicit product does (a cycle that never returns to the marked start)...
  options.engines = NonconflictEngines::staged;
  result = check_nonconflict({&a, &b}, options);
  CHECK(result.verdict == check_nonconflict({&a, &b}).verdict);
  CHECK(result.verdict == ConflictVerdict::conflicting);
  CHECK(result.method == "symbolic");
  CHECK(result.bdd_nodes_peak > 0);
  // ...unless the table fills too: unknown again, saying both limits.
  options.symbolic.max_nodes = 10;
  result = check_nonconflict({&a, &b}, options);
  CHECK(result.verdict == ConflictVerdict::unknown);
  CHECK_THAT(result.detail.explanation, Catch::Contains("BDD node table is full"));
}

TEST_CASE("a cyclic wait of three is found by dropping the bystander, not among pairs") {
  // Each pair is nonconflicting (one shared event, taken in a compatible order); all
  // three wait for each other at the start. D shares nothing and is dropped.
  const Automaton a = build("A", 3, {{0, "a", 1}, {1, "b", 2}}, {2});
  const Automaton b = build("B", 3, {{0, "b", 1}, {1, "c", 2}}, {2});
  const Automaton c = build("C", 3, {{0, "c", 1}, {1, "a", 2}}, {2});
  const Automaton d = build("D", 2, {{0, "d", 1}, {1, "d", 0}}, {0});
  CHECK(brute_force_nonconflicting({&a, &b}));
  CHECK(brute_force_nonconflicting({&b, &c}));
  CHECK(brute_force_nonconflicting({&a, &c}));
  const NonconflictResult result = check_nonconflict({&d, &a, &b, &c});
  CHECK(result.verdict == ConflictVerdict::conflicting);
  CHECK(result.subset == std::vector<std::size_t>{1, 2, 3});
  CHECK(result.subset_detail.witness.empty());
}

TEST_CASE("a conflict too large for a witness says so") {
  const Automaton a = build("A", 3, {{0, "a", 1}, {1, "b", 2}}, {2});
  const Automaton b = build("B", 3, {{0, "b", 1}, {1, "a", 2}}, {2});
  const Automaton d = build("D", 2, {{0, "d", 1}, {1, "d", 0}}, {0});  // a product of 2 states
  NonconflictOptions options;
  options.explicit_states = 1;
  options.witness_states = 1;
  options.engines = NonconflictEngines::without_symbolic;
  const NonconflictResult result = check_nonconflict({&a, &b, &d}, options);
  CHECK(result.verdict == ConflictVerdict::conflicting);
  CHECK(result.method == "compositional");
  CHECK_FALSE(result.witness_known);
  CHECK_FALSE(result.detail.holds);
}

TEST_CASE("a conflict too large for an explicit witness gets a shortest one symbolically") {
  // A and B deadlock after their common first move `c`, which C allows only after `x`;
  // D, sharing nothing, makes the product larger. Every component starts marked.
  const Automaton a = build("A", 4, {{0, "c", 1}, {1, "a", 2}, {2, "b", 3}}, {0, 3});
  const Automaton b = build("B", 4, {{0, "c", 1}, {1, "b", 2}, {2, "a", 3}}, {0, 3});
  const Automaton c = build("C", 2, {{0, "x", 1}, {1, "c", 1}}, {0, 1});
  const Automaton d = build("D", 2, {{0, "d", 1}, {1, "d", 0}}, {0});
  const std::vector<const Automaton*> all{&a, &b, &c, &d};
  NonconflictOptions options;
  options.explicit_states = 1;
  options.witness_states = 1;
  const NonconflictResult result = check_nonconflict(all, options);
  REQUIRE(result.verdict == ConflictVerdict::conflicting);
  CHECK(result.method == "compositional");
  CHECK(result.witness_known);
  CHECK(witness_blocks(all, result.detail.witness));
  const NonconflictResult reference = check_nonconflict(all);
  REQUIRE(reference.method == "explicit");
  CHECK(result.detail.witness.size() == reference.detail.witness.size());
  CHECK(result.detail.witness == Word{"x", "c"});
  // The subset search gets its witness the same way.
  CHECK(result.subset == std::vector<std::size_t>{0, 1});
  std::vector<const Automaton*> subset{&a, &b};
  CHECK(witness_blocks(subset, result.subset_detail.witness));
  // A node table too small for the symbolic check leaves the conflict without a witness.
  options.symbolic.max_nodes = 10;
  const NonconflictResult small = check_nonconflict(all, options);
  CHECK(small.verdict == ConflictVerdict::conflicting);
  CHECK_FALSE(small.witness_known);
  CHECK_THAT(small.detail.explanation, Catch::Contains("BDD node table is full"));
}

TEST_CASE("explicit, compositional and symbolic checks agree, witnesses of one length") {
  std::mt19937_64 rng(0x6e0c'0005);
  std::size_t conflicting = 0;
  for (int instance = 0; instance < 300; ++instance) {
    const std::vector<Automaton> components = random_instance(rng, true, 5, 5, 0.7);
    const std::vector<const Automaton*> ptrs = pointers(components);
    INFO("instance " << instance);
    NonconflictOptions explicit_only;
    explicit_only.find_subset = false;
    const NonconflictResult by_product = check_nonconflict(ptrs, explicit_only);
    REQUIRE(by_product.method == "explicit");
    const bool expected = brute_force_nonconflicting(ptrs);
    REQUIRE(by_product.detail.holds == expected);
    conflicting += !expected;
    REQUIRE((compositional_nonconflict(ptrs) == ConflictVerdict::nonconflicting) == expected);

    NonconflictOptions symbolic_first = explicit_only;
    symbolic_first.engines = NonconflictEngines::symbolic_first;
    const NonconflictResult by_bdds = check_nonconflict(ptrs, symbolic_first);
    REQUIRE(by_bdds.method == "symbolic");
    REQUIRE(by_bdds.detail.holds == expected);

    // No explicit product at all, nor for the witness, and no bound on the
    // compositional check: it decides, the symbolic step gives the witness.
    NonconflictOptions staged = explicit_only;
    staged.explicit_states = 0;
    staged.witness_states = 1;
    const NonconflictResult by_abstractions = check_nonconflict(ptrs, staged);
    REQUIRE(by_abstractions.method == "compositional");
    REQUIRE(by_abstractions.detail.holds == expected);
    if (expected) continue;
    REQUIRE(by_abstractions.witness_known);
    for (const NonconflictResult* result : {&by_bdds, &by_abstractions}) {
      CHECK(witness_blocks(ptrs, result->detail.witness));
      CHECK(result->detail.witness.size() == by_product.detail.witness.size());
    }
  }
  CHECK(conflicting > 50);
  CHECK(conflicting < 250);
}

TEST_CASE("what the compositional check leaves undecided, the symbolic step decides") {
  std::mt19937_64 rng(0x6e0c'0006);
  std::size_t by_symbolic = 0;
  for (int instance = 0; instance < 200; ++instance) {
    const std::vector<Automaton> components = random_instance(rng, true, 5, 5, 0.5);
    const std::vector<const Automaton*> ptrs = pointers(components);
    INFO("instance " << instance);
    NonconflictOptions bounded;
    bounded.max_states = 1;  // every product of two or more states is refused
    bounded.engines = NonconflictEngines::without_symbolic;
    const NonconflictResult undecided = check_nonconflict(ptrs, bounded);
    bounded.engines = NonconflictEngines::staged;
    const NonconflictResult result = check_nonconflict(ptrs, bounded);
    const bool expected = brute_force_nonconflicting(ptrs);
    REQUIRE(result.verdict == (expected ? ConflictVerdict::nonconflicting
                                        : ConflictVerdict::conflicting));
    if (undecided.verdict != ConflictVerdict::unknown) {
      REQUIRE(result.method == undecided.method);  // decided before: decided alike
      continue;
    }
    ++by_symbolic;
    REQUIRE(result.method == "symbolic");
    if (expected) continue;
    CHECK(witness_blocks(ptrs, result.detail.witness));
    CHECK(result.detail.witness.size() == is_nonblocking(synchronous_product(ptrs)).witness.size());
    std::vector<const Automaton*> subset;
    for (std::size_t i : result.subset) subset.push_back(ptrs.at(i));
    CHECK(witness_blocks(subset, result.subset_detail.witness));
  }
  CHECK(by_symbolic > 30);
}

TEST_CASE("the symbolic check is skipped for nondeterministic components") {
  const Automaton a = build("A", 3, {{0, "a", 1}, {0, "a", 2}, {1, "b", 0}}, {0});
  const Automaton b = build("B", 2, {{0, "a", 1}, {1, "b", 0}}, {0});
  NonconflictOptions options;
  options.engines = NonconflictEngines::symbolic_first;
  NonconflictResult result = check_nonconflict({&a, &b}, options);
  CHECK(result.verdict == ConflictVerdict::conflicting);
  CHECK(result.method == "explicit");
  options.engines = NonconflictEngines::staged;
  options.max_states = 1;
  result = check_nonconflict({&a, &b}, options);
  CHECK(result.verdict == ConflictVerdict::unknown);
  CHECK_THAT(result.detail.explanation, Catch::Contains("deterministic components"));
}
