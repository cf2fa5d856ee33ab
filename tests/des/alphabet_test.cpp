// The alphabet's flat name index against std::unordered_map on random names: ids in
// insertion order, a second add of a name returns the first id and changes nothing,
// present and absent names are found or not, across growth, reserve, copy and move.
// O(names) per case.

#include <catch2/catch.hpp>

#include <cstdint>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "des/core/alphabet.h"

using namespace des;

namespace {

// Short names over a small alphabet, so that duplicates and shared prefixes are common;
// the empty name and names with a NUL byte are among them.
std::string random_name(std::mt19937_64& rng) {
  static const std::string letters = std::string("ab_1\0", 5);
  std::uniform_int_distribution<int> length(0, 7), letter(0, static_cast<int>(letters.size()) - 1);
  std::string name;
  for (int k = length(rng); k > 0; --k) name += letters[static_cast<std::size_t>(letter(rng))];
  return name;
}

void check_against(const Alphabet& alphabet,
                   const std::unordered_map<std::string, EventId>& reference,
                   std::mt19937_64& rng) {
  REQUIRE(alphabet.size() == reference.size());
  for (const auto& [name, id] : reference) {
    CHECK(alphabet.find(name) == id);
    CHECK(alphabet[id].name == name);
  }
  for (int k = 0; k < 2000; ++k) {
    const std::string probe = random_name(rng) + "x";  // "x" is in no added name
    CHECK(alphabet.find(probe) == Alphabet::kNoEvent);
    CHECK_FALSE(alphabet.contains(probe));
  }
}

}  // namespace

TEST_CASE("alphabet lookups agree with an unordered_map on random names") {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 rng(seed);
    Alphabet alphabet;
    if (seed % 2 == 0) alphabet.reserve(seed * 100);
    std::unordered_map<std::string, EventId> reference;
    const int adds = static_cast<int>(seed) * 500;
    for (int k = 0; k < adds; ++k) {
      const std::string name = random_name(rng);
      const auto [it, inserted] = reference.emplace(name, static_cast<EventId>(reference.size()));
      const Control control = k % 2 ? Control::controllable : Control::uncontrollable;
      const EventId id = alphabet.add(Event{name, control});
      CHECK(id == it->second);
      // A repeated name keeps the attributes it was first added with.
      if (inserted) CHECK(alphabet[id].control == control);
    }
    check_against(alphabet, reference, rng);

    const Alphabet copy = alphabet;
    check_against(copy, reference, rng);
    Alphabet moved = std::move(alphabet);
    check_against(moved, reference, rng);
    const EventId fresh = moved.add("a fresh name");
    CHECK(fresh == reference.size());
    CHECK(copy.find("a fresh name") == Alphabet::kNoEvent);
  }
}

TEST_CASE("an empty alphabet finds nothing and a repeated add keeps the first event") {
  Alphabet alphabet;
  CHECK(alphabet.find("") == Alphabet::kNoEvent);
  CHECK(alphabet.find("a") == Alphabet::kNoEvent);
  CHECK(alphabet.add(Event{"a", Control::controllable}) == 0);
  CHECK(alphabet.add(Event{"b"}) == 1);
  CHECK(alphabet.add(Event{"a", Control::uncontrollable, false}) == 0);
  CHECK(alphabet.size() == 2);
  CHECK(alphabet[0].controllable());
  CHECK(alphabet[0].observable);
  CHECK(alphabet.add("") == 2);
  CHECK(alphabet.find("") == 2);
}

TEST_CASE("the index answers for the names as added, as a map keyed by them would") {
  Alphabet alphabet;
  alphabet.add("old");
  alphabet[0].name = "new";
  CHECK(alphabet.find("old") == 0);
  CHECK(alphabet.find("new") == Alphabet::kNoEvent);
}
