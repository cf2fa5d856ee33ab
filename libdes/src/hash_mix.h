#pragma once
// The 64-bit mixer of libdes's hash tables: the finaliser of splitmix64 (Steele, Lea and
// Flood 2014), a bijection whose every output bit depends on every input bit. O(1).

#include <cstdint>

namespace des::detail {

inline std::uint64_t mix64(std::uint64_t x) {
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

/// Seed of a hash chain h = mix64(h + word).
inline constexpr std::uint64_t kHashSeed = 0x9e3779b97f4a7c15ull;

}  // namespace des::detail
