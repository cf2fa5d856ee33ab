// A control policy from a supervisor: attractor ranks toward the marked states of the
// closed loop plant || supervisor, with urgent controllable events (des/synthesis/attractor.h,
// O(states + transitions)), and per state the label that achieves the rank, or waiting.

#include "abstraction/control/controller.h"

#include <algorithm>
#include <string>

#include "des/operations/synchronous_product.h"
#include "des/support/error.h"
#include "des/synthesis/attractor.h"

namespace abstraction {

ControlPolicy::ControlPolicy(const des::Automaton& plant, const des::Automaton& supervisor) {
  for (const des::Event& event : supervisor.alphabet())
    if (!plant.alphabet().contains(event.name))
      throw des::ModelError("supervisor '" + supervisor.name() + "' uses event '" + event.name +
                            "' that plant '" + plant.name() + "' lacks");
  des::require_deterministic(plant, "the controller");
  des::require_deterministic(supervisor, "the controller");
  closed_loop_ = des::synchronous_product({&plant, &supervisor});

  const des::Alphabet& events = closed_loop_.alphabet();
  label_of_event_.resize(events.size());
  for (des::EventId e = 0; e < events.size(); ++e)
    if (events[e].controllable()) label_of_event_[e] = parse_label(events[e].name);
  const des::Alphabet& plant_events = plant.alphabet();
  loop_event_.resize(plant_events.size());
  plant_event_names_.resize(plant_events.size());
  for (des::EventId e = 0; e < plant_events.size(); ++e) {
    loop_event_[e] = events.find(plant_events[e].name);
    plant_event_names_[e] = plant_events[e].name;
  }

  ranks_ = des::attractor_ranks(closed_loop_);
}

Controller::Controller(std::shared_ptr<const ControlPolicy> policy) : policy_(std::move(policy)) {
  reset();
}

Controller::Controller(const des::Automaton& plant, const des::Automaton& supervisor)
    : Controller(std::make_shared<const ControlPolicy>(plant, supervisor)) {}

void Controller::reset() { state_ = policy_->closed_loop().initial_state(); }

void Controller::observe(des::EventId plant_event) {
  const des::Automaton& loop = policy_->closed_loop();
  if (plant_event >= policy_->num_plant_events())
    throw des::ModelError("controller: event id " + std::to_string(plant_event) +
                          " is not an event of the plant");
  const std::string& name = policy_->plant_event_name(plant_event);
  const des::EventId e = policy_->loop_event(plant_event);
  if (e == des::Alphabet::kNoEvent)
    throw des::ModelError("controller: '" + name + "' is not an event of the closed loop");
  if (loop.alphabet()[e].controllable())
    throw des::ModelError("controller: '" + name +
                          "' is controllable; the controller issues it through decide()");
  const des::StateId next = state_ == des::kNoState ? des::kNoState : loop.successor(state_, e);
  if (next == des::kNoState)
    throw des::ModelError("controller: the closed loop does not allow '" + name + "' in state " +
                          (state_ == des::kNoState ? std::string("(none: the closed loop is empty)")
                                                   : loop.state_label(state_)));
  state_ = next;
}

const des::Transition* ControlPolicy::decision(des::StateId s) const {
  const des::Alphabet& events = closed_loop_.alphabet();
  const des::Transition* best = nullptr;
  // The worst uncontrollable successor; kNoRank is the largest value, so an unranked one
  // makes waiting worthless.
  std::size_t wait = kNoRank;
  bool waits = false;
  for (const des::Transition& t : closed_loop_.transitions_from(s)) {
    if (!events[t.event].controllable()) {
      wait = waits ? std::max(wait, ranks_[t.target]) : ranks_[t.target];
      waits = true;
      continue;
    }
    const std::optional<Label> l = label(t.event);
    if (!l || ranks_[t.target] == kNoRank) continue;
    if (best == nullptr || ranks_[t.target] < ranks_[best->target] ||
        (ranks_[t.target] == ranks_[best->target] &&
         tie_place(*l) < tie_place(*label(best->event))))
      best = &t;
  }
  // On a tie the label is issued: acting now is as short as waiting and does not depend
  // on which uncontrollable event comes.
  if (best == nullptr || (waits && wait < ranks_[best->target])) return nullptr;
  return best;
}

std::optional<Label> Controller::decide() {
  if (state_ == des::kNoState) return std::nullopt;
  const des::Transition* best = policy_->decision(state_);
  if (best == nullptr) return std::nullopt;
  state_ = best->target;
  return policy_->label(best->event);
}

std::optional<std::size_t> Controller::rank() const {
  const std::vector<std::size_t>& ranks = policy_->ranks();
  if (state_ == des::kNoState || ranks[state_] == kNoRank) return std::nullopt;
  return ranks[state_];
}

}  // namespace abstraction
