#include <catch2/catch.hpp>

#include <functional>
#include <random>

#include "automaton_equality.h"
#include "des/core/automaton.h"
#include "des/operations/trim.h"
#include "des/support/error.h"
#include "random_automata.h"

using namespace des;

namespace {

Alphabet events(std::size_t count) {
  std::vector<Event> list;
  for (std::size_t k = 0; k < count; ++k) list.push_back({"e" + std::to_string(k)});
  return Alphabet(std::move(list));
}

// The CSR arrays of a valid automaton with one field broken.
Automaton with_arrays(std::vector<std::uint64_t> offsets, std::vector<Transition> transitions,
                      std::vector<StateId> initial = {0}, std::vector<std::uint8_t> marked = {0, 1}) {
  return Automaton("a", events(2), 2, std::move(offsets), std::move(transitions),
                   std::move(initial), std::move(marked));
}

}  // namespace

TEST_CASE("the CSR constructor checks the order and ranges it promises") {
  CHECK_NOTHROW(with_arrays({0, 2, 2}, {{0, 1}, {1, 0}}));
  CHECK_NOTHROW(with_arrays({0, 2, 2}, {{0, 0}, {0, 1}}));  // nondeterministic is fine
  const auto rejects = [](const std::function<Automaton()>& make, const char* reason) {
    CHECK_THROWS_WITH(make(), Catch::Contains(reason));
  };
  rejects([] { return with_arrays({0, 2, 2}, {{1, 0}, {0, 1}}); }, "not sorted");
  rejects([] { return with_arrays({0, 2, 2}, {{0, 1}, {0, 1}}); }, "without duplicates");
  rejects([] { return with_arrays({0, 1, 1}, {{2, 1}}); }, "out of range");
  rejects([] { return with_arrays({0, 1, 1}, {{0, 2}}); }, "out of range");
  rejects([] { return with_arrays({0, 2, 1}, {{0, 1}}); }, "offsets decrease or overrun");
  rejects([] { return with_arrays({1, 1, 1}, {{0, 1}}); }, "inconsistent");
  rejects([] { return with_arrays({0, 1, 2}, {{0, 1}}); }, "inconsistent");
  rejects([] { return with_arrays({0, 0, 0}, {}, {2}); }, "initial states");
  rejects([] { return with_arrays({0, 0, 0}, {}, {1, 0}); }, "initial states");
  rejects([] { return with_arrays({0, 0, 0}, {}, {0}, {0, 2}); }, "marking");
}

TEST_CASE("RowBuilder builds what AutomatonBuilder builds, from rows in order") {
  std::mt19937_64 rng(11);
  for (int instance = 0; instance < 200; ++instance) {
    test::RandomAutomatonOptions options;
    options.states = static_cast<StateId>(1 + instance % 9);
    options.events = static_cast<EventId>(1 + instance % 4);
    options.deterministic = instance % 2 == 0;
    const Automaton a = test::random_automaton(rng, options);
    RowBuilder rows(a.name(), a.alphabet().size(), a.num_states(), a.num_transitions());
    for (StateId s = 0; s < a.num_states(); ++s)
      for (const Transition& t : a.transitions_from(s)) rows.add(s, t.event, t.target);
    for (StateId s : a.initial_states()) rows.add_initial(s);
    for (StateId s = 0; s < a.num_states(); ++s) rows.set_marked(s, a.is_marked(s));
    rows.set_state_names(a.state_names());
    test::require_equal(std::move(rows).build(a.alphabet()), a);
  }
}

TEST_CASE("RowBuilder rejects rows out of order and ids out of range") {
  const auto builder = [] { return RowBuilder("r", 2, 3); };
  {
    RowBuilder b = builder();
    b.add(1, 0, 2);
    CHECK_THROWS_WITH(b.add(0, 0, 1), Catch::Contains("order"));
  }
  {
    RowBuilder b = builder();
    b.add(1, 1, 2);
    CHECK_THROWS_WITH(b.add(1, 0, 2), Catch::Contains("order"));
    CHECK_THROWS_WITH(b.add(1, 1, 2), Catch::Contains("order"));
    CHECK_NOTHROW(b.add(2, 0, 0));
  }
  {
    RowBuilder b = builder();
    CHECK_THROWS_WITH(b.add(3, 0, 0), Catch::Contains("out of range"));
    CHECK_THROWS_WITH(b.add(0, 2, 0), Catch::Contains("out of range"));
    b.add(0, 0, 1);
    CHECK_THROWS_WITH(b.add(0, 1, 3), Catch::Contains("out of range"));
    CHECK_THROWS_WITH(b.add_initial(3), Catch::Contains("out of range"));
    CHECK_THROWS_WITH(b.set_marked(3), Catch::Contains("out of range"));
    CHECK_THROWS_AS(b.set_state_names({"x"}), ModelError);
    CHECK_THROWS_WITH(std::move(b).build(events(3)), Catch::Contains("3 events"));
  }
  {
    // Rows that are skipped are empty.
    RowBuilder b = builder();
    b.add(2, 1, 0);
    b.add_initial(0);
    const Automaton a = std::move(b).build(events(2));
    CHECK(a.transitions_from(0).empty());
    CHECK(a.transitions_from(1).empty());
    CHECK(a.transitions_from(2).size() == 1);
    CHECK(a.offsets() == std::vector<std::uint64_t>{0, 0, 0, 1});
  }
}

TEST_CASE("builder sorts transitions by (source, event, target) and drops duplicates") {
  AutomatonBuilder b("a");
  EventId x = b.add_event({"x"});
  EventId y = b.add_event({"y"});
  StateId s0 = b.add_state("s0"), s1 = b.add_state("s1");
  b.add_transition(s0, y, s1);
  b.add_transition(s0, x, s1);
  b.add_transition(s0, x, s0);
  b.add_transition(s0, x, s0);
  b.add_initial(s0);
  Automaton a = std::move(b).build();
  REQUIRE(a.num_transitions() == 3);
  auto r = a.transitions_from(s0);
  std::vector<Transition> got(r.begin(), r.end());
  CHECK(got == std::vector<Transition>{{x, s0}, {x, s1}, {y, s1}});
  CHECK_FALSE(a.is_deterministic());
  CHECK(a.successor(s0, y) == s1);
  CHECK(a.successor(s1, x) == kNoState);
}

TEST_CASE("builder rejects transitions on unknown states") {
  AutomatonBuilder b;
  EventId x = b.add_event({"x"});
  b.add_states(1);
  b.add_transition(0, x, 3);
  CHECK_THROWS_AS(std::move(b).build(), ModelError);
}

TEST_CASE("trim keeps states that are reachable and coreachable") {
  // 0 -a-> 1 -b-> 2(marked); 1 -c-> 3 (blocking); 4 unreachable
  AutomatonBuilder b;
  EventId a = b.add_event({"a"}), bb = b.add_event({"b"}), c = b.add_event({"c"});
  b.add_states(5);
  b.add_initial(0);
  b.set_marked(2);
  b.set_marked(4);
  b.add_transition(0, a, 1);
  b.add_transition(1, bb, 2);
  b.add_transition(1, c, 3);
  b.add_transition(4, a, 0);
  Automaton g = std::move(b).build();
  Automaton t = trim(g);
  CHECK(t.num_states() == 3);
  CHECK(t.num_transitions() == 2);
  CHECK(t.initial_state() == 0);
  CHECK(t.is_marked(2));
  auto rev = reverse_index(g);
  CHECK(rev.offsets[1] == 1);  // state 0 has one predecessor (4)
  CHECK(rev.sources[0] == 4);
}
