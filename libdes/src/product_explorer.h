#pragma once
// Breadth-first exploration of the reachable part of a synchronous product of plant and
// specification components, shared by the product, supcon and the checks. Tuples are
// bit-packed into 64-bit words and interned in an open-addressing table, so the hot loop
// touches flat arrays only. States are numbered in discovery (BFS) order, which lets the
// forward CSR be appended as states are expanded. O(m * k * log d) time.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "des/automaton.h"
#include "des/synchronous_product.h"

namespace des::detail {

/// A set of (component, local state) pairs; a tuple matching all of them is forbidden.
using StatePattern = std::vector<std::pair<std::size_t, StateId>>;

struct ExplorerOptions {
  std::size_t max_states = 0;
  bool record_parents = false;     // BFS tree, for shortest witness strings
  bool expand_bad_states = false;  // supcon need not look past a bad state
  bool stop_at_first_bad = false;  // a controllability check needs one witness only
  std::vector<StatePattern> forbidden;
};

/// Components [0, num_plants) are plant, the rest specification. A state is bad when an
/// uncontrollable event that the plant can execute (events private to the
/// specification count as self-loops of the plant) is blocked by a specification
/// component, or when it matches a forbidden pattern.
class ProductExplorer {
 public:
  ProductExplorer(std::vector<const Automaton*> components, std::size_t num_plants,
                  Alphabet alphabet, ExplorerOptions options);

  void run();

  const Alphabet& alphabet() const { return alphabet_; }
  StateId num_states() const { return num_states_; }
  std::vector<std::uint64_t>& offsets() { return offsets_; }
  std::vector<Transition>& transitions() { return transitions_; }
  const std::vector<std::uint8_t>& marked() const { return marked_; }
  std::vector<std::uint8_t>& marked() { return marked_; }
  const std::vector<StateId>& initial() const { return initial_; }
  const std::vector<std::uint8_t>& bad() const { return bad_; }
  /// Bad states in discovery order with the uncontrollable event that made them bad
  /// (Alphabet::kNoEvent for a forbidden pattern).
  const std::vector<std::pair<StateId, EventId>>& bad_list() const { return bad_list_; }
  /// Parent state and event of each state in the BFS tree (kNoState for initial ones).
  std::vector<EventId> path_to(StateId state) const;

  StateId local_state(StateId state, std::size_t component) const;
  std::string tuple_name(StateId state) const;
  /// Moves the explored product out as an automaton restricted to the states with
  /// keep[s] != 0 (all states when `keep` is null), named by `naming`.
  Automaton take_automaton(std::string name, const std::vector<std::uint8_t>* keep,
                           StateNaming naming);

 private:
  struct EnabledEvent {
    EventId event;
    std::uint32_t first_range;  // into ranges_, one per participant
  };
  StateId intern(const std::uint64_t* key, StateId parent, EventId event);
  void expand(StateId state);
  void set_local(std::uint64_t* key, std::size_t component, StateId local) const;
  bool forbidden(const std::uint64_t* key) const;
  std::uint64_t hash(const std::uint64_t* key) const;
  void grow_table();

  std::vector<const Automaton*> components_;
  std::size_t num_plants_;
  Alphabet alphabet_;
  ExplorerOptions options_;
  std::size_t words_ = 1;
  std::vector<unsigned> shift_, word_;  // where each component's bits live
  std::vector<std::uint64_t> mask_;
  // local_event_[c][g]: component c's id of global event g, or kNoEvent.
  std::vector<std::vector<EventId>> local_event_;
  std::vector<std::vector<EventId>> global_event_;  // inverse map per component
  std::vector<std::vector<std::uint32_t>> participants_;  // per global event
  std::vector<std::uint8_t> uncontrollable_;
  std::vector<EventId> spec_private_uncontrollable_;

  StateId num_states_ = 0;
  std::vector<std::uint64_t> keys_;  // words_ per state
  std::vector<StateId> table_;       // open addressing over state ids
  std::uint64_t table_mask_ = 0;
  std::vector<std::uint64_t> offsets_;
  std::vector<Transition> transitions_;
  std::vector<std::uint8_t> marked_, bad_;
  std::vector<std::pair<StateId, EventId>> bad_list_;
  std::vector<StateId> initial_;
  std::vector<StateId> parent_;
  std::vector<EventId> parent_event_;
  bool stopped_ = false;
  // Scratch space of expand(), kept to avoid allocation per state.
  std::vector<StateId> local_;
  std::vector<EnabledEvent> enabled_;
  std::vector<TransitionRange> ranges_;
  std::vector<std::uint64_t> current_key_, target_key_;
};

}  // namespace des::detail
