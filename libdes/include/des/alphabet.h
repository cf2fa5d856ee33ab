#pragma once
// Events and alphabets: dense event ids with one name table per alphabet.

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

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

/// An ordered set of events; ids are positions.
class Alphabet {
 public:
  /// Adds `event`, or returns the id of the event of that name (attributes untouched).
  EventId add(Event event);
  EventId add(const std::string& name) { return add(Event{name}); }
  /// Room for `count` events, so that adding that many neither rehashes nor reallocates.
  void reserve(std::size_t count) {
    events_.reserve(count);
    index_.reserve(count);
  }
  /// The id of `name`, or -1 cast to EventId when absent.
  EventId find(const std::string& name) const;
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
  std::unordered_map<std::string, EventId> index_;
};

}  // namespace des
