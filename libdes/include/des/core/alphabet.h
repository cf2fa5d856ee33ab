#pragma once
// Events and alphabets: dense event ids with one name table per alphabet. Names are
// looked up through the id index (des/support/id_index.h) over one contiguous copy of the
// names, so an alphabet of n events costs O(n) bytes in a few blocks, not n nodes, and
// copying it is a handful of block copies. O(1) expected per add and find.

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "des/support/id_index.h"

namespace des {

using EventId = std::uint32_t;
using StateId = std::uint32_t;
inline constexpr StateId kNoState = static_cast<StateId>(-1);

/// Whether a file said anything about an event's controllability. Synthesis treats
/// `unspecified` as uncontrollable; merging alphabets keeps declarations apart so that
/// a plant's `controllable` is not contradicted by a spec that is silent.
enum class Control : std::uint8_t { unspecified, controllable, uncontrollable };

struct Event {
  std::string name;
  Control control = Control::unspecified;
  bool observable = true;

  bool controllable() const { return control == Control::controllable; }
};

/// Name -> dense id (ids are given in insertion order, 0, 1, ...), through the id index
/// of des/support/id_index.h. The names live in one buffer, in id order, apart from any Event,
/// so the index answers for the names as they were added.
class EventNameIndex {
 public:
  EventNameIndex() = default;
  /// Copies into storage advised for huge pages: a plant and its specification share
  /// 10^6 event names.
  EventNameIndex(const EventNameIndex& other);
  EventNameIndex& operator=(const EventNameIndex& other);
  EventNameIndex(EventNameIndex&&) noexcept = default;
  EventNameIndex& operator=(EventNameIndex&&) noexcept = default;

  /// The id of `name`, or -1 cast to EventId when absent.
  EventId find(std::string_view name) const;
  /// Gives `name` the next id, unless present; returns its id and whether it is new.
  std::pair<EventId, bool> insert(std::string_view name);
  /// Inserts the names of `events` in order; returns the position in `events` of the
  /// first name already present, or -1 cast to EventId. Hashes them all first and probes
  /// with the slots of later names prefetched, so that a large batch waits for memory
  /// a few times over rather than once per name.
  EventId insert_all(const std::vector<Event>& events);
  /// Room for `count` names without growing the table.
  void reserve(std::size_t count);
  std::size_t size() const { return ends_.size(); }

 private:
  std::string_view name_of(EventId id) const {
    const std::size_t begin = id == 0 ? 0 : ends_[id - 1];
    return std::string_view(names_).substr(begin, ends_[id] - begin);
  }
  std::pair<EventId, bool> insert_hashed(std::string_view name, std::uint64_t hash);

  detail::IdIndex index_;
  std::string names_;                // every name, in id order, back to back
  std::vector<std::uint64_t> ends_;  // ends_[id] = end of name id in names_
};

/// An ordered set of events; ids are positions.
class Alphabet {
 public:
  Alphabet() = default;
  /// The events in order, ids 0, 1, ...: the same alphabet as adding them one by one,
  /// built faster for large alphabets. Throws ModelError naming the first name that
  /// occurs twice.
  explicit Alphabet(std::vector<Event> events);
  /// Copies into storage advised for huge pages.
  Alphabet(const Alphabet& other);
  Alphabet& operator=(const Alphabet& other);
  Alphabet(Alphabet&&) noexcept = default;
  Alphabet& operator=(Alphabet&&) noexcept = default;

  /// Adds `event`, or returns the id of the event of that name (attributes untouched).
  EventId add(Event event);
  EventId add(const std::string& name) { return add(Event{name}); }
  /// Room for `count` events, so that adding that many neither rehashes nor reallocates.
  void reserve(std::size_t count) {
    events_.reserve(count);
    index_.reserve(count);
  }
  /// The id of `name`, or -1 cast to EventId when absent.
  EventId find(const std::string& name) const { return index_.find(name); }
  bool contains(const std::string& name) const { return find(name) != kNoEvent; }

  std::size_t size() const { return events_.size(); }
  bool empty() const { return events_.empty(); }
  const Event& operator[](EventId id) const { return events_[id]; }
  Event& operator[](EventId id) { return events_[id]; }
  auto begin() const { return events_.begin(); }
  auto end() const { return events_.end(); }

  static constexpr EventId kNoEvent = static_cast<EventId>(-1);

 private:
  std::vector<Event> events_;
  EventNameIndex index_;
};

}  // namespace des
