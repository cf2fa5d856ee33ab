#include "des/alphabet.h"

namespace des {

EventId Alphabet::add(Event event) {
  auto [it, inserted] = index_.emplace(event.name, static_cast<EventId>(events_.size()));
  if (inserted) events_.push_back(std::move(event));
  return it->second;
}

EventId Alphabet::find(const std::string& name) const {
  auto it = index_.find(name);
  return it == index_.end() ? kNoEvent : it->second;
}

}  // namespace des
