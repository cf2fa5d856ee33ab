#pragma once
// A synchronous product of plant and specification components as BDDs, never as states:
// each component's states in the bits of a StateEncoding, one transition relation per
// event over its participants' bits only (built from the components' CSR rows), and
// reachability forwards and backwards by event-partitioned images under a breadth-first
// or chaining schedule. Building costs O(sum of component transitions * bits) BDD
// operations; each image is one relational product over the event's participants.

#include <cstddef>
#include <optional>
#include <vector>

#include "des/core/automaton.h"
#include "des/operations/synchronous_product.h"
#include "des/symbolic/decision_diagram.h"
#include "des/symbolic/symbolic_options.h"
#include "symbolic/bdd_session.h"
#include "symbolic/exact_count.h"
#include "symbolic/state_encoding.h"

namespace des::detail {

class SymbolicModel {
 public:
  /// Components [0, num_plants) are plant, the rest specification; all deterministic.
  /// Events of `alphabet` that no component has are never enabled.
  SymbolicModel(std::vector<const Automaton*> components, std::size_t num_plants,
                const Alphabet& alphabet, const SymbolicOptions& options);

  const StateEncoding& encoding() const { return encoding_; }
  const Alphabet& alphabet() const { return alphabet_; }
  const std::vector<const Automaton*>& components() const { return components_; }

  /// The composed initial state (false when a component has none).
  const bdd& initial() const { return initial_; }
  /// Composed states where every component is marked.
  const bdd& marked() const { return marked_; }
  /// Composed states where an uncontrollable event that the plant allows (events private
  /// to the specification count as plant self-loops) is blocked by a specification.
  const bdd& blocking_uncontrollable() const { return blocking_uncontrollable_; }
  /// Of those, the states where event `g` is the one blocked (false for other events).
  bdd blocks(EventId g) const;
  /// The composed states matching some pattern of (component, local state) pairs.
  /// Patterns with the same components are grouped by their first pair, recursively, and
  /// the groups joined in a balanced tree: a team's separation (10^5 patterns and more)
  /// costs about one operation per distinct prefix, where one union per pattern would
  /// each cost the size of the whole set.
  bdd patterns(std::vector<ForbiddenStates> patterns) const;
  /// The composed state with these local states.
  bdd state(const std::vector<StateId>& local_states) const;
  /// Whether some component has event `g`.
  bool has_participants(EventId g) const { return relation_of_[g] != static_cast<std::size_t>(-1); }
  /// Where event `g` is enabled in the product (every participant can move).
  bdd enabled(EventId g) const;

  bdd image(const bdd& states, EventId g) const;
  bdd preimage(const bdd& states, EventId g) const;

  /// The events with one set of participants and one controllability, their relations
  /// merged (disjunctive partitioning): a product whose components have many private
  /// events (a team's followers, hundreds each) takes one image per cluster where it
  /// would take one per event. `restrict_sources`, when given, restricts each event's
  /// sources (one set per event id, e.g. a guard) before the merge.
  struct Cluster {
    bool uncontrollable = false;
    bdd transitions;
    std::size_t representative = 0;  // a member's index into relations_: cubes and pairs
  };
  std::vector<Cluster> clusters(const std::vector<bdd>* restrict_sources = nullptr) const;
  bdd image(const bdd& states, const Cluster& cluster) const;
  bdd preimage(const bdd& states, const Cluster& cluster) const;
  /// The states reachable from `from` when only states in `expand` are expanded (the
  /// others are reached, not left).
  bdd forward(const bdd& from, const bdd& expand) const;
  /// The states of `within` from which `to` can be reached through states of `within`,
  /// by every event or by the uncontrollable ones only.
  bdd backward(const bdd& to, const bdd& within, bool uncontrollable_only) const;

  /// A shortest event string from `from` into `target` when only states in `expand` are
  /// expanded, with the local states where it ends; nothing when `target` is unreachable.
  struct Path {
    std::vector<EventId> events;
    std::vector<StateId> end;
  };
  std::optional<Path> shortest_path(const bdd& from, const bdd& expand, const bdd& target) const;

  /// One composed state of a non-empty set, as local states.
  std::vector<StateId> pick(const bdd& states) const;
  BigCount count(const bdd& states) const { return count_states(states, encoding_); }
  std::size_t peak_nodes() const { return session_.peak_nodes(); }

  /// The sets `roots` as one DecisionDiagram; `ids` receives the id of each root.
  DecisionDiagram export_diagram(const std::vector<bdd>& roots,
                                 std::vector<std::uint32_t>& ids) const;
  /// The sets that `roots` of `diagram` stand for, as BDDs of this model: each diagram
  /// variable {component, bit} becomes the model's variable of that bit, whatever the
  /// order the diagram was built in. One if-then-else per node; ModelError when the
  /// diagram tests a component or bit the encoding lacks.
  std::vector<bdd> import_diagram(const DecisionDiagram& diagram,
                                  const std::vector<std::uint32_t>& roots) const;

 private:
  struct Relation {
    EventId event;
    bool uncontrollable;
    bdd transitions;        // over the participants' current and next bits
    bdd enabled;            // over their current bits
    bdd current, next;      // cubes of the participants' bits
    bddPair* to_current;    // next -> current bits of the participants
    bddPair* to_next;       // current -> next
    std::size_t top;        // position in the order of the first participant
  };
  struct Pairs {  // owns the relations' bddPairs, freed before the session ends
    std::vector<bddPair*> pairs;
    Pairs() = default;
    Pairs(const Pairs&) = delete;
    Pairs& operator=(const Pairs&) = delete;
    ~Pairs();
  };

  bdd local_state(std::size_t component, StateId state, bool next) const;
  void build_relations(const std::vector<std::vector<std::size_t>>& participants);
  // Forward: images of the states reached that lie in `restrict_to`; backward:
  // preimages, kept where they lie in `restrict_to`.
  bdd reach(const bdd& from, const bdd& restrict_to, bool backward, bool only_uncontrollable) const;

  std::vector<const Automaton*> components_;
  std::size_t num_plants_;
  Alphabet alphabet_;
  SymbolicOptions options_;
  StateEncoding encoding_;
  BddSession session_;  // before every bdd member: destroyed after them
  Pairs pairs_;
  std::vector<Relation> relations_;       // in event id order
  std::vector<std::size_t> relation_of_;  // event id -> index into relations_, or npos
  std::vector<std::vector<std::size_t>> participants_;  // per event: its components
  std::vector<Cluster> clusters_;         // of every event, unrestricted
  std::vector<std::size_t> chain_;        // cluster indices in chaining order
  std::vector<std::pair<EventId, bdd>> blocks_;
  bdd initial_, marked_, blocking_uncontrollable_;
};

}  // namespace des::detail
