#pragma once
// A finite automaton over an alphabet of events, stored for speed: dense integer state
// and event ids, transitions in CSR arrays sorted by (source, event, target).

#include <cstdint>
#include <string>
#include <vector>

#include "des/core/alphabet.h"

namespace des {

struct Transition {
  EventId event;
  StateId target;
  friend bool operator==(const Transition& a, const Transition& b) {
    return a.event == b.event && a.target == b.target;
  }
};

/// The outgoing transitions of one state: a contiguous, sorted slice of the CSR array.
struct TransitionRange {
  const Transition* first;
  const Transition* last;
  const Transition* begin() const { return first; }
  const Transition* end() const { return last; }
  std::size_t size() const { return static_cast<std::size_t>(last - first); }
  bool empty() const { return first == last; }
};

/// Predecessor lists (reverse CSR), built on demand by `reverse_index`.
struct ReverseIndex {
  std::vector<std::uint64_t> offsets;  // size num_states + 1
  std::vector<StateId> sources;        // grouped by target
  std::vector<EventId> events;         // parallel to `sources`
};

class Automaton {
 public:
  Automaton() : offsets_(1, 0) {}

  /// Takes CSR arrays already in (source, event, target) order without duplicates.
  /// `state_names` is empty (anonymous states) or has one name per state. Checks all of
  /// that once, in O(n + m): throws ModelError naming the first state or transition out
  /// of order or range.
  Automaton(std::string name, Alphabet alphabet, StateId num_states,
            std::vector<std::uint64_t> offsets, std::vector<Transition> transitions,
            std::vector<StateId> initial, std::vector<std::uint8_t> marked,
            std::vector<std::string> state_names = {});

  const std::string& name() const { return name_; }
  void set_name(std::string name) { name_ = std::move(name); }
  const Alphabet& alphabet() const { return alphabet_; }
  /// Event attributes may change; the set of events may not shrink.
  Alphabet& alphabet() { return alphabet_; }

  StateId num_states() const { return num_states_; }
  std::size_t num_transitions() const { return transitions_.size(); }
  std::size_t num_marked() const;

  TransitionRange transitions_from(StateId state) const {
    return {transitions_.data() + offsets_[state], transitions_.data() + offsets_[state + 1]};
  }
  const std::vector<std::uint64_t>& offsets() const { return offsets_; }
  const std::vector<Transition>& transitions() const { return transitions_; }

  const std::vector<StateId>& initial_states() const { return initial_; }
  /// The single initial state, or kNoState when there is none.
  StateId initial_state() const { return initial_.empty() ? kNoState : initial_.front(); }
  bool is_marked(StateId state) const { return marked_[state] != 0; }
  const std::vector<std::uint8_t>& marked() const { return marked_; }

  bool has_state_names() const { return !state_names_.empty(); }
  const std::vector<std::string>& state_names() const { return state_names_; }
  /// The state's name, or its id in decimal for anonymous states.
  std::string state_label(StateId state) const;
  void drop_state_names() { state_names_.clear(); }
  /// One name per state, or empty for anonymous states.
  void set_state_names(std::vector<std::string> names);

  /// At most one initial state and at most one target per (state, event).
  bool is_deterministic() const;
  /// The target of `event` from `state` (binary search), or kNoState. For a
  /// nondeterministic automaton, the first target.
  StateId successor(StateId state, EventId event) const;

 private:
  friend class RowBuilder;
  friend class AutomatonBuilder;
  struct Checked {};
  // For the builders, which check as they go: the arrays are already known to be valid.
  Automaton(Checked, std::string name, Alphabet alphabet, StateId num_states,
            std::vector<std::uint64_t> offsets, std::vector<Transition> transitions,
            std::vector<StateId> initial, std::vector<std::uint8_t> marked,
            std::vector<std::string> state_names);
  void check() const;

  std::string name_;
  Alphabet alphabet_;
  StateId num_states_ = 0;
  std::vector<std::uint64_t> offsets_;
  std::vector<Transition> transitions_;
  std::vector<StateId> initial_;
  std::vector<std::uint8_t> marked_;
  std::vector<std::string> state_names_;
};

/// Writes an Automaton's CSR arrays row by row: transitions come in (source, event,
/// target) order, each checked as it is added, so building costs no sort and no second
/// pass. For producers that know their order (generated plants); AutomatonBuilder takes
/// any order.
class RowBuilder {
 public:
  /// Events are ids below `num_events`; the alphabet comes with build(), so that it may
  /// be named while the rows are written.
  RowBuilder(std::string name, std::size_t num_events, StateId num_states,
             std::uint64_t expected_transitions = 0);

  /// Throws ModelError when `source` precedes the previous transition's, (event, target)
  /// does not follow the previous one of the same source, or an id is out of range.
  void add(StateId source, EventId event, StateId target) {
    const bool follows = source == row_ && (event > last_.event ||
                                            (event == last_.event && target > last_.target));
    if (!follows || event >= num_events_ || target >= num_states_) start_row(source, event, target);
    last_ = {event, target};
    transitions_.push_back(last_);
  }
  void add_initial(StateId state);
  void set_marked(StateId state, bool marked = true);
  /// One name per state, or empty for anonymous states.
  void set_state_names(std::vector<std::string> names);

  /// Throws ModelError unless `alphabet` has `num_events` events.
  Automaton build(Alphabet alphabet) &&;

 private:
  // The first transition of a row, or one that breaks the order or a range (throws).
  void start_row(StateId source, EventId event, StateId target);

  std::string name_;
  StateId num_states_;
  EventId num_events_;
  StateId row_ = kNoState;  // the source of the last transition added
  Transition last_{0, 0};
  std::vector<std::uint64_t> offsets_;
  std::vector<Transition> transitions_;
  std::vector<StateId> initial_;
  std::vector<std::uint8_t> marked_;
  std::vector<std::string> state_names_;
};

/// Collects states and transitions in any order and sorts them into an Automaton.
class AutomatonBuilder {
 public:
  explicit AutomatonBuilder(std::string name = {}, Alphabet alphabet = {})
      : name_(std::move(name)), alphabet_(std::move(alphabet)) {}

  Alphabet& alphabet() { return alphabet_; }
  EventId add_event(Event event) { return alphabet_.add(std::move(event)); }
  /// A named state; names need not be unique here (readers check that themselves).
  StateId add_state(std::string name);
  /// `count` anonymous states; returns the first id.
  StateId add_states(StateId count);
  StateId num_states() const { return num_states_; }
  void add_initial(StateId state) { initial_.push_back(state); }
  void set_marked(StateId state, bool marked = true);
  void add_transition(StateId source, EventId event, StateId target) {
    triples_.push_back({source, {event, target}});
  }
  void reserve_transitions(std::size_t count) { triples_.reserve(count); }

  /// Sorts, removes duplicate transitions and initial states. Throws ModelError when a
  /// transition or initial state names a state or event that does not exist.
  Automaton build() &&;

 private:
  struct Triple {
    StateId source;
    Transition transition;
  };
  std::string name_;
  Alphabet alphabet_;
  StateId num_states_ = 0;
  std::vector<std::string> state_names_;
  bool any_named_ = false;
  std::vector<StateId> initial_;
  std::vector<std::uint8_t> marked_;
  std::vector<Triple> triples_;
};

/// Predecessor lists of every state, O(n + m).
ReverseIndex reverse_index(const Automaton& automaton);

/// Throws ModelError naming `operation` when `automaton` is not deterministic.
void require_deterministic(const Automaton& automaton, const std::string& operation);

}  // namespace des
