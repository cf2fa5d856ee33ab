// The team's models, plants and conflicts, see abstraction/team/team_model.h.

#include "abstraction/team/team_model.h"

#include "abstraction/partition/sector_distance.h"
#include "abstraction/team/team_separation.h"
#include "des/operations/event_renaming.h"
#include "des/support/error.h"

namespace abstraction {

namespace {

des::Alphabet prefixed(const des::Alphabet& alphabet, const std::string& prefix) {
  std::vector<des::Event> events;
  events.reserve(alphabet.size());
  for (const des::Event& e : alphabet) events.push_back({prefix + e.name, e.control, e.observable});
  return des::Alphabet(std::move(events));
}

// The single plant with its start admitted: I's detections become start_i_j into P_i_j,
// which then raises d_i_j. The supervisor may refuse a start (a controllable event),
// where a detection at I would have made every conflicting start of the team a bad
// state reached uncontrollably, and so the initial state bad.
des::Automaton team_plant(const FormationModel& model, const std::string& prefix, PlantLayout& layout) {
  const des::Automaton& plant = model.plant();
  const PolarPartition& partition = model.partition();
  const FormationEvents& events = model.events();
  const std::size_t n = partition.num_regions();
  layout = model.abstraction().layout;
  layout.started.assign(n, des::kNoState);
  des::StateId next = plant.num_states();
  for (RegionId r = 0; r < n; ++r)
    if (!model.forbidden(r)) layout.started[r] = next++;
  const des::StateId num_states = next;
  const des::EventId num_events = static_cast<des::EventId>(events.size() + n);

  des::RowBuilder rows(prefix + plant.name(), num_events, num_states, plant.num_transitions() + n);
  for (des::StateId s = 0; s < plant.num_states(); ++s) {
    rows.set_marked(s, plant.is_marked(s));
    if (s == layout.initial) {
      for (RegionId r = 0; r < n; ++r)
        if (layout.started[r] != des::kNoState)
          rows.add(s, static_cast<des::EventId>(events.size() + r), layout.started[r]);
      continue;
    }
    for (const des::Transition& t : plant.transitions_from(s)) rows.add(s, t.event, t.target);
  }
  for (RegionId r = 0; r < n; ++r)
    if (layout.started[r] != des::kNoState)
      rows.add(layout.started[r], events.detection(r), layout.decision[r]);
  rows.add_initial(layout.initial);
  if (plant.has_state_names()) {
    std::vector<std::string> names = plant.state_names();
    names.resize(num_states);
    for (RegionId r = 0; r < n; ++r)
      if (layout.started[r] != des::kNoState) names[layout.started[r]] = "P_" + region_suffix(partition, r);
    rows.set_state_names(std::move(names));
  }
  std::vector<des::Event> alphabet(plant.alphabet().begin(), plant.alphabet().end());
  for (RegionId r = 0; r < n; ++r)
    alphabet.push_back({"start_" + region_suffix(partition, r), des::Control::controllable});
  return std::move(rows).build(prefixed(des::Alphabet(std::move(alphabet)), prefix));
}

des::Automaton renamed(const des::Automaton& automaton, const std::string& prefix) {
  std::vector<std::string> names;
  names.reserve(automaton.alphabet().size());
  for (const des::Event& e : automaton.alphabet()) names.push_back(prefix + e.name);
  des::Automaton result = des::rename_events(automaton, names);
  result.set_name(prefix + automaton.name());
  return result;
}

}  // namespace

TeamFollower team_follower(const TeamMember& member, const ModelOptions& options) {
  const std::string prefix = member.name + ".";
  TeamFollower follower{member.name, member.offset, FormationModel(member.scenario, options), {}, {}, {}};
  follower.plant = team_plant(follower.model, prefix, follower.layout);
  follower.spec = renamed(follower.model.abstraction().spec, prefix);
  return follower;
}

RegionConflicts follower_conflicts(const TeamFollower& first, const TeamFollower& second, double distance) {
  return conflicting_regions(first.model.partition(), first.offset, second.model.partition(), second.offset,
                             distance);
}

TeamModel::TeamModel(TeamScenario scenario, const ModelOptions& options)
    : scenario_(std::move(scenario)), options_(options) {
  for (const TeamMember& member : scenario_.followers)
    followers_.push_back(std::make_shared<const TeamFollower>(team_follower(member, options)));
  const std::size_t n = followers_.size();
  conflicts_.resize(n * n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      conflicts_[pair_index(i, j)] = std::make_shared<const RegionConflicts>(
          follower_conflicts(*followers_[i], *followers_[j], conflict_distance(scenario_, i, j)));
}

TeamModel::TeamModel(TeamScenario scenario, const ModelOptions& options,
                     std::vector<std::shared_ptr<const TeamFollower>> followers,
                     std::vector<std::shared_ptr<const RegionConflicts>> conflicts)
    : scenario_(std::move(scenario)), options_(options), followers_(std::move(followers)),
      conflicts_(std::move(conflicts)) {}

std::size_t TeamModel::pair_index(std::size_t i, std::size_t j) const { return i * followers_.size() + j; }

const RegionConflicts& TeamModel::conflicts(std::size_t i, std::size_t j) const {
  return *conflicts_[pair_index(i, j)];
}

std::vector<des::ForbiddenStates> TeamModel::separation(std::size_t i, std::size_t j, std::size_t first,
                                                        std::size_t second) const {
  const TeamFollower& a = *followers_[i];
  const TeamFollower& b = *followers_[j];
  return separation_patterns(a.model.partition(), a.layout, first, b.model.partition(), b.layout,
                             second, conflicts(i, j));
}

std::vector<std::pair<std::size_t, std::size_t>> TeamModel::interacting_pairs() const {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < size(); ++i)
    for (std::size_t j = i + 1; j < size(); ++j)
      if (!conflicts(i, j).empty()) pairs.emplace_back(i, j);
  return pairs;
}

void require_nominal_team(const TeamScenario& team, const std::string& what) {
  for (const TeamMember& member : team.followers)
    if (member.scenario.real_air.declared)
      throw des::InputError("", "", "a team is " + what + " on the nominal path only: its scenario names real-air keys");
}

}  // namespace abstraction
