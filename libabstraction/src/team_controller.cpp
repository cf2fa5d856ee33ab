// The team's controller: least attractor rank, one decision at a time; see
// abstraction/team_controller.h.

#include "abstraction/team_controller.h"


#include "des/attractor.h"
#include "des/error.h"

namespace abstraction {

TeamController::TeamController(const TeamModel& model, const TeamSupervision& supervision)
    : model_(model), supervision_(supervision), loop_(supervision.components, supervision.supervisor) {
  const des::Alphabet& events = supervision.supervisor.alphabet;
  for (std::size_t i = 0; i < model.size(); ++i) {
    std::vector<des::EventId>& ids = global_.emplace_back();
    for (const des::Event& e : model.follower(i).plant.alphabet()) ids.push_back(events.find(e.name));
  }
}

void TeamController::reset() { loop_.reset(); }

bool TeamController::admit(std::size_t follower, RegionId region) {
  const des::EventId g = global(follower, model_.start_event(follower, region));
  return g != des::Alphabet::kNoEvent && loop_.step(g);
}

void TeamController::observe(std::size_t follower, des::EventId plant_event) {
  const des::EventId g = global(follower, plant_event);
  if (g == des::Alphabet::kNoEvent || !loop_.step(g))
    throw des::ModelError("the team's closed loop does not allow " +
                          model_.follower(follower).plant.alphabet()[plant_event].name +
                          " in joint state " + state_text());
}

std::size_t TeamController::rank_of(const std::vector<des::StateId>& local_states) const {
  return supervision_.ranks.rank(local_states.data());
}

std::optional<std::size_t> TeamController::rank() const {
  const std::size_t r = rank_of(loop_.local_states());
  if (r == des::kNoRank) return std::nullopt;
  return r;
}

std::optional<TeamController::Decision> TeamController::decide() {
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
      if (r < best_rank || (r == best_rank && best->follower == i && tie_place(label) < tie_place(best->label))) {
        best_rank = r;
        best = Decision{i, label};
      }
    }
  // Below the state's rank by one: acting is what achieves it; else waiting does.
  if (!best || best_rank + 1 != current) return std::nullopt;
  loop_.step(global(best->follower, FormationEvents::label(best->label)));
  return best;
}

std::string TeamController::state_text() const {
  std::string text = "(";
  const std::vector<des::StateId>& local = loop_.local_states();
  for (std::size_t c = 0; c < supervision_.components.size(); ++c)
    text += (c ? "," : "") + supervision_.components[c]->state_label(local[c]);
  return text + ")";
}

}  // namespace abstraction
