// Attractor ranks with urgent controllable events against hand-computed ranks and, on
// random deterministic automata, against the layers R_k taken straight from their
// definition and against the rank equation rank = 1 + min(C, U) state by state.

#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "des/build_automaton.h"
#include "des/random_automata.h"
#include "des/support/error.h"
#include "des/synthesis/attractor.h"

using namespace des;
using des::test::build;

namespace {

// R_0 = marked; R_{k+1} = R_k, the states with a controllable transition into R_k, and
// those with an uncontrollable transition, all of them into R_k. O(n * m) per the
// number of layers, no worklist.
std::vector<std::size_t> layered_ranks(const Automaton& a) {
  std::vector<std::size_t> rank(a.num_states(), kNoRank);
  for (StateId s = 0; s < a.num_states(); ++s)
    if (a.is_marked(s)) rank[s] = 0;
  for (std::size_t k = 0;; ++k) {
    std::vector<StateId> added;
    for (StateId s = 0; s < a.num_states(); ++s) {
      if (rank[s] != kNoRank) continue;
      bool by_control = false, any_uncontrollable = false, all_inside = true;
      for (const Transition& t : a.transitions_from(s)) {
        const bool inside = rank[t.target] != kNoRank && rank[t.target] <= k;
        if (a.alphabet()[t.event].controllable()) {
          by_control = by_control || inside;
        } else {
          any_uncontrollable = true;
          all_inside = all_inside && inside;
        }
      }
      if (by_control || (any_uncontrollable && all_inside)) added.push_back(s);
    }
    if (added.empty()) return rank;
    for (StateId s : added) rank[s] = k + 1;
  }
}

// 1 + min(C, U) from the ranks of the successors, with kNoRank as infinity.
std::size_t equation_rank(const Automaton& a, const std::vector<std::size_t>& rank, StateId s) {
  if (a.is_marked(s)) return 0;
  std::size_t c = kNoRank, u = 0;
  bool waits = false;
  for (const Transition& t : a.transitions_from(s)) {
    if (a.alphabet()[t.event].controllable()) {
      c = std::min(c, rank[t.target]);
    } else {
      waits = true;
      u = std::max(u, rank[t.target]);
    }
  }
  const std::size_t best = std::min(c, waits ? u : kNoRank);
  return best == kNoRank ? kNoRank : best + 1;
}

const std::set<std::string> kControllable{"a", "b", "c"};

}  // namespace

TEST_CASE("attractor ranks: controllable events are urgent, waiting takes the worst") {
  SECTION("a controllable shortcut beats waiting") {
    // 0 may wait for u (to 1, two steps from the goal 3) or take a straight to 3.
    const Automaton a = build("A", 4, {{0, "u", 1}, {1, "a", 2}, {2, "b", 3}, {0, "a", 3}}, {3},
                              kControllable);
    CHECK(attractor_ranks(a) == std::vector<std::size_t>{1, 2, 1, 0});
  }
  SECTION("waiting beats a longer controllable route") {
    const Automaton a =
        build("A", 4, {{0, "u", 3}, {0, "a", 1}, {1, "b", 2}, {2, "c", 3}}, {3}, kControllable);
    CHECK(attractor_ranks(a) == std::vector<std::size_t>{1, 2, 1, 0});
  }
  SECTION("waiting counts the greatest rank among all uncontrollable successors") {
    // 0 waits for u (goal) or v (to 1, two steps away): 1 + max(0, 2).
    const Automaton a =
        build("A", 4, {{0, "u", 3}, {0, "v", 1}, {1, "a", 2}, {2, "b", 3}}, {3}, kControllable);
    CHECK(attractor_ranks(a) == std::vector<std::size_t>{3, 2, 1, 0});
  }
  SECTION("an unranked uncontrollable successor spoils waiting, not a ranked control") {
    // 0: u into the dead end 4, a into the goal; 1: u into the dead end, v into the goal.
    const Automaton a =
        build("A", 5, {{0, "u", 4}, {0, "a", 3}, {1, "u", 4}, {1, "v", 3}}, {3}, kControllable);
    const std::vector<std::size_t> ranks = attractor_ranks(a);
    CHECK(ranks[0] == 1);
    CHECK(ranks[1] == kNoRank);
    CHECK(ranks[4] == kNoRank);  // a deadlock that is not marked
  }
  SECTION("deadlocks and cycles away from the goal stay unranked") {
    // 0 loops on u forever or moves by a into 1, which loops on b; 2 is marked.
    const Automaton a = build("A", 3, {{0, "u", 0}, {0, "a", 1}, {1, "b", 1}}, {2}, kControllable);
    CHECK(attractor_ranks(a) == std::vector<std::size_t>{kNoRank, kNoRank, 0});
  }
  SECTION("an uncontrollable self-loop counts once the state is ranked otherwise") {
    // 0 loops on u and moves by a into the goal: ranked by a, and then its loop is no
    // obstacle for 1, which waits for v into 0.
    const Automaton a = build("A", 3, {{0, "u", 0}, {0, "a", 2}, {1, "v", 0}}, {2}, kControllable);
    CHECK(attractor_ranks(a) == std::vector<std::size_t>{1, 2, 0});
  }
  SECTION("marked states have rank 0 whatever leaves them") {
    const Automaton a = build("A", 2, {{0, "u", 1}, {1, "a", 0}}, {0}, kControllable);
    CHECK(attractor_ranks(a) == std::vector<std::size_t>{0, 1});
  }
  SECTION("an empty loop has no ranks") {
    CHECK(attractor_ranks(Automaton()).empty());
  }
}

TEST_CASE("attractor ranks refuse a nondeterministic loop") {
  const Automaton a = build("N", 2, {{0, "a", 0}, {0, "a", 1}}, {1}, kControllable);
  CHECK_THROWS_AS(attractor_ranks(a), ModelError);
}

TEST_CASE("attractor ranks meet the layers of their definition on random automata") {
  std::mt19937_64 rng(0xa77ac7);
  std::size_t ranked = 0, unranked = 0, deep = 0, mixed_ranked = 0;
  for (int round = 0; round < 600; ++round) {
    test::RandomAutomatonOptions options;
    options.states = static_cast<StateId>(1 + test::random_below(rng, 12));
    options.events = static_cast<EventId>(1 + test::random_below(rng, 4));
    options.density = 0.2 + 0.1 * static_cast<double>(test::random_below(rng, 5));
    options.marked_probability = 0.05 + 0.1 * static_cast<double>(test::random_below(rng, 3));
    const Automaton a = test::random_automaton(rng, options);
    CAPTURE(round);
    const std::vector<std::size_t> ranks = attractor_ranks(a);
    REQUIRE(ranks == layered_ranks(a));
    for (StateId s = 0; s < a.num_states(); ++s) {
      REQUIRE(ranks[s] == equation_rank(a, ranks, s));
      (ranks[s] == kNoRank ? unranked : ranked) += 1;
      deep += ranks[s] != kNoRank && ranks[s] >= 3;
      bool controllable = false, uncontrollable = false;
      for (const Transition& t : a.transitions_from(s))
        (a.alphabet()[t.event].controllable() ? controllable : uncontrollable) = true;
      mixed_ranked += controllable && uncontrollable && ranks[s] != kNoRank && ranks[s] > 0;
    }
  }
  // The instances exercise every kind of state.
  CHECK(ranked > 500);
  CHECK(unranked > 500);
  CHECK(deep > 100);
  CHECK(mixed_ranked > 100);
}
