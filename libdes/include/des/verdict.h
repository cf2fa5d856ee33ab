#pragma once
// The answer of a check: whether a property holds and, when it does not, a witness.

#include <string>
#include <vector>

namespace des {

struct Verdict {
  bool holds = true;
  /// A string of event names that exhibits the failure (shortest where the check says so).
  std::vector<std::string> witness;
  /// One sentence saying what the witness shows.
  std::string explanation;
};

}  // namespace des
