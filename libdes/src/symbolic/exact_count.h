#pragma once
// Exact sizes of BDD-represented sets, which outgrow every machine integer (a transfer
// line of 20 machines has 2.3e16 supervisor states, 64 philosophers about 1e30): an
// unsigned integer of any length with the two operations counting needs, and the count
// of the composed states in a set, one memoised pass over its nodes, O(nodes * limbs).

#include <cstdint>
#include <string>
#include <vector>

#include "symbolic/bdd_session.h"
#include "symbolic/state_encoding.h"

namespace des::detail {

class BigCount {
 public:
  BigCount() = default;
  explicit BigCount(std::uint64_t value);
  BigCount& operator+=(const BigCount& other);
  BigCount shifted_left(unsigned bits) const;
  bool is_zero() const { return limbs_.empty(); }
  /// The value when it is below 2^53 (exact as a JSON number), else -1.
  double small_value() const;
  std::string decimal() const;
  friend bool operator==(const BigCount& a, const BigCount& b) { return a.limbs_ == b.limbs_; }

 private:
  void trim();
  std::vector<std::uint32_t> limbs_;  // least significant first, no leading zero limb
};

/// How many composed states the set `states` (a BDD over current-state variables only)
/// holds, under the variable order in force now.
BigCount count_states(const bdd& states, const StateEncoding& encoding);

}  // namespace des::detail
