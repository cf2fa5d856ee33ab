// The team's controllers: least attractor rank, one decision at a time, or the team
// plan's next step; see abstraction/team/team_controller.h.

#include "abstraction/team/team_controller.h"

#include "abstraction/team/team_plan.h"
#include "des/support/error.h"
#include "des/synthesis/attractor.h"
#include "des/synthesis/supervisor.h"

namespace abstraction {

namespace {

class RankedController final : public TeamController {
 public:
  RankedController(const TeamModel& model, const TeamSupervision& supervision)
      : model_(model), supervision_(supervision), loop_(supervision.components, supervision.supervisor) {
    const des::Alphabet& events = supervision.supervisor.alphabet;
    for (std::size_t i = 0; i < model.size(); ++i) {
      std::vector<des::EventId>& ids = global_.emplace_back();
      for (const des::Event& e : model.follower(i).plant.alphabet()) ids.push_back(events.find(e.name));
    }
  }

  void reset() override { loop_.reset(); }

  bool admit(std::size_t follower, RegionId region) override {
    const des::EventId g = global(follower, model_.start_event(follower, region));
    return g != des::Alphabet::kNoEvent && loop_.step(g);
  }

  void observe(std::size_t follower, des::EventId plant_event) override {
    const des::EventId g = global(follower, plant_event);
    if (g == des::Alphabet::kNoEvent || !loop_.step(g))
      throw des::ModelError("the team's closed loop does not allow " +
                            model_.follower(follower).plant.alphabet()[plant_event].name + " in joint state " +
                            state_text());
  }

  std::optional<Decision> decide() override {
    const std::vector<des::StateId> here = loop_.local_states();
    const std::size_t current = rank_of(here);
    if (current == des::kNoRank || current == 0) return std::nullopt;
    std::optional<Decision> best;
    std::size_t best_rank = des::kNoRank;
    for (std::size_t i = 0; i < model_.size(); ++i)
      for (const Label label : kLabels) {
        const des::EventId g = global(i, FormationEvents::label(label));
        if (g == des::Alphabet::kNoEvent || !loop_.step(g)) continue;
        const std::size_t r = rank_of(loop_.local_states());
        loop_.set_local_states(here);
        // Followers in file order, so a later one wins only with a smaller rank.
        if (r < best_rank ||
            (r == best_rank && best->follower == i && tie_place(label) < tie_place(best->label))) {
          best_rank = r;
          best = Decision{i, label};
        }
      }
    // Below the state's rank by one: acting is what achieves it; else waiting does.
    if (!best || best_rank + 1 != current) return std::nullopt;
    loop_.step(global(best->follower, FormationEvents::label(best->label)));
    return best;
  }

  std::optional<std::size_t> rank() const override {
    const std::size_t r = rank_of(loop_.local_states());
    if (r == des::kNoRank) return std::nullopt;
    return r;
  }

  bool formed() const override { return loop_.is_marked(); }

  std::string state_text() const override {
    std::string text = "(";
    const std::vector<des::StateId>& local = loop_.local_states();
    for (std::size_t c = 0; c < supervision_.components.size(); ++c)
      text += (c ? "," : "") + supervision_.components[c]->state_label(local[c]);
    return text + ")";
  }

 private:
  des::EventId global(std::size_t follower, des::EventId plant_event) const {
    return global_[follower][plant_event];
  }
  std::size_t rank_of(const std::vector<des::StateId>& local_states) const {
    return supervision_.ranks.rank(local_states.data());
  }

  const TeamModel& model_;
  const TeamSupervision& supervision_;
  des::GuardedSupervisor loop_;
  std::vector<std::vector<des::EventId>> global_;  // [follower][team plant event]
};

// Follows the plan over the followers' own plants: the joint state is their states.
// Within a wave, the turns' labels go in the wave's order and their events come as they
// happen.
class PlannedController final : public TeamController {
 public:
  PlannedController(const TeamModel& model, const TeamPlanner& planner, const PlannedStart* planned)
      : model_(model), planner_(planner), planned_(planned) {
    reset();
  }

  void reset() override {
    state_.clear();
    for (std::size_t i = 0; i < model_.size(); ++i) state_.push_back(model_.follower(i).plant.initial_state());
    starts_.clear();
    plan_.reset();
    wave_ = 0;
    taken_ = 0;
    refusal_.clear();
  }

