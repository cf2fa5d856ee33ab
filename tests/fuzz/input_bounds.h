#pragma once
// Which inputs the automaton harnesses skip: those that may declare very many states in
// a few bytes ("states": 4000000000, <Consecutive> 1 4000000000), whose O(n) time and
// memory the formats allow on purpose. One pass over the input.

#include <cstddef>
#include <cstdint>

namespace des::fuzz {

// Well above what the seeds need; far below what would make one input take seconds.
inline constexpr std::uint64_t kMaxFuzzedCount = 10'000;

/// Whether some run of decimal digits in the input has a value in [kMaxFuzzedCount,
/// 2^32]: a state count or index the readers could accept. Larger values still get
/// fuzzed, as the readers must reject them.
inline bool mentions_large_count(const std::uint8_t* data, std::size_t size) {
  constexpr std::uint64_t kLargest = std::uint64_t{1} << 32;
  std::uint64_t value = 0;
  bool in_number = false;
  for (std::size_t k = 0; k <= size; ++k) {
    if (k < size && data[k] >= '0' && data[k] <= '9') {
      // Saturating: a longer run is above kLargest whatever follows.
      value = value > kLargest ? value : value * 10 + (data[k] - '0');
      in_number = true;
      continue;
    }
    if (in_number && value >= kMaxFuzzedCount && value <= kLargest) return true;
    value = 0;
    in_number = false;
  }
  return false;
}

}  // namespace des::fuzz
