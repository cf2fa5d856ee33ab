// Automata in CSR form and their builder (see des/core/automaton.h): sorting and merging of
// transitions is O(m log m) at build time; queries are O(log d) per (state, event).

#include "des/core/automaton.h"

#include <algorithm>

#include "des/support/error.h"
#include "des/support/large_array.h"

namespace des {

Automaton::Automaton(std::string name, Alphabet alphabet, StateId num_states,
                     std::vector<std::uint64_t> offsets, std::vector<Transition> transitions,
                     std::vector<StateId> initial, std::vector<std::uint8_t> marked,
                     std::vector<std::string> state_names)
    : Automaton(Checked{}, std::move(name), std::move(alphabet), num_states, std::move(offsets),
                std::move(transitions), std::move(initial), std::move(marked),
                std::move(state_names)) {
  check();
}

Automaton::Automaton(Checked, std::string name, Alphabet alphabet, StateId num_states,
                     std::vector<std::uint64_t> offsets, std::vector<Transition> transitions,
                     std::vector<StateId> initial, std::vector<std::uint8_t> marked,
                     std::vector<std::string> state_names)
    : name_(std::move(name)),
      alphabet_(std::move(alphabet)),
      num_states_(num_states),
      offsets_(std::move(offsets)),
      transitions_(std::move(transitions)),
      initial_(std::move(initial)),
      marked_(std::move(marked)),
      state_names_(std::move(state_names)) {}

void Automaton::check() const {
  const auto fail = [this](const std::string& what) {
    throw ModelError("automaton '" + name_ + "': " + what);
  };
  if (offsets_.size() != static_cast<std::size_t>(num_states_) + 1 || offsets_.front() != 0 ||
      offsets_.back() != transitions_.size() || marked_.size() != num_states_ ||
      (!state_names_.empty() && state_names_.size() != num_states_))
    fail("inconsistent CSR arrays");
  for (std::size_t k = 0; k < initial_.size(); ++k)
    if (initial_[k] >= num_states_ || (k > 0 && initial_[k] <= initial_[k - 1]))
      fail("initial states out of range or not sorted and distinct");
  for (std::uint8_t m : marked_)
    if (m > 1) fail("marking flags other than 0 and 1");
  const EventId num_events = static_cast<EventId>(alphabet_.size());
  for (StateId s = 0; s < num_states_; ++s) {
    if (offsets_[s] > offsets_[s + 1] || offsets_[s + 1] > transitions_.size())
      fail("offsets decrease or overrun at state " + std::to_string(s));
    const Transition* previous = nullptr;
    for (const Transition& t : transitions_from(s)) {
      if (t.event >= num_events || t.target >= num_states_)
        fail("a transition of state " + std::to_string(s) + " is out of range");
      if (previous && !(previous->event < t.event ||
                        (previous->event == t.event && previous->target < t.target)))
        fail("the transitions of state " + std::to_string(s) +
             " are not sorted by (event, target) without duplicates");
      previous = &t;
    }
  }
}

std::size_t Automaton::num_marked() const {
  return static_cast<std::size_t>(std::count(marked_.begin(), marked_.end(), 1));
}

std::string Automaton::state_label(StateId state) const {
  return state_names_.empty() ? std::to_string(state) : state_names_[state];
}

void Automaton::set_state_names(std::vector<std::string> names) {
  if (!names.empty() && names.size() != num_states_)
    throw ModelError("automaton '" + name_ + "': one name per state expected");
  state_names_ = std::move(names);
}

bool Automaton::is_deterministic() const {
  if (initial_.size() > 1) return false;
  for (StateId s = 0; s < num_states_; ++s) {
    const auto range = transitions_from(s);
    // Rows are sorted by event, so a repeated event is a repeat of its neighbour.
    if (std::adjacent_find(range.first, range.last, [](const Transition& a, const Transition& b) {
          return a.event == b.event;
        }) != range.last)
      return false;
  }
  return true;
}

StateId Automaton::successor(StateId state, EventId event) const {
  auto range = transitions_from(state);
  const Transition* it = std::lower_bound(
      range.first, range.last, event,
      [](const Transition& t, EventId e) { return t.event < e; });
  return (it != range.last && it->event == event) ? it->target : kNoState;
}

StateId AutomatonBuilder::add_state(std::string name) {
  if (!any_named_) {
    state_names_.resize(num_states_);
    for (StateId s = 0; s < num_states_; ++s) state_names_[s] = std::to_string(s);
    any_named_ = true;
  }
  state_names_.push_back(std::move(name));
  marked_.push_back(0);
  return num_states_++;
}

StateId AutomatonBuilder::add_states(StateId count) {
  StateId first = num_states_;
  if (any_named_)
    for (StateId s = 0; s < count; ++s) state_names_.push_back(std::to_string(first + s));
  marked_.resize(marked_.size() + count, 0);
  num_states_ += count;
  return first;
}

void AutomatonBuilder::set_marked(StateId state, bool marked) {
  if (state >= num_states_) throw ModelError("marked state id out of range");
  marked_[state] = marked ? 1 : 0;
}

Automaton AutomatonBuilder::build() && {
  for (StateId s : initial_)
    if (s >= num_states_) throw ModelError("initial state id out of range");
  const auto num_events = alphabet_.size();
  std::vector<std::uint64_t> offsets(static_cast<std::size_t>(num_states_) + 1, 0);
  for (const Triple& t : triples_) {
    if (t.source >= num_states_ || t.transition.target >= num_states_)
      throw ModelError("transition on a state id out of range");
    if (t.transition.event >= num_events) throw ModelError("transition on an unknown event");
    ++offsets[t.source + 1];
  }
  for (std::size_t s = 0; s < num_states_; ++s) offsets[s + 1] += offsets[s];
  // Counting sort by source, then a small sort per row keeps this O(m log d).
  std::vector<Transition> transitions(triples_.size());
  {
    std::vector<std::uint64_t> cursor(offsets.begin(), offsets.end() - 1);
    for (const Triple& t : triples_) transitions[cursor[t.source]++] = t.transition;
  }
  triples_.clear();
  triples_.shrink_to_fit();
  std::vector<std::uint64_t> compact(offsets.size(), 0);
  std::size_t write = 0;
  for (std::size_t s = 0; s < num_states_; ++s) {
    auto first = transitions.begin() + static_cast<std::ptrdiff_t>(offsets[s]);
    auto last = transitions.begin() + static_cast<std::ptrdiff_t>(offsets[s + 1]);
    std::sort(first, last, [](const Transition& a, const Transition& b) {
      return a.event != b.event ? a.event < b.event : a.target < b.target;
    });
    last = std::unique(first, last);
    for (auto it = first; it != last; ++it) transitions[write++] = *it;
    compact[s + 1] = write;
  }
  transitions.resize(write);
  std::sort(initial_.begin(), initial_.end());
  initial_.erase(std::unique(initial_.begin(), initial_.end()), initial_.end());
  return Automaton(Automaton::Checked{}, std::move(name_), std::move(alphabet_), num_states_,
                   std::move(compact),
                   std::move(transitions), std::move(initial_), std::move(marked_),
                   any_named_ ? std::move(state_names_) : std::vector<std::string>{});
}

RowBuilder::RowBuilder(std::string name, std::size_t num_events, StateId num_states,
                       std::uint64_t expected_transitions)
    : name_(std::move(name)),
      num_states_(num_states),
      num_events_(static_cast<EventId>(num_events)),
      offsets_(large_vector<std::uint64_t>(static_cast<std::size_t>(num_states) + 1, 0)),
      marked_(large_vector<std::uint8_t>(num_states, 0)) {
  reserve_large(transitions_, expected_transitions);
}

void RowBuilder::start_row(StateId source, EventId event, StateId target) {
  const auto fail = [&](const std::string& what) {
    throw ModelError("automaton '" + name_ + "': transition " + std::to_string(source) + " -" +
                     std::to_string(event) + "-> " + std::to_string(target) + " " + what);
  };
  if (source >= num_states_ || target >= num_states_ || event >= num_events_)
    fail("is out of range");
  if (row_ != kNoState && source <= row_) fail("is out of (source, event, target) order");
  // Rows between the last source and this one are empty.
  const std::size_t first = row_ == kNoState ? 0 : static_cast<std::size_t>(row_) + 1;
  for (std::size_t s = first; s <= source; ++s) offsets_[s] = transitions_.size();
  row_ = source;
}

void RowBuilder::add_initial(StateId state) {
  if (state >= num_states_ || (!initial_.empty() && state <= initial_.back()))
    throw ModelError("automaton '" + name_ + "': initial state " + std::to_string(state) +
                     " out of range or order");
  initial_.push_back(state);
}

void RowBuilder::set_marked(StateId state, bool marked) {
  if (state >= num_states_)
    throw ModelError("automaton '" + name_ + "': marked state " + std::to_string(state) +
                     " out of range");
  marked_[state] = marked ? 1 : 0;
}

void RowBuilder::set_state_names(std::vector<std::string> names) {
  if (!names.empty() && names.size() != num_states_)
    throw ModelError("automaton '" + name_ + "': one name per state expected");
  state_names_ = std::move(names);
}

Automaton RowBuilder::build(Alphabet alphabet) && {
  if (alphabet.size() != num_events_)
    throw ModelError("automaton '" + name_ + "': " + std::to_string(alphabet.size()) +
                     " events where the rows use " + std::to_string(num_events_));
  const std::size_t first = row_ == kNoState ? 0 : static_cast<std::size_t>(row_) + 1;
  for (std::size_t s = first; s < offsets_.size(); ++s) offsets_[s] = transitions_.size();
  return Automaton(Automaton::Checked{}, std::move(name_), std::move(alphabet), num_states_,
                   std::move(offsets_), std::move(transitions_), std::move(initial_),
                   std::move(marked_), std::move(state_names_));
}

ReverseIndex reverse_index(const Automaton& automaton) {
  ReverseIndex index;
  const StateId n = automaton.num_states();
  index.offsets.assign(static_cast<std::size_t>(n) + 1, 0);
  for (const Transition& t : automaton.transitions()) ++index.offsets[t.target + 1];
  for (std::size_t s = 0; s < n; ++s) index.offsets[s + 1] += index.offsets[s];
  index.sources.resize(automaton.num_transitions());
  index.events.resize(automaton.num_transitions());
  std::vector<std::uint64_t> cursor(index.offsets.begin(), index.offsets.end() - 1);
  for (StateId s = 0; s < n; ++s)
    for (const Transition& t : automaton.transitions_from(s)) {
      auto at = cursor[t.target]++;
      index.sources[at] = s;
      index.events[at] = t.event;
    }
  return index;
}

void require_deterministic(const Automaton& automaton, const std::string& operation) {
  if (!automaton.is_deterministic())
    throw ModelError(operation + " needs a deterministic automaton; '" + automaton.name() +
                     "' is nondeterministic (determinize it first: des project or des minimize)");
}

}  // namespace des
