#include "product_explorer.h"

#include <algorithm>

#include "des/error.h"
#include "des/trim.h"

namespace des::detail {

namespace {

unsigned bits_for(StateId num_states) {
  unsigned bits = 1;
  while (bits < 32 && (std::uint64_t{1} << bits) < num_states) ++bits;
  return bits;
}

/// The transitions of `state` labelled `event`, found by binary search in the row.
TransitionRange event_range(const Automaton& a, StateId state, EventId event) {
  auto row = a.transitions_from(state);
  auto first = std::lower_bound(row.first, row.last, event,
                                [](const Transition& t, EventId e) { return t.event < e; });
  auto last = first;
  while (last != row.last && last->event == event) ++last;
  return {first, last};
}

/// Calls visit(choice) for every combination picking one transition from each range,
/// an odometer so that nondeterministic components cost only where they branch.
template <typename Visit>
void for_each_choice(const TransitionRange* ranges, std::size_t count,
                     std::vector<const Transition*>& choice, Visit&& visit) {
  choice.resize(count);
  for (std::size_t i = 0; i < count; ++i) choice[i] = ranges[i].first;
  while (true) {
    visit(choice);
    std::size_t i = 0;
    while (i < count && ++choice[i] == ranges[i].last) choice[i] = ranges[i].first, ++i;
    if (i == count) return;
  }
}

}  // namespace

ProductExplorer::ProductExplorer(std::vector<const Automaton*> components,
                                 std::size_t num_plants, Alphabet alphabet,
                                 ExplorerOptions options)
    : components_(std::move(components)),
      num_plants_(num_plants),
      alphabet_(std::move(alphabet)),
      options_(std::move(options)) {
  const std::size_t k = components_.size();
  shift_.resize(k);
  word_.resize(k);
  mask_.resize(k);
  unsigned used = 0;
  std::size_t word = 0;
  for (std::size_t c = 0; c < k; ++c) {
    const unsigned bits = bits_for(components_[c]->num_states());
    if (used + bits > 64) ++word, used = 0;
    word_[c] = static_cast<unsigned>(word);
    shift_[c] = used;
    mask_[c] = (bits == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1) << used;
    used += bits;
  }
  words_ = word + 1;

  const std::size_t num_events = alphabet_.size();
  local_event_.assign(k, std::vector<EventId>(num_events, Alphabet::kNoEvent));
  global_event_.resize(k);
  participants_.resize(num_events);
  for (std::size_t c = 0; c < k; ++c) {
    const Alphabet& local = components_[c]->alphabet();
    global_event_[c].resize(local.size());
    for (EventId le = 0; le < local.size(); ++le) {
      const EventId g = alphabet_.find(local[le].name);
      if (g == Alphabet::kNoEvent)
        throw ModelError("event '" + local[le].name + "' of '" + components_[c]->name() +
                         "' is missing from the product alphabet");
      global_event_[c][le] = g;
      local_event_[c][g] = le;
      participants_[g].push_back(static_cast<std::uint32_t>(c));
    }
  }
  uncontrollable_.resize(num_events);
  for (EventId g = 0; g < num_events; ++g) {
    uncontrollable_[g] = alphabet_[g].controllable() ? 0 : 1;
    const bool plant_has = !participants_[g].empty() && participants_[g].front() < num_plants_;
    if (uncontrollable_[g] && !plant_has && !participants_[g].empty())
      spec_private_uncontrollable_.push_back(g);
  }
  local_.resize(k);
  current_key_.resize(words_);
  target_key_.resize(words_);
  table_.assign(1024, kNoState);
  table_mask_ = table_.size() - 1;
}

void ProductExplorer::set_local(std::uint64_t* key, std::size_t c, StateId local) const {
  key[word_[c]] = (key[word_[c]] & ~mask_[c]) | (std::uint64_t{local} << shift_[c]);
}

StateId ProductExplorer::local_state(StateId state, std::size_t c) const {
  return static_cast<StateId>((keys_[state * words_ + word_[c]] & mask_[c]) >> shift_[c]);
}

std::uint64_t ProductExplorer::hash(const std::uint64_t* key) const {
  std::uint64_t h = 0x9e3779b97f4a7c15ull;
  for (std::size_t w = 0; w < words_; ++w) {
    std::uint64_t x = key[w] + h;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    h = x ^ (x >> 31);
  }
  return h;
}

void ProductExplorer::grow_table() {
  table_.assign(table_.size() * 2, kNoState);
  table_mask_ = table_.size() - 1;
  for (StateId id = 0; id < num_states_; ++id) {
    std::uint64_t slot = hash(&keys_[std::size_t{id} * words_]) & table_mask_;
    while (table_[slot] != kNoState) slot = (slot + 1) & table_mask_;
    table_[slot] = id;
  }
}

bool ProductExplorer::forbidden(const std::uint64_t* key) const {
  for (const StatePattern& pattern : options_.forbidden) {
    bool all = true;
    for (const auto& [c, local] : pattern)
      if (((key[word_[c]] & mask_[c]) >> shift_[c]) != local) {
        all = false;
        break;
      }
    if (all) return true;
  }
  return false;
}

StateId ProductExplorer::intern(const std::uint64_t* key, StateId parent, EventId event) {
  std::uint64_t slot = hash(key) & table_mask_;
  while (true) {
    const StateId id = table_[slot];
    if (id == kNoState) break;
    if (std::equal(key, key + words_, &keys_[std::size_t{id} * words_])) return id;
    slot = (slot + 1) & table_mask_;
  }
  if (options_.max_states != 0 && num_states_ >= options_.max_states)
    throw ResourceLimit("the product exceeds --max-states " +
                        std::to_string(options_.max_states));
  if (num_states_ == kNoState - 1) throw ResourceLimit("the product exceeds 2^32 states");
  const StateId id = num_states_++;
  table_[slot] = id;
  keys_.insert(keys_.end(), key, key + words_);
  bool all_marked = true;
  for (std::size_t c = 0; c < components_.size() && all_marked; ++c)
    all_marked = components_[c]->is_marked(
        static_cast<StateId>((key[word_[c]] & mask_[c]) >> shift_[c]));
  marked_.push_back(all_marked ? 1 : 0);
  const bool is_forbidden = !options_.forbidden.empty() && forbidden(key);
  bad_.push_back(is_forbidden ? 1 : 0);
  if (is_forbidden) {
    bad_list_.emplace_back(id, Alphabet::kNoEvent);
    if (options_.stop_at_first_bad) stopped_ = true;
  }
  if (options_.record_parents) {
    parent_.push_back(parent);
    parent_event_.push_back(event);
  }
  if (std::size_t{num_states_} * 2 > table_.size()) grow_table();
  return id;
}

void ProductExplorer::expand(StateId state) {
  const std::size_t k = components_.size();
  std::copy_n(&keys_[std::size_t{state} * words_], words_, current_key_.data());
  for (std::size_t c = 0; c < k; ++c) local_[c] = local_state(state, c);
  enabled_.clear();
  ranges_.clear();
  EventId blocked_uncontrollable = Alphabet::kNoEvent;

  // Pass 1: which events are enabled, and is the state bad? Each event is examined by
  // its first participant (plants come first), only where that one enables it.
  for (std::size_t c = 0; c < k && blocked_uncontrollable == Alphabet::kNoEvent; ++c) {
    const auto row = components_[c]->transitions_from(local_[c]);
    for (const Transition* it = row.first; it != row.last;) {
      const EventId local_event = it->event;
      const Transition* group_end = it;
      while (group_end != row.last && group_end->event == local_event) ++group_end;
      const EventId g = global_event_[c][local_event];
      const auto& parts = participants_[g];
      if (parts.front() == c) {
        const auto first_range = static_cast<std::uint32_t>(ranges_.size());
        ranges_.push_back({it, group_end});
        std::size_t blocker = k;
        for (std::size_t i = 1; i < parts.size(); ++i) {
          const std::size_t p = parts[i];
          const TransitionRange r = event_range(*components_[p], local_[p], local_event_[p][g]);
          if (r.empty()) {
            blocker = p;
            break;
          }
          ranges_.push_back(r);
        }
        if (blocker == k) {
          enabled_.push_back({g, first_range});
        } else {
          ranges_.resize(first_range);
          if (uncontrollable_[g] && c < num_plants_ && blocker >= num_plants_) {
            blocked_uncontrollable = g;
            break;
          }
        }
      }
      it = group_end;
    }
  }
  for (EventId g : spec_private_uncontrollable_) {
    if (blocked_uncontrollable != Alphabet::kNoEvent) break;
    for (std::uint32_t p : participants_[g])
      if (event_range(*components_[p], local_[p], local_event_[p][g]).empty()) {
        blocked_uncontrollable = g;
        break;
      }
  }
  if (blocked_uncontrollable != Alphabet::kNoEvent) {
    if (!bad_[state]) {
      bad_[state] = 1;
      bad_list_.emplace_back(state, blocked_uncontrollable);
    }
    if (options_.stop_at_first_bad) {
      stopped_ = true;
      return;
    }
    if (!options_.expand_bad_states) return;
  }

  // Pass 2: successors, in (event, target) order within this state's row.
  std::sort(enabled_.begin(), enabled_.end(),
            [](const EnabledEvent& a, const EnabledEvent& b) { return a.event < b.event; });
  std::vector<const Transition*> choice;
  for (const EnabledEvent& e : enabled_) {
    const auto& parts = participants_[e.event];
    const TransitionRange* ranges = &ranges_[e.first_range];
    const std::size_t event_row_start = transitions_.size();
    for_each_choice(ranges, parts.size(), choice, [&](const std::vector<const Transition*>& pick) {
      std::copy_n(current_key_.data(), words_, target_key_.data());
      for (std::size_t i = 0; i < parts.size(); ++i)
        set_local(target_key_.data(), parts[i], pick[i]->target);
      const StateId target = intern(target_key_.data(), state, e.event);
      transitions_.push_back({e.event, target});
    });
    if (transitions_.size() - event_row_start > 1) {
      auto first = transitions_.begin() + static_cast<std::ptrdiff_t>(event_row_start);
      std::sort(first, transitions_.end(),
                [](const Transition& a, const Transition& b) { return a.target < b.target; });
      transitions_.erase(std::unique(first, transitions_.end()), transitions_.end());
    }
  }
}

void ProductExplorer::run() {
  const std::size_t k = components_.size();
  offsets_.assign(1, 0);
  for (const Automaton* c : components_)
    if (c->initial_states().empty()) return;
  // Initial tuples: every combination of the components' initial states.
  std::vector<std::size_t> pick(k, 0);
  std::vector<std::uint64_t> key(words_, 0);
  while (true) {
    std::fill(key.begin(), key.end(), 0);
    for (std::size_t c = 0; c < k; ++c)
      set_local(key.data(), c, components_[c]->initial_states()[pick[c]]);
    const StateId before = num_states_;
    const StateId id = intern(key.data(), kNoState, Alphabet::kNoEvent);
    if (id == before) initial_.push_back(id);
    std::size_t c = 0;
    while (c < k && ++pick[c] == components_[c]->initial_states().size()) pick[c] = 0, ++c;
    if (c == k) break;
  }
  offsets_.reserve(num_states_ + 1);
  for (StateId s = 0; s < num_states_; ++s) {
    if (!stopped_ && (!bad_[s] || options_.expand_bad_states)) expand(s);
    offsets_.push_back(transitions_.size());
  }
  table_.clear();
  table_.shrink_to_fit();
}

std::vector<EventId> ProductExplorer::path_to(StateId state) const {
  std::vector<EventId> path;
  while (parent_[state] != kNoState) {
    path.push_back(parent_event_[state]);
    state = parent_[state];
  }
  std::reverse(path.begin(), path.end());
  return path;
}

std::string ProductExplorer::tuple_name(StateId state) const {
  std::string name = "(";
  for (std::size_t c = 0; c < components_.size(); ++c) {
    if (c) name += ',';
    name += components_[c]->state_label(local_state(state, c));
  }
  return name + ')';
}

Automaton ProductExplorer::take_automaton(std::string name,
                                          const std::vector<std::uint8_t>* keep,
                                          StateNaming naming) {
  constexpr std::size_t kNamingLimit = 100000;
  std::vector<std::uint8_t> all;
  if (!keep) all.assign(num_states_, 1), keep = &all;
  std::vector<std::string> names;
  const auto kept = static_cast<std::size_t>(std::count(keep->begin(), keep->end(), 1));
  if (naming == StateNaming::always || (naming == StateNaming::automatic && kept <= kNamingLimit)) {
    names.reserve(kept);
    for (StateId s = 0; s < num_states_; ++s)
      if ((*keep)[s]) names.push_back(tuple_name(s));
  }
  Automaton full(std::move(name), alphabet_, num_states_, std::move(offsets_),
                 std::move(transitions_), initial_, std::move(marked_));
  Automaton result = (keep == &all) ? std::move(full) : restrict_to(full, *keep);
  result.set_state_names(std::move(names));
  return result;
}

}  // namespace des::detail
