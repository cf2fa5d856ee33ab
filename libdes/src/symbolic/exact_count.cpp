// Exact counts of composed states in BDD-represented sets (see exact_count.h).

#include "symbolic/exact_count.h"

#include <algorithm>
#include <unordered_map>

namespace des::detail {

BigCount::BigCount(std::uint64_t value) {
  while (value != 0) {
    limbs_.push_back(static_cast<std::uint32_t>(value));
    value >>= 32;
  }
}

void BigCount::trim() {
  while (!limbs_.empty() && limbs_.back() == 0) limbs_.pop_back();
}

BigCount& BigCount::operator+=(const BigCount& other) {
  if (limbs_.size() < other.limbs_.size()) limbs_.resize(other.limbs_.size(), 0);
  std::uint64_t carry = 0;
  for (std::size_t i = 0; i < limbs_.size(); ++i) {
    carry += limbs_[i];
    if (i < other.limbs_.size()) carry += other.limbs_[i];
    limbs_[i] = static_cast<std::uint32_t>(carry);
    carry >>= 32;
  }
  if (carry != 0) limbs_.push_back(static_cast<std::uint32_t>(carry));
  return *this;
}

BigCount BigCount::shifted_left(unsigned bits) const {
  if (is_zero() || bits == 0) return *this;
  BigCount out;
  out.limbs_.assign(bits / 32, 0);
  const unsigned shift = bits % 32;
  std::uint32_t carry = 0;
  for (std::uint32_t limb : limbs_) {
    out.limbs_.push_back(shift == 0 ? limb : (limb << shift) | carry);
    carry = shift == 0 ? 0 : limb >> (32 - shift);
  }
  out.limbs_.push_back(carry);
  out.trim();
  return out;
}

double BigCount::small_value() const {
  if (limbs_.size() > 2 || (limbs_.size() == 2 && limbs_[1] >= (1u << 21))) return -1;
  std::uint64_t v = 0;
  for (std::size_t i = limbs_.size(); i-- > 0;) v = v << 32 | limbs_[i];
  return static_cast<double>(v);
}

std::string BigCount::decimal() const {
  if (is_zero()) return "0";
  std::vector<std::uint32_t> rest = limbs_;
  std::string digits;
  // Nine decimal digits per long division by 10^9.
  while (!rest.empty()) {
    std::uint64_t remainder = 0;
    for (std::size_t i = rest.size(); i-- > 0;) {
      const std::uint64_t current = remainder << 32 | rest[i];
      rest[i] = static_cast<std::uint32_t>(current / 1000000000u);
      remainder = current % 1000000000u;
    }
    while (!rest.empty() && rest.back() == 0) rest.pop_back();
    for (int d = 0; d < 9; ++d) {
      digits.push_back(static_cast<char>('0' + remainder % 10));
      remainder /= 10;
      if (rest.empty() && remainder == 0) break;
    }
  }
  std::reverse(digits.begin(), digits.end());
  return digits;
}

BigCount count_states(const bdd& states, const StateEncoding& encoding) {
  // The rank of each current-state variable among them, by level: a node skipping r
  // ranks doubles its count r times.
  const int variables = encoding.num_variables();
  std::vector<int> current;
  for (int v = 0; v < variables; v += 2) current.push_back(v);
  std::sort(current.begin(), current.end(),
            [](int a, int b) { return bdd_var2level(a) < bdd_var2level(b); });
  std::vector<unsigned> rank(static_cast<std::size_t>(variables), 0);
  for (std::size_t i = 0; i < current.size(); ++i) rank[static_cast<std::size_t>(current[i])] = static_cast<unsigned>(i);
  const auto total = static_cast<unsigned>(current.size());
  const auto rank_of = [&](int node) { return node < 2 ? total : rank[static_cast<std::size_t>(bdd_var(node))]; };

  std::unordered_map<int, BigCount> memo;
  const auto count = [&](const auto& self, int node) -> BigCount {
    if (node == 0) return {};
    if (node == 1) return BigCount(1);
    if (auto it = memo.find(node); it != memo.end()) return it->second;
    const int low = bdd_low(node), high = bdd_high(node);
    const unsigned here = rank_of(node);
    BigCount sum = self(self, low).shifted_left(rank_of(low) - here - 1);
    sum += self(self, high).shifted_left(rank_of(high) - here - 1);
    return memo.emplace(node, std::move(sum)).first->second;
  };
  const int root = states.id();
  return count(count, root).shifted_left(rank_of(root));
}

}  // namespace des::detail
