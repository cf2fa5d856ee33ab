// Subset construction with optional epsilon (silent) events, built breadth-first over the
// reachable subsets only (Rabin & Scott 1959). Subsets live in one flat pool and are found
// again through the id index (des/support/id_index.h), so the loop never allocates per subset.
#include "des/operations/determinize.h"

#include <algorithm>
#include <string>
#include <utility>

#include "des/support/error.h"
#include "des/support/hash_mix.h"
#include "des/support/id_index.h"

namespace des {

namespace {

std::uint64_t hash_subset(const StateId* first, const StateId* last) {
  std::uint64_t h = detail::kHashSeed;
  for (const StateId* p = first; p != last; ++p) h = detail::mix64(h + *p);
  return h;
}

/// The reachable subsets found so far: members in a flat pool, found again through the
/// id index.
class SubsetStore {
 public:
  std::size_t size() const { return starts_.size() - 1; }
  const StateId* begin(std::size_t id) const { return pool_.data() + starts_[id]; }
  const StateId* end(std::size_t id) const { return pool_.data() + starts_[id + 1]; }

  /// The id of the sorted subset [first, last), and whether it was new.
  std::pair<std::size_t, bool> insert(const StateId* first, const StateId* last) {
    const auto length = static_cast<std::size_t>(last - first);
    const auto [id, fresh] = index_.insert(
        hash_subset(first, last), static_cast<detail::IdIndex::Id>(size()), [&](std::uint32_t k) {
          return static_cast<std::size_t>(end(k) - begin(k)) == length &&
                 std::equal(first, last, begin(k));
        });
    if (fresh) {
      pool_.insert(pool_.end(), first, last);
      starts_.push_back(pool_.size());
    }
    return {id, fresh};
  }

