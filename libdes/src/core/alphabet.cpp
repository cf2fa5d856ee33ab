// Alphabets and their name index: the id index over names kept in one contiguous
// buffer. O(1) expected per add and find; a batch of n names is O(n) with its probes
// prefetched.

#include "des/core/alphabet.h"

#include <functional>

#include "des/support/error.h"
#include "des/support/large_array.h"

namespace des {

namespace {

std::uint64_t hash_of(std::string_view name) { return std::hash<std::string_view>{}(name); }

}  // namespace

EventNameIndex::EventNameIndex(const EventNameIndex& other) : index_(other.index_) {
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
  return index_.find(hash_of(name), [&](EventId id) { return name_of(id) == name; });
}

std::pair<EventId, bool> EventNameIndex::insert(std::string_view name) {
  return insert_hashed(name, hash_of(name));
}

std::pair<EventId, bool> EventNameIndex::insert_hashed(std::string_view name, std::uint64_t hash) {
  index_.make_room(1);
  const detail::IdIndex::Position at =
      index_.locate(hash, [&](EventId id) { return name_of(id) == name; });
  if (at.id != detail::IdIndex::kAbsent) return {at.id, false};
  const auto id = static_cast<EventId>(size());
  // The name is placed in the index last, so that a failed allocation leaves the index
  // as it was.
  names_.append(name.data(), name.size());
  try {
    ends_.push_back(names_.size());
  } catch (...) {
    names_.resize(names_.size() - name.size());
    throw;
  }
  index_.place(at, hash, id);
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
  std::vector<std::uint64_t> hashes;
  reserve_large(hashes, events.size());
  hashes.resize(events.size());
  for (std::size_t k = 0; k < events.size(); ++k) hashes[k] = hash_of(events[k].name);
  // Far enough ahead to cover a miss to memory, near enough to stay in cache.
  constexpr std::size_t kAhead = 16;
  for (std::size_t k = 0; k < events.size(); ++k) {
    if (k + kAhead < events.size()) index_.prefetch(hashes[k + kAhead]);
    if (!insert_hashed(events[k].name, hashes[k]).second) return static_cast<EventId>(k);
  }
  return detail::IdIndex::kAbsent;
}

void EventNameIndex::reserve(std::size_t count) {
  index_.reserve(count);
  reserve_large(ends_, count);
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
