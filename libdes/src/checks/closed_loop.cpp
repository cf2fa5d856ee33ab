// The closed loop and the look-alike run-pair search of closed_loop.h.

#include "checks/closed_loop.h"

#include <algorithm>

#include "des/operations/synchronous_product.h"
#include "des/support/error.h"
#include "des/support/hash_mix.h"

namespace des::detail {

namespace {

Automaton compose_plant(const std::vector<const Automaton*>& plants, const std::string& operation) {
  if (plants.empty()) throw ModelError(operation + " needs at least one plant component");
  for (const Automaton* p : plants) require_deterministic(*p, operation);
  ProductOptions options;
  options.naming = StateNaming::never;  // only languages matter here
  return synchronous_product(plants, options);
}

}  // namespace

ClosedLoop::ClosedLoop(const std::vector<const Automaton*>& plants, const Automaton& supervisor,
                       const Alphabet* attributes, const std::string& operation)
    : plant_(compose_plant(plants, operation)), supervisor_(supervisor) {
  require_deterministic(supervisor, operation);
  const Alphabet& events = plant_.alphabet();
  for (const Event& e : supervisor.alphabet())
    if (!events.contains(e.name))
      throw ModelError(operation + ": the supervisor's event '" + e.name +
                       "' is in no plant component's alphabet");
  to_supervisor_.resize(events.size());
  observable_.resize(events.size());
  controllable_.resize(events.size());
  for (EventId e = 0; e < events.size(); ++e) {
    to_supervisor_[e] = supervisor.alphabet().find(events[e].name);
    const Event* attribute = &events[e];
    if (attributes) {
      const EventId a = attributes->find(events[e].name);
      if (a != Alphabet::kNoEvent) attribute = &(*attributes)[a];
    }
    // An event is unobservable when the plant or the supervisor says so, as in the union
    // alphabet of the product.
    bool observable = attribute->observable;
    if (!attributes && to_supervisor_[e] != Alphabet::kNoEvent)
      observable = observable && supervisor.alphabet()[to_supervisor_[e]].observable;
    observable_[e] = observable;
    controllable_[e] = attribute->controllable();
  }
  started_ = plant_.initial_state() != kNoState && supervisor.initial_state() != kNoState;
}

RunPair step_runs(const ClosedLoop& loop, const RunPair& pair, EventId e) {
  const StateId g1 = loop.plant_step(pair[0], e);
  const StateId k1 = g1 == kNoState ? kNoState : loop.supervisor_step(pair[1], e);
  const StateId g2 = loop.plant_step(pair[2], e);
  const StateId k2 = g2 == kNoState ? kNoState : loop.supervisor_step(pair[3], e);
  return {g1, k1, g2, k2};
}

void RunPairSearch::start(const ClosedLoop& loop) {
  const StateId g0 = loop.plant_initial(), k0 = loop.supervisor_initial();
  reach({g0, k0, g0, k0}, kNoState, 0, Mover::both);
}

void RunPairSearch::extend(const RunPair& pair, const RunPair& next, StateId parent, EventId event,
                           bool observable, bool first_can, bool second_can) {
  if (observable) {
    if (first_can && second_can) reach(next, parent, event, Mover::both);
    return;
  }
  if (first_can) reach({next[0], next[1], pair[2], pair[3]}, parent, event, Mover::first);
  if (second_can) reach({pair[0], pair[1], next[2], next[3]}, parent, event, Mover::second);
}

void RunPairSearch::reach(const RunPair& pair, StateId parent, EventId event, Mover mover) {
  std::uint64_t hash = kHashSeed;
  for (StateId s : pair) hash = mix64(hash + s);
  ids_.make_room(1);
  const IdIndex::Position at = ids_.locate(hash, [&](IdIndex::Id id) { return pairs_[id] == pair; });
  if (at.id != IdIndex::kAbsent) return;
  if (max_states_ != 0 && pairs_.size() >= max_states_)
    throw ResourceLimit("more than " + std::to_string(max_states_) + " pairs of runs");
  ids_.place(at, hash, static_cast<IdIndex::Id>(pairs_.size()));
  pairs_.push_back(pair);
  steps_.push_back({parent, event, mover});
}

bool RunPairSearch::next(StateId& id, RunPair& pair) {
  if (expanded_ == pairs_.size()) return false;
  id = static_cast<StateId>(expanded_);
  pair = pairs_[expanded_++];
  return true;
}

std::pair<std::vector<EventId>, std::vector<EventId>> RunPairSearch::runs_to(StateId id) const {
  std::vector<EventId> first, second;
  for (StateId s = id; steps_[s].parent != kNoState; s = steps_[s].parent) {
    const Step& step = steps_[s];
    if (step.mover != Mover::second) first.push_back(step.event);
    if (step.mover != Mover::first) second.push_back(step.event);
  }
  std::reverse(first.begin(), first.end());
  std::reverse(second.begin(), second.end());
  return {std::move(first), std::move(second)};
}

std::vector<std::string> event_names(const ClosedLoop& loop, const std::vector<EventId>& events) {
  std::vector<std::string> names;
  names.reserve(events.size());
  for (EventId e : events) names.push_back(loop.name(e));
  return names;
}

}  // namespace des::detail
