// The out-of-line parts of the id index (see des/support/id_index.h): copying and growing, both
// into storage advised for huge pages, since the index of a large alphabet spans many.
// O(size) each.

#include "des/support/id_index.h"

#include "des/support/large_array.h"

namespace des::detail {

IdIndex::IdIndex(const IdIndex& other) : size_(other.size_) {
  reserve_large(slots_, other.slots_.size());
  slots_.assign(other.slots_.begin(), other.slots_.end());
}

void IdIndex::grow_to(std::size_t capacity) {
  std::vector<Slot> old = large_vector(capacity, Slot{0, kAbsent});
  old.swap(slots_);
  const std::size_t mask = capacity - 1;
  for (const Slot& slot : old) {
    if (slot.id == kAbsent) continue;
    std::size_t at = slot.tag & mask;
    while (slots_[at].id != kAbsent) at = (at + 1) & mask;
    slots_[at] = slot;
  }
}

}  // namespace des::detail
