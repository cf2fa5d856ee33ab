#pragma once
// The state counts a benchmark takes as its arguments, shared by the benchmarks whose
// series are sizes of one family.

#include <exception>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "des/core/automaton.h"

namespace des::bench {

/// The counts argv[1..] name, or nullopt after printing "usage: USAGE" to stderr when one
/// is not a number; empty when none is given.
inline std::optional<std::vector<StateId>> state_counts(int argc, char** argv, const std::string& usage) {
  std::vector<StateId> counts;
  try {
    for (int i = 1; i < argc; ++i) counts.push_back(static_cast<StateId>(std::stoul(argv[i])));
  } catch (const std::exception&) {
    std::cerr << "usage: " << usage << '\n';
    return std::nullopt;
  }
  return counts;
}

}  // namespace des::bench
