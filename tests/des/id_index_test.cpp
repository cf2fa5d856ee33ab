// The id index against std::unordered_map: random integers and random strings,
// inserted, found, copied and grown, must give the same ids and the same answers for
// absent keys, including through the split make_room/locate/place insertion.

#include <catch2/catch.hpp>

#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "des/support/hash_mix.h"
#include "des/support/id_index.h"

namespace des {
namespace {

using detail::IdIndex;

TEST_CASE("the id index maps integer keys to ids as an unordered_map does") {
  std::mt19937_64 random(7);
  std::vector<std::uint64_t> keys;  // keys[id]
  std::unordered_map<std::uint64_t, IdIndex::Id> reference;
  IdIndex index;
  const auto hash = [](std::uint64_t key) { return detail::mix64(key); };
  for (int step = 0; step < 200000; ++step) {
    // Few enough distinct values that about a third of the insertions repeat a key.
    const std::uint64_t key = random() % 150000;
    const auto same = [&](IdIndex::Id id) { return keys[id] == key; };
    const auto next = static_cast<IdIndex::Id>(keys.size());
    const auto [id, fresh] = index.insert(hash(key), next, same);
    const auto [it, expected_fresh] = reference.emplace(key, next);
    REQUIRE(fresh == expected_fresh);
    REQUIRE(id == it->second);
    if (fresh) keys.push_back(key);
  }
  CHECK(index.size() == reference.size());
  for (int probe = 0; probe < 100000; ++probe) {
    const std::uint64_t key = random() % 300000;
    const auto found = index.find(hash(key), [&](IdIndex::Id id) { return keys[id] == key; });
    const auto it = reference.find(key);
    REQUIRE(found == (it == reference.end() ? IdIndex::kAbsent : it->second));
  }

  const IdIndex copy(index);
  for (const auto& [key, id] : reference) {
    const std::uint64_t k = key;
    REQUIRE(copy.find(hash(k), [&](IdIndex::Id i) { return keys[i] == k; }) == id);
  }
}

TEST_CASE("the id index maps string keys to ids, placing new keys in two steps") {
  std::mt19937_64 random(11);
  std::vector<std::string> names;
  std::unordered_map<std::string, IdIndex::Id> reference;
  IdIndex index;
  index.reserve(1000);  // then grows past it
  for (int step = 0; step < 50000; ++step) {
    std::string name(1 + random() % 6, 'a');
    for (char& c : name) c = static_cast<char>('a' + random() % 4);
    const std::uint64_t hash = std::hash<std::string>{}(name);
    const auto same = [&](IdIndex::Id id) { return names[id] == name; };
    index.make_room(1);
    const IdIndex::Position at = index.locate(hash, same);
    const auto it = reference.find(name);
    if (it == reference.end()) {
      REQUIRE(at.id == IdIndex::kAbsent);
      const auto id = static_cast<IdIndex::Id>(names.size());
      names.push_back(name);
      index.place(at, hash, id);
      reference.emplace(name, id);
    } else {
      REQUIRE(at.id == it->second);
    }
  }
  CHECK(index.size() == reference.size());
  CHECK(index.find(std::hash<std::string>{}("zz"),
                   [&](IdIndex::Id id) { return names[id] == "zz"; }) == IdIndex::kAbsent);
  for (const auto& [name, id] : reference) {
    const std::string& n = name;
    REQUIRE(index.find(std::hash<std::string>{}(n), [&](IdIndex::Id i) { return names[i] == n; }) ==
            id);
  }
}

TEST_CASE("an empty id index finds nothing") {
  const IdIndex index;
  CHECK(index.size() == 0);
  CHECK(index.find(42, [](IdIndex::Id) { return true; }) == IdIndex::kAbsent);
}

}  // namespace
}  // namespace des
