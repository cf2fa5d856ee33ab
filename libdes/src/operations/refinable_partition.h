#pragma once
// A refinable partition of {0, ..., n-1} (Valmari & Lehtinen, STACS 2008, section 3):
// sets are contiguous slices of one array, marking is O(1) and splitting costs the size
// of the smaller part, so that each element changes set O(log n) times. Shared by the
// minimisation of DFAs and the bisimulation refinement.

#include <cstdint>
#include <vector>

namespace des::detail {

/// A partition of {0, ..., size-1} into sets that can only be split. Every set is a
/// contiguous slice of `elements_`; marking moves an element to the front part of its
/// slice, and split() detaches the marked or the unmarked part, whichever is smaller, so
/// that each element changes set O(log size) times.
class RefinablePartition {
 public:
  /// The initial sets are the nonempty classes of `key` (values below num_keys), numbered
  /// in increasing key order.
  RefinablePartition(const std::vector<std::uint32_t>& key, std::uint32_t num_keys)
      : elements_(key.size()), slots_(key.size()) {
    std::vector<std::uint32_t> start(static_cast<std::size_t>(num_keys) + 1, 0);
    for (std::uint32_t k : key) ++start[k + 1];
    for (std::uint32_t k = 0; k < num_keys; ++k) start[k + 1] += start[k];
    std::vector<std::uint32_t> set_of_key(num_keys, 0);
    for (std::uint32_t k = 0; k < num_keys; ++k) {
      if (start[k] == start[k + 1]) continue;
      set_of_key[k] = num_sets();
      sets_.push_back({start[k], start[k], start[k + 1]});
    }
    for (std::uint32_t e = 0; e < key.size(); ++e) {
      const std::uint32_t at = start[key[e]]++;
      elements_[at] = e;
      slots_[e] = {set_of_key[key[e]], at};
    }
  }

  std::uint32_t num_sets() const { return static_cast<std::uint32_t>(sets_.size()); }
  std::uint32_t set_of(std::uint32_t e) const { return slots_[e].set; }
  std::uint32_t first(std::uint32_t set) const { return sets_[set].first; }
  std::uint32_t past(std::uint32_t set) const { return sets_[set].past; }
  std::uint32_t element(std::uint32_t at) const { return elements_[at]; }

  void mark(std::uint32_t e) {
    Slot& slot = slots_[e];
    Range& range = sets_[slot.set];
    const std::uint32_t boundary = range.mid;
    if (slot.location < boundary) return;
    if (slot.location != boundary) {
      const std::uint32_t other = elements_[boundary];
      elements_[slot.location] = other;
      slots_[other].location = slot.location;
      elements_[boundary] = e;
      slot.location = boundary;
    }
    if (boundary == range.first) touched_.push_back(slot.set);
    range.mid = boundary + 1;
  }

  /// Splits every set with marked elements into its marked and unmarked parts (a fully
  /// marked set stays whole); new sets get the next ids, and each split is reported as
  /// on_split(set, fresh, fresh_is_marked), `set` keeping the other part. Clears all marks.
  template <class OnSplit>
  void split(OnSplit&& on_split) {
    for (std::uint32_t set : touched_) {
      Range range = sets_[set];
      if (range.mid == range.past) {
        sets_[set].mid = range.first;
        continue;
      }
      const std::uint32_t fresh = num_sets();
      const bool fresh_is_marked = range.mid - range.first <= range.past - range.mid;
      Range part;
      if (fresh_is_marked) {
        part = {range.first, range.first, range.mid};
        sets_[set] = {range.mid, range.mid, range.past};
      } else {
        part = {range.mid, range.mid, range.past};
        sets_[set] = {range.first, range.first, range.mid};
      }
      sets_.push_back(part);
      for (std::uint32_t at = part.first; at < part.past; ++at) slots_[elements_[at]].set = fresh;
      on_split(set, fresh, fresh_is_marked);
    }
    touched_.clear();
  }
  void split() {
    split([](std::uint32_t, std::uint32_t, bool) {});
  }

 private:
  /// Kept together so that marking an element touches one cache line for it and one for
  /// its set: on large automata these accesses are random and dominate the running time.
  struct Slot {
    std::uint32_t set, location;
  };
  struct Range {
    std::uint32_t first, mid, past;  // marked elements occupy [first, mid)
  };
  std::vector<std::uint32_t> elements_;
  std::vector<Slot> slots_;
  std::vector<Range> sets_;
  std::vector<std::uint32_t> touched_;
};

}  // namespace des::detail
