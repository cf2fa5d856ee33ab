#pragma once
// One interface for running a supervisor, whatever represents it: is this event enabled
// in the current composed state, and what is the next state. The explicit supervisor is
// an automaton (one binary search per query); the symbolic one is a set of components
// with guards (one step of each component that has the event, and one path of the guard
// diagram, per query).

#include <vector>

#include "des/core/automaton.h"
#include "des/symbolic/symbolic_supervisor.h"

namespace des {

class Supervisor {
 public:
  virtual ~Supervisor() = default;
  /// The events of is_enabled and step.
  virtual const Alphabet& alphabet() const = 0;
  /// Back to the initial state.
  virtual void reset() = 0;
  virtual bool is_enabled(EventId event) const = 0;
  /// Executes `event` when it is enabled; otherwise returns false and stays.
  virtual bool step(EventId event) = 0;
  virtual bool is_marked() const = 0;
};

/// Runs a deterministic automaton (kept by reference).
class ExplicitSupervisor final : public Supervisor {
 public:
  explicit ExplicitSupervisor(const Automaton& supervisor);
  const Alphabet& alphabet() const override { return supervisor_.alphabet(); }
  void reset() override { state_ = supervisor_.initial_state(); }
  bool is_enabled(EventId event) const override;
  bool step(EventId event) override;
  bool is_marked() const override;
  StateId state() const { return state_; }

 private:
  const Automaton& supervisor_;
  StateId state_;
};

/// Runs the components with the guards of a SymbolicSupervisor (both kept by reference):
/// the components must be those the supervisor was synthesised from, in the same order.
class GuardedSupervisor final : public Supervisor {
 public:
  GuardedSupervisor(std::vector<const Automaton*> components, const SymbolicSupervisor& supervisor);
  const Alphabet& alphabet() const override { return supervisor_.alphabet; }
  void reset() override;
  bool is_enabled(EventId event) const override;
  bool step(EventId event) override;
  bool is_marked() const override;
  const std::vector<StateId>& local_states() const { return local_; }
  /// Moves to any composed state of the supervisor.
  void set_local_states(const std::vector<StateId>& local_states);

 private:
  struct Participant {
    std::size_t component;
    EventId local_event;
  };
  std::vector<const Automaton*> components_;
  const SymbolicSupervisor& supervisor_;
  std::vector<std::vector<Participant>> participants_;  // per event
  std::vector<std::uint32_t> guard_;                    // per event; kTrue when unguarded
  std::vector<StateId> local_;
  bool alive_ = false;  // in the supervisor's states: false for an empty supervisor
};

}  // namespace des
