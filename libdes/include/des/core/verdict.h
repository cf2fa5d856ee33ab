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
  /// The observation checks only: a string of the supervised language that an observer
  /// cannot tell from the witness (same projection onto the observable events).
  std::vector<std::string> look_alike;
};

}  // namespace des
