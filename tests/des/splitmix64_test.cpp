// splitmix64: the generator step and the generator object follow the reference
// sequence of Steele, Lea and Flood from seed 0, and the hash tables' mixer is its
// finaliser.

#include <catch2/catch.hpp>

#include <cstdint>

#include "des/support/splitmix64.h"

namespace des {
namespace {

TEST_CASE("splitmix64 follows the reference sequence") {
  CHECK(splitmix64(0) == 0xE220A8397B1DCDAFull);
  SplitMix64 generator(0);
  CHECK(generator.next() == 0xE220A8397B1DCDAFull);
  CHECK(generator.next() == 0x6E789E6AA1B965F4ull);
  CHECK(generator.next() == 0x06C45D188009454Full);
  CHECK(splitmix64(kSplitmix64Gamma) == 0x6E789E6AA1B965F4ull);
  CHECK(splitmix64_mix(kSplitmix64Gamma) == splitmix64(0));
  static_assert(splitmix64_mix(0) == 0, "the finaliser fixes zero");
}

}  // namespace
}  // namespace des
