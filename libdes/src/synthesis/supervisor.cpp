// Running an explicit or a symbolic supervisor through one interface (see supervisor.h).

#include "des/synthesis/supervisor.h"

namespace des {

ExplicitSupervisor::ExplicitSupervisor(const Automaton& supervisor)
    : supervisor_(supervisor), state_(supervisor.initial_state()) {
  require_deterministic(supervisor, "a supervisor");
}

bool ExplicitSupervisor::is_enabled(EventId event) const {
  return state_ != kNoState && supervisor_.successor(state_, event) != kNoState;
}

bool ExplicitSupervisor::step(EventId event) {
  if (state_ == kNoState) return false;
  const StateId next = supervisor_.successor(state_, event);
  if (next == kNoState) return false;
  state_ = next;
  return true;
}

bool ExplicitSupervisor::is_marked() const {
  return state_ != kNoState && supervisor_.is_marked(state_);
}

GuardedSupervisor::GuardedSupervisor(std::vector<const Automaton*> components,
                                     const SymbolicSupervisor& supervisor)
    : components_(std::move(components)),
      supervisor_(supervisor),
      participants_(supervisor.alphabet.size()),
      guard_(supervisor.alphabet.size(), DecisionDiagram::kTrue),
      local_(components_.size(), 0) {
  for (std::size_t c = 0; c < components_.size(); ++c) {
    require_deterministic(*components_[c], "a guarded supervisor");
    for (EventId local = 0; local < components_[c]->alphabet().size(); ++local) {
      const EventId g = supervisor.alphabet.find(components_[c]->alphabet()[local].name);
      if (g != Alphabet::kNoEvent) participants_[g].push_back({c, local});
    }
  }
  for (const SymbolicSupervisor::Guard& guard : supervisor.guards) guard_[guard.event] = guard.root;
  reset();
}

void GuardedSupervisor::set_local_states(const std::vector<StateId>& local_states) {
  local_ = local_states;
  alive_ = supervisor_.diagram.contains(supervisor_.states, local_.data());
}

void GuardedSupervisor::reset() {
  for (std::size_t c = 0; c < components_.size(); ++c) {
    if (components_[c]->initial_states().empty()) {
      alive_ = false;
      return;
    }
    local_[c] = components_[c]->initial_state();
  }
  alive_ = supervisor_.diagram.contains(supervisor_.states, local_.data());
}

bool GuardedSupervisor::is_enabled(EventId event) const {
  if (!alive_ || event >= participants_.size() || participants_[event].empty()) return false;
  for (const Participant& p : participants_[event])
    if (components_[p.component]->successor(local_[p.component], p.local_event) == kNoState)
      return false;
  return supervisor_.diagram.contains(guard_[event], local_.data());
}

bool GuardedSupervisor::step(EventId event) {
  if (!is_enabled(event)) return false;
  for (const Participant& p : participants_[event])
    local_[p.component] = components_[p.component]->successor(local_[p.component], p.local_event);
  return true;
}

bool GuardedSupervisor::is_marked() const {
  if (!alive_) return false;
  for (std::size_t c = 0; c < components_.size(); ++c)
    if (!components_[c]->is_marked(local_[c])) return false;
  return true;
}

}  // namespace des