 private:
  std::vector<StateId> pool_;
  std::vector<std::uint64_t> starts_{0};
  detail::IdIndex index_;
};

/// Transitions split once into visible ones (renumbered events) and silent successors,
/// so that the subset loop reads two compact CSR arrays.
struct SplitTransitions {
  std::vector<std::uint64_t> visible_offsets, silent_offsets;
  std::vector<Transition> visible;
  std::vector<StateId> silent;
};

SplitTransitions split_transitions(const Automaton& a, const std::vector<EventId>& renumber) {
  SplitTransitions split;
  const StateId n = a.num_states();
  split.visible_offsets.reserve(static_cast<std::size_t>(n) + 1);
  split.silent_offsets.reserve(static_cast<std::size_t>(n) + 1);
  split.visible_offsets.push_back(0);
  split.silent_offsets.push_back(0);
  for (StateId s = 0; s < n; ++s) {
    for (const Transition& t : a.transitions_from(s)) {
      if (renumber[t.event] == Alphabet::kNoEvent)
        split.silent.push_back(t.target);
      else
        split.visible.push_back({renumber[t.event], t.target});
    }
    split.visible_offsets.push_back(split.visible.size());
    split.silent_offsets.push_back(split.silent.size());
  }
  return split;
}

std::string subset_name(const Automaton& a, const StateId* first, const StateId* last) {
  std::string name = "{";
  for (const StateId* p = first; p != last; ++p) {
    if (p != first) name += ',';
    name += a.state_names()[*p];
  }
  name += '}';
  return name;
}

}  // namespace

Automaton subset_construction(const Automaton& a, const std::vector<std::uint8_t>& silent,
                              std::size_t max_states, SubsetMembers* members) {
  if (silent.size() != a.alphabet().size())
    throw ModelError("subset construction: silent-event mask does not match the alphabet of '" +
                     a.name() + "'");
  Alphabet alphabet;
  std::vector<EventId> renumber(a.alphabet().size(), Alphabet::kNoEvent);
  bool any_silent = false;
  for (EventId e = 0; e < a.alphabet().size(); ++e) {
    if (silent[e])
      any_silent = true;
    else
      renumber[e] = alphabet.add(a.alphabet()[e]);
  }
  const SplitTransitions split = split_transitions(a, renumber);

  std::vector<std::uint8_t> member(a.num_states(), 0);
  std::vector<StateId> scratch;
  // Turns scratch into its silent closure as a sorted set of states.
  auto close_and_sort = [&]() {
    if (any_silent) {
      for (StateId s : scratch) member[s] = 1;
      for (std::size_t i = 0; i < scratch.size(); ++i) {
        const StateId s = scratch[i];
        for (auto j = split.silent_offsets[s]; j < split.silent_offsets[s + 1]; ++j)
          if (const StateId t = split.silent[j]; !member[t]) member[t] = 1, scratch.push_back(t);
      }
      for (StateId s : scratch) member[s] = 0;
    }
    std::sort(scratch.begin(), scratch.end());
    scratch.erase(std::unique(scratch.begin(), scratch.end()), scratch.end());
  };

  SubsetStore store;
  std::vector<std::uint8_t> marked;
  auto add_subset = [&]() -> StateId {
    auto [id, fresh] = store.insert(scratch.data(), scratch.data() + scratch.size());
    if (fresh) {
      if ((max_states != 0 && store.size() > max_states) || store.size() >= kNoState)
        throw ResourceLimit("subset construction of '" + a.name() + "' exceeds " +
                            std::to_string(max_states != 0 ? max_states : kNoState - 1) +
                            " states");
      bool any_marked = false;
      for (StateId s : scratch) any_marked = any_marked || a.is_marked(s);
      marked.push_back(any_marked ? 1 : 0);
    }
    return static_cast<StateId>(id);
  };

  std::vector<StateId> initial;
  if (!a.initial_states().empty()) {
    scratch.assign(a.initial_states().begin(), a.initial_states().end());
    close_and_sort();
    initial.push_back(add_subset());
  }

  std::vector<std::uint64_t> offsets{0};
  std::vector<Transition> transitions;
  std::vector<Transition> moves;
  // Subset ids are handed out in discovery order, so this loop is the breadth-first search.
  for (std::size_t id = 0; id < store.size(); ++id) {
    moves.clear();
    for (const StateId* p = store.begin(id); p != store.end(id); ++p)
      for (auto j = split.visible_offsets[*p]; j < split.visible_offsets[*p + 1]; ++j)
        moves.push_back(split.visible[j]);
    std::sort(moves.begin(), moves.end(), [](const Transition& x, const Transition& y) {
      return x.event != y.event ? x.event < y.event : x.target < y.target;
    });
    moves.erase(std::unique(moves.begin(), moves.end()), moves.end());
    for (std::size_t i = 0; i < moves.size();) {
      const EventId event = moves[i].event;
      scratch.clear();
      for (; i < moves.size() && moves[i].event == event; ++i) scratch.push_back(moves[i].target);
      close_and_sort();
      transitions.push_back({event, add_subset()});
    }
    offsets.push_back(transitions.size());
  }

  const auto count = static_cast<StateId>(store.size());
  if (members) {
    members->offsets.assign(1, 0);
    members->states.clear();
    for (std::size_t id = 0; id < count; ++id) {
      members->states.insert(members->states.end(), store.begin(id), store.end(id));
      members->offsets.push_back(members->states.size());
    }
  }
  std::vector<std::string> names;
  if (a.has_state_names() && count <= kMaxNamedSubsets) {
    names.reserve(count);
    for (std::size_t id = 0; id < count; ++id)
      names.push_back(subset_name(a, store.begin(id), store.end(id)));
  }
  return Automaton(a.name(), std::move(alphabet), count, std::move(offsets),
                   std::move(transitions), std::move(initial), std::move(marked),
                   std::move(names));
}

Automaton determinize(const Automaton& a, std::size_t max_states) {
  return subset_construction(a, std::vector<std::uint8_t>(a.alphabet().size(), 0), max_states);
}

}  // namespace des
