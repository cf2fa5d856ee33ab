#pragma once
// Test helper: equality of two automata, for round-trip tests of the formats; a
// failure names the first field that differs.

#include <catch2/catch.hpp>

#include "automaton_difference.h"
#include "des/core/automaton.h"

namespace des::test {

/// `with_names` = false ignores state names (formats that do not keep them).
inline void require_equal(const Automaton& a, const Automaton& b, bool with_names = true) {
  REQUIRE(first_difference(a, b, with_names) == "");
}

}  // namespace des::test
