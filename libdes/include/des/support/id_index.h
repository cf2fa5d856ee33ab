#pragma once
// The one hash index of libdes from keys to 32-bit ids (event names, subsets of states,
// pairs of states): linear probing over a power-of-two table kept at most half full
// (Knuth, TAOCP 6.4). O(1) expected per find and insert, O(size) per doubling.
// The product explorer alone keeps a tuple table of its own, measured faster for tuples.

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace des::detail {

/// The caller keeps the keys; the index keeps each id beside 32 bits of its key's hash,
/// so that a probe compares keys only on a probable match and growing never rehashes a
/// key. Keys are given by a 64-bit hash (its low 32 bits both place and tag the entry,
/// so the hash must mix them well) and a predicate `equal(id)`: whether the stored key
/// of `id` is the one looked for. Ids are the caller's, usually dense in insertion
/// order, and must differ from kAbsent. The class is public only because Alphabet holds
/// one.
class IdIndex {
 public:
  using Id = std::uint32_t;
  static constexpr Id kAbsent = static_cast<Id>(-1);

  /// Where a key is (id), or the free slot it would take (id == kAbsent).
  struct Position {
    Id id;
    std::size_t slot;
  };

  IdIndex() = default;
  /// Copies into storage advised for huge pages: an index can hold 10^6 names.
  IdIndex(const IdIndex& other);
  IdIndex& operator=(const IdIndex& other) {
    if (this != &other) *this = IdIndex(other);
    return *this;
  }
  IdIndex(IdIndex&&) noexcept = default;
  IdIndex& operator=(IdIndex&&) noexcept = default;

  std::size_t size() const { return size_; }

  template <class Equal>
  Id find(std::uint64_t hash, const Equal& equal) const {
    if (slots_.empty()) return kAbsent;
    return locate(hash, equal).id;
  }

  /// The id of the key, or `id` after recording it; whether it is new.
  template <class Equal>
  std::pair<Id, bool> insert(std::uint64_t hash, Id id, const Equal& equal) {
    make_room(1);
    const Position at = locate(hash, equal);
    if (at.id != kAbsent) return {at.id, false};
    place(at, hash, id);
    return {id, true};
  }

  /// The two halves of insert, for a caller that must store the key between them and
  /// wants the index unchanged if that fails: make_room first, then locate, then place
  /// the new key at the position found, which allocates nothing.
  void make_room(std::size_t more) {
    if (2 * (size_ + more) > slots_.size()) reserve(size_ + more);
  }
  template <class Equal>
  Position locate(std::uint64_t hash, const Equal& equal) const {
    const auto tag = static_cast<std::uint32_t>(hash);
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t at = tag & mask;; at = (at + 1) & mask) {
      const Slot& slot = slots_[at];
      if (slot.id == kAbsent) return {kAbsent, at};
      if (slot.tag == tag && equal(slot.id)) return {slot.id, at};
    }
  }
  void place(const Position& at, std::uint64_t hash, Id id) {
    slots_[at.slot] = {static_cast<std::uint32_t>(hash), id};
    ++size_;
  }

  /// Room for `count` keys in all without growing.
  void reserve(std::size_t count) {
    std::size_t capacity = slots_.empty() ? kSmallest : slots_.size();
    while (capacity < 2 * count) capacity *= 2;
    if (capacity > slots_.size()) grow_to(capacity);
  }

  /// Brings the first slot a key of `hash` probes into cache, ahead of its lookup.
  void prefetch(std::uint64_t hash) const {
    if (!slots_.empty())
      __builtin_prefetch(&slots_[static_cast<std::uint32_t>(hash) & (slots_.size() - 1)]);
  }

 private:
  struct Slot {
    std::uint32_t tag;
    Id id;  // kAbsent when the slot is free
  };
  static constexpr std::size_t kSmallest = 16;

  // Into storage advised for huge pages; re-places the entries by their tags.
  void grow_to(std::size_t capacity);

  std::vector<Slot> slots_;
  std::size_t size_ = 0;
};

}  // namespace des::detail
