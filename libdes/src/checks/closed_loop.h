#pragma once
// The closed loop of a composed plant and a supervisor, stepped one event at a time,
// and a breadth-first search over pairs of its runs that look alike to an observer
// (the two runs agree on observable events). Shared by the normality and observability
// checks; O(1) expected per pair interned (the id index), O(log d) per step.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "des/core/automaton.h"
#include "des/support/id_index.h"

namespace des::detail {

/// Plant events with their observability and controllability, and one step of the
/// plant or of the supervisor. The supervisor self-loops the plant events it lacks.
class ClosedLoop {
 public:
  /// Throws ModelError naming `operation` for a nondeterministic input or a supervisor
  /// event that no plant has. `attributes`, when given, overrides the events'
  /// observability and controllability by name.
  ClosedLoop(const std::vector<const Automaton*>& plants, const Automaton& supervisor,
             const Alphabet* attributes, const std::string& operation);

  EventId num_events() const { return static_cast<EventId>(plant_.alphabet().size()); }
  const std::string& name(EventId e) const { return plant_.alphabet()[e].name; }
  bool observable(EventId e) const { return observable_[e] != 0; }
  bool controllable(EventId e) const { return controllable_[e] != 0; }
  /// False when the plant or the supervisor has no initial state: L(G) or K is empty.
  bool started() const { return started_; }
  StateId plant_initial() const { return plant_.initial_state(); }
  StateId supervisor_initial() const { return supervisor_.initial_state(); }
  StateId plant_step(StateId g, EventId e) const { return plant_.successor(g, e); }
  StateId supervisor_step(StateId k, EventId e) const {
    return to_supervisor_[e] == Alphabet::kNoEvent ? k : supervisor_.successor(k, to_supervisor_[e]);
  }
  /// A string is in Lm(G) when it ends in a marked plant state, and in Lm(G || S) when
  /// it also ends in a marked supervisor state.
  bool plant_marked(StateId g) const { return plant_.is_marked(g); }
  bool supervisor_marked(StateId k) const { return supervisor_.is_marked(k); }
  /// The composed plant's events, with the attributes the plant components give them.
  const Alphabet& plant_alphabet() const { return plant_.alphabet(); }

 private:
  Automaton plant_;
  const Automaton& supervisor_;
  std::vector<EventId> to_supervisor_;  // plant event -> supervisor event, or kNoEvent
  std::vector<std::uint8_t> observable_, controllable_;
  bool started_ = false;
};

/// Two runs of plant and supervisor: (plant, supervisor) state of the first, then of the
/// second. A supervisor state of kNoState says that run has left the supervisor's
/// language (used by the normality check, whose first run follows the plant alone).
using RunPair = std::array<StateId, 4>;

/// Both runs of `pair` stepped by `e`: each plant state by the plant, each supervisor state
/// by the supervisor where its plant moved (kNoState where a component cannot move).
RunPair step_runs(const ClosedLoop& loop, const RunPair& pair, EventId e);

/// Which run a step of the search moves: the first, the second, or both (an observable
/// event, which the two runs must share to keep looking alike).
enum class Mover : std::uint8_t { first, second, both };

/// Breadth-first over run pairs, with the tree kept for the witness strings.
class RunPairSearch {
 public:
  explicit RunPairSearch(std::size_t max_states) : max_states_(max_states) {}
  /// Reaches the pair of both runs at the closed loop's initial state.
  void start(const ClosedLoop& loop);
  /// Adds `pair` unless known, reached from `parent` (kNoState: initial) by `event`
  /// moving `mover`. Throws ResourceLimit beyond max_states pairs.
  void reach(const RunPair& pair, StateId parent, EventId event, Mover mover);
  /// The pairs `event` leads to from `pair` (id `parent`), `next` being step_runs: an
  /// observable event moves both runs when both can, an unobservable one each run that
  /// can, alone, so that the runs keep looking alike. The checks differ in what "can"
  /// means for a run, hence the two flags.
  void extend(const RunPair& pair, const RunPair& next, StateId parent, EventId event,
              bool observable, bool first_can, bool second_can);
  /// The next pair to expand, or false when all are expanded.
  bool next(StateId& id, RunPair& pair);
  /// The event strings of the first and second run leading to `id`.
  std::pair<std::vector<EventId>, std::vector<EventId>> runs_to(StateId id) const;

 private:
  struct Step {
    StateId parent;
    EventId event;
    Mover mover;
  };
  std::size_t max_states_;
  IdIndex ids_;  // of pairs_
  std::vector<RunPair> pairs_;
  std::vector<Step> steps_;
  std::size_t expanded_ = 0;
};

/// Event ids to names.
std::vector<std::string> event_names(const ClosedLoop& loop, const std::vector<EventId>& events);

}  // namespace des::detail
