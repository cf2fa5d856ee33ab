#pragma once
// splitmix64 (Steele, Lea and Flood 2014), the one place for its constants: the
// generator step, its finaliser (the mixer of libdes's hash tables) and a small
// generator object. O(1) per call.

#include <cstdint>

namespace des {

/// The increment of the generator's state, 2^64 divided by the golden ratio.
inline constexpr std::uint64_t kSplitmix64Gamma = 0x9e3779b97f4a7c15ull;

/// The finaliser: a bijection of 64-bit words in which every output bit depends on every
/// input bit.
constexpr std::uint64_t splitmix64_mix(std::uint64_t x) {
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

/// One step of the generator: the output that follows state `x`, the finaliser of
/// x + gamma. A pure function of `x`, so chains of it key values by tuples.
constexpr std::uint64_t splitmix64(std::uint64_t x) { return splitmix64_mix(x + kSplitmix64Gamma); }

/// The generator itself: successive outputs from a seed.
class SplitMix64 {
 public:
  explicit constexpr SplitMix64(std::uint64_t seed) : state_(seed) {}
  constexpr std::uint64_t next() {
    state_ += kSplitmix64Gamma;
    return splitmix64_mix(state_);
  }

 private:
  std::uint64_t state_;
};

}  // namespace des