  bool admit(std::size_t follower, RegionId region) override {
    if (follower != starts_.size())
      throw std::logic_error("team controller: the starts are admitted in the followers' order");
    const des::Automaton& plant = model_.follower(follower).plant;
    const des::StateId started = plant.successor(state_[follower], model_.start_event(follower, region));
    if (started == des::kNoState) {
      refusal_ = "the leader forbids the region";
      return false;
    }
    starts_.push_back(region);
    if (starts_.size() == model_.size()) {
      if (planned_ && planned_->regions == starts_) {
        plan_ = planned_->plan;
        refusal_ = planned_->refusal;
      } else {
        plan_ = planner_.plan(starts_, &refusal_);
      }
      if (!plan_) {
        starts_.pop_back();
        return false;
      }
      next_.assign(model_.size(), 0);
      for (const std::vector<TeamPlanTurn>& wave : plan_->waves)
        for (const TeamPlanTurn& turn : wave) next_[turn.follower] = turn.begin;
      advance();
    }
    state_[follower] = started;
    return true;
  }

  void observe(std::size_t follower, des::EventId plant_event) override {
    const des::Automaton& plant = model_.follower(follower).plant;
    const std::optional<std::size_t> step = pending(follower);
    const bool planned = step && !plan_->steps[*step].label && plan_->steps[*step].event == plant_event;
    // Before the plan's first step, each follower's start raises its detections.
    const bool detecting = plan_ && taken_ == 0 && state_[follower] != plan_->start_states[follower];
    const des::StateId to = plant.successor(state_[follower], plant_event);
    if ((!planned && !detecting) || to == des::kNoState)
      throw des::ModelError("the team's plan does not allow " + plant.alphabet()[plant_event].name +
                            " in joint state " + state_text());
    state_[follower] = to;
    if (planned) take(follower);
  }

  std::optional<Decision> decide() override {
    if (!plan_ || wave_ == plan_->waves.size()) return std::nullopt;
    for (const TeamPlanTurn& turn : plan_->waves[wave_]) {
      const std::optional<std::size_t> step = pending(turn.follower);
      if (!step || !plan_->steps[*step].label) continue;
      const TeamPlanStep& next = plan_->steps[*step];
      state_[next.follower] = model_.follower(next.follower).plant.successor(state_[next.follower], next.event);
      take(next.follower);
      return Decision{next.follower, *next.label};
    }
    return std::nullopt;
  }

  std::optional<std::size_t> rank() const override {
    if (!plan_) return std::nullopt;
    return plan_->steps.size() - taken_;
  }

  bool formed() const override {
    for (std::size_t i = 0; i < model_.size(); ++i)
      if (!model_.follower(i).plant.is_marked(state_[i])) return false;
    return true;
  }

  std::string state_text() const override {
    std::string text = "(";
    for (std::size_t i = 0; i < model_.size(); ++i)
      text += (i ? "," : "") + model_.follower(i).plant.state_label(state_[i]);
    return text + ")";
  }

  std::string refusal() const override { return refusal_; }

 private:
  // Follower i's next step when it flies in the present wave and has steps left.
  std::optional<std::size_t> pending(std::size_t i) const {
    if (!plan_ || wave_ == plan_->waves.size()) return std::nullopt;
    for (const TeamPlanTurn& turn : plan_->waves[wave_])
      if (turn.follower == i && next_[i] < turn.end) return next_[i];
    return std::nullopt;
  }
  void take(std::size_t i) {
    ++next_[i];
    ++taken_;
    advance();
  }
  // Past every wave whose turns are all done.
  void advance() {
    while (wave_ < plan_->waves.size()) {
      for (const TeamPlanTurn& turn : plan_->waves[wave_])
        if (next_[turn.follower] < turn.end) return;
      ++wave_;
    }
  }

  const TeamModel& model_;
  const TeamPlanner& planner_;
  const PlannedStart* planned_;
  std::vector<des::StateId> state_;  // each follower's team plant state
  std::vector<RegionId> starts_;
  std::optional<TeamPlan> plan_;
  std::vector<std::size_t> next_;  // per follower, its next step in the plan
  std::size_t wave_ = 0;           // the present wave
  std::size_t taken_ = 0;          // steps taken
  std::string refusal_;
};

}  // namespace

std::unique_ptr<TeamController> make_team_controller(const TeamModel& model, const TeamSupervision& supervision,
                                                     const PlannedStart* planned) {
  if (supervision.route == TeamRoute::prioritised)
    return std::make_unique<PlannedController>(model, *supervision.planner, planned);
  return std::make_unique<RankedController>(model, supervision);
}

}  // namespace abstraction
