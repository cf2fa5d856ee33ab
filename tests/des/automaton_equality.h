#pragma once
// Test helper: field-by-field equality of two automata, for round-trip tests of the
// formats.

#include <catch2/catch.hpp>

#include "des/automaton.h"

namespace des::test {

/// `with_names` = false ignores state names (formats that do not keep them).
inline void require_equal(const Automaton& a, const Automaton& b, bool with_names = true) {
  REQUIRE(a.name() == b.name());
  REQUIRE(a.alphabet().size() == b.alphabet().size());
  for (EventId e = 0; e < a.alphabet().size(); ++e) {
    CHECK(a.alphabet()[e].name == b.alphabet()[e].name);
    CHECK(a.alphabet()[e].control == b.alphabet()[e].control);
    CHECK(a.alphabet()[e].observable == b.alphabet()[e].observable);
  }
  REQUIRE(a.num_states() == b.num_states());
  if (with_names) CHECK(a.state_names() == b.state_names());
  CHECK(a.initial_states() == b.initial_states());
  CHECK(a.marked() == b.marked());
  CHECK(a.offsets() == b.offsets());
  CHECK(a.transitions() == b.transitions());
}

}  // namespace des::test
