#pragma once
// The sizes of Wonham's small factory (MACH1, MACH2, BUF) and transfer line (M1, M2, TU,
// B1, B2) as tests/data writes them by hand in each format: a file's automaton is
// checked against them before its round trip.

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "des/core/automaton.h"

namespace des::test {

struct TextbookSize {
  std::string name;
  StateId states;
  std::size_t transitions, events;
  long controllable;
};

inline const std::vector<TextbookSize>& textbook_sizes() {
  static const std::vector<TextbookSize> sizes{
      {"MACH1", 3, 4, 4, 2}, {"MACH2", 3, 4, 4, 2}, {"BUF", 2, 2, 2, 1}, {"M1", 2, 2, 2, 1},
      {"M2", 2, 2, 2, 1},    {"TU", 2, 3, 3, 1},    {"B1", 4, 9, 3, 1},  {"B2", 2, 2, 2, 1}};
  return sizes;
}

inline void check_textbook_size(const Automaton& a, const TextbookSize& size) {
  CHECK(a.num_states() == size.states);
  CHECK(a.num_transitions() == size.transitions);
  CHECK(a.alphabet().size() == size.events);
  CHECK(std::count_if(a.alphabet().begin(), a.alphabet().end(), [](const Event& e) { return e.controllable(); }) ==
        size.controllable);
}

}  // namespace des::test
