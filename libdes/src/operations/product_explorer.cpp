// Breadth-first exploration of plant x spec tuples (see product_explorer.h):
// O(m * p * log d) plus, with event bitsets, O(n * k * E / 64).

#include "operations/product_explorer.h"

#include <algorithm>
#include <map>
#include <new>

#include "des/support/error.h"
#include "des/support/interrupt.h"

namespace des::detail {

namespace {

// The stop flag (des/support/interrupt.h) is read when the state count passes a multiple of
// 65536, so that the check adds one mask and branch per new state.
constexpr StateId kStopCheckMask = 0xFFFF;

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

void set_bit(std::uint64_t* bits, EventId g) { bits[g / 64] |= std::uint64_t{1} << (g % 64); }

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
  index_patterns();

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
  event_words_ = std::max<std::size_t>(1, (num_events + 63) / 64);
  uncontrollable_.assign(event_words_, 0);
  participating_.assign(event_words_, 0);
  for (EventId g = 0; g < num_events; ++g) {
    if (!alphabet_[g].controllable()) set_bit(uncontrollable_.data(), g);
    if (!participants_[g].empty()) set_bit(participating_.data(), g);
  }
  for (std::size_t c = 0; c < num_plants_ && c < k; ++c)
    for (EventId le = 0; le < global_event_[c].size(); ++le) {
      const EventId g = global_event_[c][le];
      const auto& parts = participants_[g];
      if (!alphabet_[g].controllable() && parts.front() == c && parts.back() >= num_plants_)
        blame_order_.push_back(g);
    }
  for (EventId g = 0; g < num_events; ++g)
    if (!alphabet_[g].controllable() && !participants_[g].empty() &&
        participants_[g].front() >= num_plants_)
      blame_order_.push_back(g);
  participant_begin_.assign(1, 0);
  for (EventId g = 0; g < num_events; ++g) {
    for (std::uint32_t c : participants_[g])
      participant_.push_back({c, local_event_[c][g], word_[c], shift_[c], mask_[c]});
    participant_begin_.push_back(static_cast<std::uint32_t>(participant_.size()));
  }
  constexpr std::size_t kMaxTable = std::size_t{1} << 16;
  next_.resize(k);
  for (std::size_t c = 0; c < k; ++c) {
    const Automaton& a = *components_[c];
    const std::size_t events = a.alphabet().size();
    if (!a.is_deterministic() || std::size_t{a.num_states()} * events > kMaxTable) continue;
    next_[c].assign(std::size_t{a.num_states()} * events, kNoState);
    for (StateId q = 0; q < a.num_states(); ++q)
      for (const Transition& t : a.transitions_from(q)) next_[c][q * events + t.event] = t.target;
  }
  tabled_.assign(num_events, 0);
  for (EventId g = 0; g < num_events; ++g)
    tabled_[g] = std::all_of(participants_[g].begin(), participants_[g].end(),
                             [&](std::uint32_t c) { return !next_[c].empty(); });
  dense_ = options_.event_sets == EventSets::bitsets ||
           (options_.event_sets == EventSets::automatic && num_events <= kBitsetEvents);
  if (dense_)
    build_bitsets();
  else
    build_drivers();
  ranges_.resize(k);
  choice_.resize(k);
  expansions_.resize(kAhead);
  plant_allows_.resize(event_words_);
  spec_allows_.resize(event_words_);
  local_.resize(k);
  current_key_.resize(words_);
  exact_tags_ = words_ == 1 && used <= 32;
  table_ = ZeroedArray<std::uint64_t>(1024);
  table_mask_ = table_.size() - 1;
  constexpr std::uint64_t kMaxTupleSpace = std::uint64_t{1} << 32;
  radix_.resize(k);
  tuple_space_ = 1;
  for (std::size_t c = 0; c < k && tuple_space_ != 0; ++c) {
    radix_[c] = tuple_space_;
    const StateId n = std::max<StateId>(components_[c]->num_states(), 1);
    tuple_space_ = tuple_space_ > kMaxTupleSpace / n ? 0 : tuple_space_ * n;
  }
}

void ProductExplorer::build_bitsets() {
  const std::size_t k = components_.size();
  allows_.resize(k);
  for (std::size_t c = 0; c < k; ++c) {
    const Automaton& a = *components_[c];
    std::vector<std::uint64_t> outside(event_words_, ~std::uint64_t{0});
    for (EventId g : global_event_[c]) outside[g / 64] &= ~(std::uint64_t{1} << (g % 64));
    std::vector<std::uint64_t>& allows = allows_[c];
    allows.resize(std::size_t{a.num_states()} * event_words_);
    for (StateId q = 0; q < a.num_states(); ++q) {
      std::uint64_t* bits = &allows[std::size_t{q} * event_words_];
      std::copy(outside.begin(), outside.end(), bits);
      for (const Transition& t : a.transitions_from(q)) set_bit(bits, global_event_[c][t.event]);
    }
  }
}

// An event's driver is the participant with the smallest share of states that have it,
// count_c(g) / n_c, compared as cross products: it is the one whose rows offer g least
// often, so the walks meet few events that another participant then rules out. An
// uncontrollable event that a plant shares is driven by a plant, as a blocked one is
// found only while the plant offers it.
void ProductExplorer::build_drivers() {
  const std::size_t k = components_.size(), num_events = alphabet_.size();
  std::vector<std::vector<std::uint32_t>> offering(k);  // states of c with g, per local g
  for (std::size_t c = 0; c < k; ++c) {
    const Automaton& a = *components_[c];
    offering[c].assign(a.alphabet().size(), 0);
    for (StateId q = 0; q < a.num_states(); ++q) {
      EventId previous = Alphabet::kNoEvent;
      for (const Transition& t : a.transitions_from(q))
        if (t.event != previous) ++offering[c][t.event], previous = t.event;
    }
  }
  constexpr std::uint32_t kNoDriver = ~std::uint32_t{0};
  std::vector<std::uint32_t> driver(num_events, kNoDriver);
  for (EventId g = 0; g < num_events; ++g) {
    const auto& parts = participants_[g];
    const bool plant_led = !alphabet_[g].controllable() && !parts.empty() &&
                           parts.front() < num_plants_;
    std::uint64_t best_count = 0, best_states = 1;
    for (std::uint32_t c : parts) {
      if (plant_led && c >= num_plants_) break;
      const std::uint64_t count = offering[c][local_event_[c][g]];
      const std::uint64_t states = std::max<StateId>(components_[c]->num_states(), 1);
      if (driver[g] == kNoDriver || count * best_states < best_count * states)
        driver[g] = c, best_count = count, best_states = states;
    }
    if (!parts.empty() && parts.front() >= num_plants_ && !alphabet_[g].controllable())
      spec_private_uncontrollable_.push_back(g);
  }
  driven_offsets_.resize(k);
  driven_.resize(k);
  for (std::size_t c = 0; c < k; ++c) {
    const Automaton& a = *components_[c];
    driven_offsets_[c].assign(1, 0);
    for (StateId q = 0; q < a.num_states(); ++q) {
      EventId previous = Alphabet::kNoEvent;
      for (const Transition& t : a.transitions_from(q)) {
        const EventId g = global_event_[c][t.event];
        if (t.event != previous && driver[g] == c) driven_[c].push_back(g);
        previous = t.event;
      }
      driven_offsets_[c].push_back(static_cast<std::uint32_t>(driven_[c].size()));
    }
  }
  blame_rank_.assign(num_events, ~std::uint32_t{0});
  for (std::size_t r = 0; r < blame_order_.size(); ++r)
    blame_rank_[blame_order_[r]] = static_cast<std::uint32_t>(r);
}

// Reinserting in the order of the old table writes the new one nearly front to back: a
// slot's home in the doubled table is its old home or that plus the old size.
void ProductExplorer::grow_table() {
  ZeroedArray<std::uint64_t> old(table_.size() * 2);
  std::swap(old, table_);
  table_mask_ = table_.size() - 1;
  std::uint64_t exact_key = 0;
  for (std::size_t i = 0; i < old.size(); ++i) {
    const std::uint64_t entry = old[i];
    if (entry == 0) continue;
    const auto id = static_cast<StateId>(entry - 1);
    exact_key = entry >> 32;
    const std::uint64_t* key = exact_tags_ ? &exact_key : &keys_[std::size_t{id} * words_];
    std::uint64_t slot = hash(key) & table_mask_;
    while (table_[slot] != 0) slot = (slot + 1) & table_mask_;
    table_[slot] = entry;
  }
}

void ProductExplorer::note_bad(StateId state, EventId event) {
  if (num_bad_++ == 0) first_bad_ = {state, event};
  if (options_.stop_at_first_bad) stopped_ = true;
}

void ProductExplorer::index_patterns() {
  std::map<std::vector<std::size_t>, std::size_t> group_of;
  for (ForbiddenStates pattern : options_.forbidden) {
    std::sort(pattern.begin(), pattern.end());
    pattern.erase(std::unique(pattern.begin(), pattern.end()), pattern.end());
    // A component named twice with two states matches no tuple.
    bool contradicts = false;
    for (std::size_t i = 1; i < pattern.size(); ++i) contradicts |= pattern[i].first == pattern[i - 1].first;
    if (contradicts) continue;
    std::vector<std::size_t> components;
    std::uint64_t hash = kHashSeed;
    for (const auto& [c, state] : pattern) {
      components.push_back(c);
      hash = mix64(hash + state);
    }
    const auto [at, added] = group_of.emplace(components, pattern_groups_.size());
    if (added) pattern_groups_.push_back({std::move(components), {}, {}});
    PatternGroup& group = pattern_groups_[at->second];
    group.by_hash[hash].push_back(static_cast<std::uint32_t>(group.locals.size() / std::max<std::size_t>(1, pattern.size())));
    for (const auto& entry : pattern) group.locals.push_back(entry.second);
  }
}

bool ProductExplorer::forbidden(const std::uint64_t* key) const {
  for (const PatternGroup& group : pattern_groups_) {
    const std::size_t n = group.components.size();
    if (n == 0) return true;  // the empty pattern matches every tuple
    std::uint64_t hash = kHashSeed;
    for (std::size_t c : group.components) hash = mix64(hash + local(key, c));
    const auto found = group.by_hash.find(hash);
    if (found == group.by_hash.end()) continue;
    for (const std::uint32_t p : found->second) {
      bool all = true;
      for (std::size_t i = 0; i < n && all; ++i) all = local(key, group.components[i]) == group.locals[p * n + i];
      if (all) return true;
    }
  }
  return false;
}

std::uint64_t ProductExplorer::tuple_index(const std::uint64_t* key) const {
  std::uint64_t index = 0;
  for (std::size_t c = 0; c < components_.size(); ++c)
    index += ((key[word_[c]] & mask_[c]) >> shift_[c]) * radix_[c];
  return index;
}

// The index costs 4 bytes per tuple. It is taken once it costs at most 32 bytes per
// state found, as much as the table would soon; and earlier, at 512 bytes per state,
// while it stays within 128 MiB, because probing and growing the table cost more per
// state than the index (docs/benchmarks.md, the explorer's index), and no more than a
// bounded amount of memory is at stake.
bool ProductExplorer::index_pays() const {
  constexpr std::uint64_t kEarlyIndexTuples = std::uint64_t{32} << 20;  // 128 MiB
  const std::uint64_t states = num_states_;
  return tuple_space_ != 0 &&
         (states * 8 >= tuple_space_ ||
          (tuple_space_ <= kEarlyIndexTuples && states * 128 >= tuple_space_));
}

// From here on every state, known or new, has a slot in index_.
void ProductExplorer::switch_to_index() {
  index_ = ZeroedArray<std::uint32_t>(tuple_space_);
  for (StateId id = 0; id < num_states_; ++id)
    index_[tuple_index(&keys_[std::size_t{id} * words_])] = id + 1;
  table_ = ZeroedArray<std::uint64_t>();
  indexed_ = true;
  // The tuple space now bounds what is left to explore. Reserving for all of it (the
  // transitions at the out-degree seen so far) spares the arrays the copies of growth;
  // it costs address space only, as pages are touched when states arrive.
  const std::size_t states = tuple_space_, expanded = std::max<std::size_t>(offsets_.size(), 1);
  try {
    reserve(keys_, states * words_, kKeys);
    reserve(offsets_, states + 1, kOffsets);
    reserve(marked_, states, kMarked);
    reserve(bad_, states, kBad);
    reserve(transitions_, transitions_.size() / expanded * states + states, kTransitions);
  } catch (const std::bad_alloc&) {
    // Not enough address space for the whole tuple space: growth does it step by step.
  }
}

StateId ProductExplorer::intern(const std::uint64_t* key, std::uint64_t h, std::uint64_t index,
                                StateId parent, EventId event) {
  std::uint64_t key_tag = 0, slot = 0;
  if (indexed_) {
    if (index_[index] != 0) return index_[index] - 1;
  } else {
    key_tag = tag(key, h);
    for (slot = h & table_mask_;; slot = (slot + 1) & table_mask_) {
      const std::uint64_t entry = table_[slot];
      if (entry == 0) break;
      if ((entry & kTagMask) != key_tag) continue;
      const auto id = static_cast<StateId>(entry - 1);
      if (exact_tags_) return id;
      const std::uint64_t* stored = &keys_[std::size_t{id} * words_];
      std::size_t w = 0;
      while (w < words_ && stored[w] == key[w]) ++w;
      if (w == words_) return id;
    }
  }
  if (options_.max_states != 0 && num_states_ >= options_.max_states)
    throw ResourceLimit("the product exceeds --max-states " +
                        std::to_string(options_.max_states));
  if (num_states_ == kNoState - 1) throw ResourceLimit("the product exceeds 2^32 states");
  if ((num_states_ & kStopCheckMask) == kStopCheckMask) throw_if_stop_requested();
  const StateId id = num_states_++;
  if (indexed_)
    index_[index] = id + 1;
  else
    table_[slot] = key_tag | (std::uint64_t{id} + 1);
  make_room(keys_, words_, kKeys);
  keys_.insert(keys_.end(), key, key + words_);
  bool all_marked = true;
  for (std::size_t c = 0; c < components_.size() && all_marked; ++c)
    all_marked = components_[c]->is_marked(
        static_cast<StateId>((key[word_[c]] & mask_[c]) >> shift_[c]));
  make_room(marked_, 1, kMarked);
  marked_.push_back(all_marked ? 1 : 0);
  const bool is_forbidden = !options_.forbidden.empty() && forbidden(key);
  make_room(bad_, 1, kBad);
  bad_.push_back(is_forbidden ? 1 : 0);
  if (is_forbidden) note_bad(id, Alphabet::kNoEvent);
  if (options_.record_parents) {
    parent_.push_back(parent);
    parent_event_.push_back(event);
  }
  if (!indexed_ && index_pays())
    switch_to_index();
  // A load of at most 3/4 keeps probe sequences short; tags make long ones cheap.
  else if (!indexed_ && std::size_t{num_states_} * 4 > table_.size() * 3)
    grow_table();
  return id;
}

EventId ProductExplorer::bad_event(const std::uint64_t* plant_allows,
                                   const std::uint64_t* spec_allows) const {
  for (EventId g : blame_order_) {
    const std::uint64_t bit = std::uint64_t{1} << (g % 64);
    if ((plant_allows[g / 64] & bit) && !(spec_allows[g / 64] & bit)) return g;
  }
  return Alphabet::kNoEvent;
}

void ProductExplorer::prepare(StateId state, Expansion& expansion) {
  expansion.state = state;
  expansion.skip = bad_[state] != 0;
  expansion.bad_event = Alphabet::kNoEvent;
  expansion.successors.clear();
  expansion.keys.clear();
  if (expansion.skip) return;
  const std::size_t k = components_.size();
  std::copy_n(&keys_[std::size_t{state} * words_], words_, current_key_.data());
  current_index_ = 0;
  for (std::size_t c = 0; c < k; ++c) {
    local_[c] = static_cast<StateId>((current_key_[word_[c]] & mask_[c]) >> shift_[c]);
    current_index_ += local_[c] * radix_[c];
  }
  if (dense_)
    prepare_dense(expansion);
  else
    prepare_sparse(expansion);
}

void ProductExplorer::prepare_dense(Expansion& expansion) {
  const std::size_t k = components_.size(), words = event_words_;
  // Word by word, so that the ANDs run in registers rather than through memory.
  const std::size_t plants = std::min(num_plants_, k);
  for (std::size_t w = 0; w < words; ++w) {
    std::uint64_t plant = ~std::uint64_t{0}, spec = ~std::uint64_t{0};
    for (std::size_t c = 0; c < plants; ++c)
      plant &= allows_[c][std::size_t{local_[c]} * words + w];
    for (std::size_t c = plants; c < k; ++c)
      spec &= allows_[c][std::size_t{local_[c]} * words + w];
    plant_allows_[w] = plant;
    spec_allows_[w] = spec;
  }

  // An uncontrollable event the plant allows and the specification does not.
  for (std::size_t w = 0; w < words; ++w)
    if (plant_allows_[w] & ~spec_allows_[w] & uncontrollable_[w]) {
      expansion.bad_event = bad_event(plant_allows_.data(), spec_allows_.data());
      return;
    }

  for (std::size_t w = 0; w < words; ++w) {
    std::uint64_t enabled = plant_allows_[w] & spec_allows_[w] & participating_[w];
    while (enabled != 0) {
      const auto bit = static_cast<unsigned>(__builtin_ctzll(enabled));
      collect_successors(static_cast<EventId>(w * 64 + bit), expansion);
      enabled &= enabled - 1;
    }
  }
}

bool ProductExplorer::has_event(std::size_t component, EventId global) const {
  const TransitionRange range = event_range(*components_[component], local_[component],
                                            local_event_[component][global]);
  return range.first != range.last;
}

void ProductExplorer::prepare_sparse(Expansion& expansion) {
  const std::size_t k = components_.size();
  std::uint32_t blame = ~std::uint32_t{0};  // rank of the worst blocked event so far
  enabled_.clear();
  for (std::size_t c = 0; c < k; ++c) {
    const std::vector<std::uint32_t>& offsets = driven_offsets_[c];
    for (auto i = offsets[local_[c]]; i < offsets[local_[c] + 1]; ++i) {
      const EventId g = driven_[c][i];
      bool plant_offers = true, spec_offers = true;
      // Participants in component order: every plant is asked before any specification.
      for (std::uint32_t p : participants_[g]) {
        if (p == c || has_event(p, g)) continue;
        if (p < num_plants_) {
          plant_offers = false;
          break;
        }
        spec_offers = false;
      }
      if (!plant_offers) continue;
      if (spec_offers)
        enabled_.push_back(g);
      else if (blame_rank_[g] < blame && participants_[g].front() < num_plants_)
        blame = blame_rank_[g];
    }
  }
  for (EventId g : spec_private_uncontrollable_)
    if (blame_rank_[g] < blame)
      for (std::uint32_t p : participants_[g])
        if (!has_event(p, g)) {
          blame = blame_rank_[g];
          break;
        }
  if (blame != ~std::uint32_t{0}) {
    expansion.bad_event = blame_order_[blame];
    return;
  }
  std::sort(enabled_.begin(), enabled_.end());
  for (EventId g : enabled_) collect_successors(g, expansion);
}

// Every combination of one transition per participant, an odometer over their ranges so
// that nondeterministic components cost only where they branch.
void ProductExplorer::collect_successors(EventId g, Expansion& expansion) {
  const Participant* parts = participant_.data() + participant_begin_[g];
  const std::size_t count = participant_begin_[g + 1] - participant_begin_[g];
  if (tabled_[g]) {
    const std::size_t at = expansion.keys.size();
    expansion.keys.insert(expansion.keys.end(), current_key_.begin(), current_key_.end());
    std::uint64_t* key = &expansion.keys[at];
    std::uint64_t index = current_index_;
    for (std::size_t i = 0; i < count; ++i) {
      const Participant& p = parts[i];
      const StateId from = local_[p.component];
      const StateId target =
          next_[p.component][std::size_t{from} * components_[p.component]->alphabet().size() +
                             p.local_event];
      key[p.word] = (key[p.word] & ~p.mask) | (std::uint64_t{target} << p.shift);
      index += (std::uint64_t{target} - from) * radix_[p.component];
    }
    add_successor(g, key, index, expansion);
    return;
  }
  for (std::size_t i = 0; i < count; ++i) {
    ranges_[i] = event_range(*components_[parts[i].component], local_[parts[i].component],
                             parts[i].local_event);
    choice_[i] = ranges_[i].first;
  }
  while (true) {
    const std::size_t at = expansion.keys.size();
    for (std::size_t w = 0; w < words_; ++w) expansion.keys.push_back(current_key_[w]);
    std::uint64_t* key = &expansion.keys[at];
    std::uint64_t index = current_index_;
    for (std::size_t i = 0; i < count; ++i) {
      const Participant& p = parts[i];
      const StateId target = choice_[i]->target;
      key[p.word] = (key[p.word] & ~p.mask) | (std::uint64_t{target} << p.shift);
      index += (std::uint64_t{target} - local_[p.component]) * radix_[p.component];
    }
    add_successor(g, key, index, expansion);
    std::size_t i = 0;
    while (i < count && ++choice_[i] == ranges_[i].last) choice_[i] = ranges_[i].first, ++i;
    if (i == count) break;
  }
}

void ProductExplorer::add_successor(EventId g, const std::uint64_t* key, std::uint64_t index,
                                    Expansion& expansion) {
  std::uint64_t h = 0;
  if (indexed_) {
    __builtin_prefetch(&index_[index], 1, 1);
  } else {
    h = hash(key);
    __builtin_prefetch(&table_[h & table_mask_]);
  }
  expansion.successors.push_back({g, h, index});
}

void ProductExplorer::commit(const Expansion& expansion) {
  if (expansion.skip) return;
  const StateId state = expansion.state;
  if (expansion.bad_event != Alphabet::kNoEvent) {
    bad_[state] = 1;
    note_bad(state, expansion.bad_event);
    return;
  }
  // The row in (event, target) order, as the CSR requires; events come in order already.
  const auto& successors = expansion.successors;
  make_room(transitions_, successors.size(), kTransitions);
  for (std::size_t i = 0; i < successors.size();) {
    const EventId g = successors[i].event;
    const std::size_t row_start = transitions_.size();
    for (; i < successors.size() && successors[i].event == g; ++i)
      transitions_.push_back(
          {g, intern(&expansion.keys[i * words_], successors[i].hash, successors[i].index,
                     state, g)});
    if (transitions_.size() - row_start > 1) {
      auto first = transitions_.begin() + static_cast<std::ptrdiff_t>(row_start);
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
    const StateId id = intern(key.data(), hash(key.data()), tuple_index(key.data()), kNoState,
                              Alphabet::kNoEvent);
    if (id == before) initial_.push_back(id);
    std::size_t c = 0;
    while (c < k && ++pick[c] == components_[c]->initial_states().size()) pick[c] = 0, ++c;
    if (c == k) break;
  }
  // Main memory is hundreds of nanoseconds away and a lookup depends on nothing but the
  // successor's tuple, so states are prepared up to kAhead - 1 ahead of being committed:
  // enough lookups are then in flight to hide that latency.
  const std::size_t ahead = expansions_.size();
  StateId prepared = 0;  // states below have been prepared
  for (StateId s = 0; s < num_states_; ++s) {
    if (!stopped_) {
      for (; prepared < num_states_ && prepared < s + ahead; ++prepared)
        prepare(prepared, expansions_[prepared % ahead]);
      commit(expansions_[s % ahead]);
    }
    make_room(offsets_, 1, kOffsets);
    offsets_.push_back(transitions_.size());
  }
  fault_ahead_.stop();
  table_ = ZeroedArray<std::uint64_t>();
  index_ = ZeroedArray<std::uint32_t>();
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

// restrict_to without a copy: kept states keep their relative order, so every write
// lands at or before the position being read.
void ProductExplorer::keep_only(const std::vector<std::uint8_t>& keep) {
  std::vector<StateId> renumber = large_vector(num_states_, kNoState);
  StateId kept = 0;
  for (StateId s = 0; s < num_states_; ++s)
    if (keep[s]) renumber[s] = kept++;
  std::size_t write = 0;
  std::uint64_t begin = 0;
  StateId r = 0;
  for (StateId s = 0; s < num_states_; ++s) {
    const std::uint64_t end = offsets_[s + 1];
    if (keep[s]) {
      for (std::uint64_t i = begin; i < end; ++i) {
        const Transition t = transitions_[i];
        if (keep[t.target]) transitions_[write++] = {t.event, renumber[t.target]};
      }
      marked_[r] = marked_[s];
      offsets_[++r] = write;
    }
    begin = end;
  }
  offsets_.resize(std::size_t{kept} + 1);
  transitions_.resize(write);
  marked_.resize(kept);
  std::vector<StateId> initial;
  for (StateId s : initial_)
    if (keep[s]) initial.push_back(renumber[s]);
  initial_ = std::move(initial);
  num_states_ = kept;
}

Automaton ProductExplorer::take_automaton(std::string name,
                                          const std::vector<std::uint8_t>* keep,
                                          StateNaming naming) {
  constexpr std::size_t kNamingLimit = 100000;
  const std::size_t kept =
      keep ? static_cast<std::size_t>(std::count(keep->begin(), keep->end(), 1)) : num_states_;
  std::vector<std::string> names;
  if (naming == StateNaming::always || (naming == StateNaming::automatic && kept <= kNamingLimit)) {
    names.reserve(kept);
    for (StateId s = 0; s < num_states_; ++s)
      if (!keep || (*keep)[s]) names.push_back(tuple_name(s));
  }
  if (keep) keep_only(*keep);
  return Automaton(std::move(name), alphabet_, num_states_, std::move(offsets_),
                   std::move(transitions_), initial_, std::move(marked_), std::move(names));
}

}  // namespace des::detail
