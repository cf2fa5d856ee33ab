// Alphabets and their name index: linear probing over a power-of-two table kept at most
// half full, 32-bit hash tags per slot, names in one contiguous buffer. O(1) expected per
// add and find; growing moves the slots by their tags, O(size); a batch of n names is
// O(n) with its probes prefetched.

#include "des/alphabet.h"

#include <functional>

#include "des/error.h"
#include "platform/large_array.h"

namespace des {

namespace {

std::uint32_t hash_of(std::string_view name) {
  return static_cast<std::uint32_t>(std::hash<std::string_view>{}(name));
}

}  // namespace

EventNameIndex::EventNameIndex(const EventNameIndex& other) {
  reserve_large(slots_, other.slots_.size());
  slots_.assign(other.slots_.begin(), other.slots_.end());
  names_.reserve(other.names_.size());
  advise_large_array(names_.data(), names_.capacity());
  names_.assign(other.names_);
  reserve_large(ends_, other.ends_.size());
  ends_.assign(other.ends_.begin(), other.ends_.end());
}

EventNameIndex& EventNameIndex::operator=(const EventNameIndex& other) {
  if (this != &other) *this = EventNameIndex(other);
  return *this;
}

EventId EventNameIndex::find(std::string_view name) const {
  if (slots_.empty()) return kEmpty;
  const std::uint32_t hash = hash_of(name);
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t at = hash & mask;; at = (at + 1) & mask) {
    const Slot& slot = slots_[at];
    if (slot.id == kEmpty) return kEmpty;
    if (slot.hash == hash && name_of(slot.id) == name) return slot.id;
  }
}

std::pair<EventId, bool> EventNameIndex::insert(std::string_view name) {
  // Half full at most, so that probe runs stay short and an empty slot always exists.
  if (2 * (size() + 1) > slots_.size()) grow_to(slots_.empty() ? 16 : 2 * slots_.size());
  return insert_hashed(name, hash_of(name));
}

std::pair<EventId, bool> EventNameIndex::insert_hashed(std::string_view name, std::uint32_t hash) {
  const std::size_t mask = slots_.size() - 1;
  std::size_t at = hash & mask;
  for (;; at = (at + 1) & mask) {
    const Slot& slot = slots_[at];
    if (slot.id == kEmpty) break;
    if (slot.hash == hash && name_of(slot.id) == name) return {slot.id, false};
  }
  const EventId id = static_cast<EventId>(size());
  // The slot is taken last, so that a failed allocation leaves the index as it was.
  names_.append(name.data(), name.size());
  try {
    ends_.push_back(names_.size());
  } catch (...) {
    names_.resize(names_.size() - name.size());
    throw;
  }
  slots_[at] = {hash, id};
  return {id, true};
}

EventId EventNameIndex::insert_all(const std::vector<Event>& events) {
  reserve(size() + events.size());
  std::size_t bytes = names_.size();
  for (const Event& event : events) bytes += event.name.size();
  if (bytes > names_.capacity()) {
    names_.reserve(bytes);
    advise_large_array(names_.data(), names_.capacity());
  }
  std::vector<std::uint32_t> hashes;
  reserve_large(hashes, events.size());
  hashes.resize(events.size());
  for (std::size_t k = 0; k < events.size(); ++k) hashes[k] = hash_of(events[k].name);
  // Far enough ahead to cover a miss to memory, near enough to stay in cache.
  constexpr std::size_t kAhead = 16;
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t k = 0; k < events.size(); ++k) {
    if (k + kAhead < events.size()) __builtin_prefetch(&slots_[hashes[k + kAhead] & mask]);
    if (!insert_hashed(events[k].name, hashes[k]).second) return static_cast<EventId>(k);
  }
  return kEmpty;
}

void EventNameIndex::reserve(std::size_t count) {
  std::size_t capacity = slots_.empty() ? 16 : slots_.size();
  while (capacity < 2 * count) capacity *= 2;
  if (capacity > slots_.size()) grow_to(capacity);
  reserve_large(ends_, count);
}

void EventNameIndex::grow_to(std::size_t capacity) {
  std::vector<Slot> old;
  reserve_large(old, capacity);
  old.assign(capacity, Slot{0, kEmpty});
  old.swap(slots_);
  const std::size_t mask = capacity - 1;
  for (const Slot& slot : old) {
    if (slot.id == kEmpty) continue;
    std::size_t at = slot.hash & mask;
    while (slots_[at].id != kEmpty) at = (at + 1) & mask;
    slots_[at] = slot;
  }
}

Alphabet::Alphabet(std::vector<Event> events) {
  const EventId duplicate = index_.insert_all(events);
  if (duplicate != kNoEvent)
    throw ModelError("event '" + events[duplicate].name + "' occurs twice in the alphabet");
  events_ = std::move(events);
}

Alphabet::Alphabet(const Alphabet& other) : index_(other.index_) {
  reserve_large(events_, other.events_.size());
  events_.assign(other.events_.begin(), other.events_.end());
}

Alphabet& Alphabet::operator=(const Alphabet& other) {
  if (this != &other) *this = Alphabet(other);
  return *this;
}

EventId Alphabet::add(Event event) {
  const auto [id, inserted] = index_.insert(event.name);
  if (inserted) events_.push_back(std::move(event));
  return id;
}

}  // namespace des
