// The diagnoser (Sampath et al. 1995; Cassandras & Lafortune, 2.5.3): the automaton times
// the fault labels, explored breadth-first, then the subset construction with the
// unobservable events silent. O(n 2^k) labelled states, O(2^(n 2^k)) diagnoser states.

#include "des/checks/diagnoser.h"

#include <algorithm>
#include <utility>

#include "des/operations/determinize.h"
#include "des/support/error.h"
#include "des/support/hash_mix.h"
#include "des/support/id_index.h"

namespace des {

namespace {

// "N", or the classes of `label` joined by '+'.
std::string label_text(std::uint32_t label, const std::vector<std::string>& class_names) {
  if (label == 0) return "N";
  std::string text;
  for (std::size_t i = 0; i < class_names.size(); ++i)
    if (label & (std::uint32_t{1} << i)) text += (text.empty() ? "" : "+") + class_names[i];
  return text;
}

nlohmann::json class_list(std::uint32_t classes, const std::vector<std::string>& class_names) {
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t i = 0; i < class_names.size(); ++i)
    if (classes & (std::uint32_t{1} << i)) list.push_back(class_names[i]);
  return list;
}

const char* diagnosis_name(Diagnosis d) {
  switch (d) {
    case Diagnosis::normal: return "normal";
    case Diagnosis::faulty: return "faulty";
    case Diagnosis::uncertain: return "uncertain";
  }
  return "";
}

}  // namespace

Diagnosis DiagnoserResult::diagnosis(StateId x) const {
  if (possible[x] != 0) return Diagnosis::uncertain;
  return certain[x] != 0 ? Diagnosis::faulty : Diagnosis::normal;
}

DiagnoserResult build_diagnoser(const DiagnoserRequest& request) {
  if (!request.automaton) throw ModelError("diagnoser needs an automaton");
  const Automaton& automaton = *request.automaton;
  const FaultModel model =
      fault_model(automaton, request.faults, request.events, request.fault_source);
  DiagnoserResult result;
  result.class_names = model.class_names;

  // The labelled automaton: (state, classes had so far), its alphabet observable as the
  // model says so that the diagnoser's events carry the observation used.
  Alphabet alphabet = automaton.alphabet();
  for (EventId e = 0; e < alphabet.size(); ++e) alphabet[e].observable = model.observable[e] != 0;
  std::vector<StateId> state;
  std::vector<std::uint32_t> label;
  detail::IdIndex index;
  const auto hash = [](StateId x, std::uint32_t l) {
    return detail::mix64(detail::mix64(detail::kHashSeed + x) + l);
  };
  const auto insert = [&](StateId x, std::uint32_t l) {
    const auto id = static_cast<StateId>(state.size());
    const auto [at, fresh] = index.insert(
        hash(x, l), id, [&](std::uint32_t other) { return state[other] == x && label[other] == l; });
    if (fresh) {
      state.push_back(x);
      label.push_back(l);
      if (request.max_states != 0 && state.size() > request.max_states)
        throw ResourceLimit("diagnoser: more than " + std::to_string(request.max_states) +
                            " labelled states");
    }
    return at;
  };
  AutomatonBuilder labelled("labelled", alphabet);
  for (StateId x : automaton.initial_states()) labelled.add_initial(insert(x, 0));
  for (StateId id = 0; id < state.size(); ++id) {
    const StateId x = state[id];
    const std::uint32_t l = label[id];
    for (const Transition& t : automaton.transitions_from(x))
      labelled.add_transition(id, t.event, insert(t.target, l | model.fault_mask[t.event]));
  }
  result.labelled_states = state.size();
  for (StateId x = 0; x < automaton.num_states(); ++x)
    result.input_states.push_back(automaton.state_label(x));
  labelled.add_states(static_cast<StateId>(state.size()));
  for (StateId id = 0; id < state.size(); ++id)
    if (automaton.is_marked(state[id])) labelled.set_marked(id);
  const Automaton product = std::move(labelled).build();

  std::vector<std::uint8_t> silent(model.observable.size());
  for (std::size_t e = 0; e < silent.size(); ++e) silent[e] = model.observable[e] ? 0 : 1;
  SubsetMembers members;
  result.diagnoser = subset_construction(product, silent, request.max_states, &members);

  // Pairs in the order of states, then labels, so that names read as in the textbook.
  const StateId n = result.diagnoser.num_states();
  result.offsets.push_back(0);
  std::vector<std::string> names;
  for (StateId d = 0; d < n; ++d) {
    std::vector<std::pair<StateId, std::uint32_t>> pairs;
    for (std::uint64_t i = members.offsets[d]; i < members.offsets[d + 1]; ++i)
      pairs.emplace_back(state[members.states[i]], label[members.states[i]]);
    std::sort(pairs.begin(), pairs.end());
    std::uint32_t all = ~std::uint32_t{0}, any = 0;
    std::string name = "{";
    for (const auto& [x, l] : pairs) {
      result.states.push_back(x);
      result.labels.push_back(l);
      all &= l;
      any |= l;
      if (n <= kMaxNamedSubsets)
        name += (name.size() > 1 ? "," : "") + automaton.state_label(x) + label_text(l, model.class_names);
    }
    result.offsets.push_back(result.states.size());
    result.certain.push_back(all);
    result.possible.push_back(any & ~all);
    if (n <= kMaxNamedSubsets) names.push_back(name + "}");
  }
  result.diagnoser.set_state_names(std::move(names));
  result.diagnoser.set_name("diagnoser(" + automaton.name() + ")");
  return result;
}

nlohmann::json stats_json(const DiagnoserResult& result) {
  std::size_t count[3] = {0, 0, 0};
  for (StateId x = 0; x < result.diagnoser.num_states(); ++x)
    ++count[static_cast<int>(result.diagnosis(x))];
  return {{"states", result.diagnoser.num_states()},
          {"transitions", result.diagnoser.num_transitions()},
          {"labelled_states", result.labelled_states},
          {"classes", result.class_names},
          {"normal", count[0]},
          {"faulty", count[1]},
          {"uncertain", count[2]}};
}

nlohmann::json to_json(const DiagnoserResult& result) {
  nlohmann::json report = stats_json(result);
  nlohmann::json states = nlohmann::json::array();
  for (StateId x = 0; x < result.diagnoser.num_states(); ++x) {
    nlohmann::json pairs = nlohmann::json::array();
    for (std::uint64_t i = result.offsets[x]; i < result.offsets[x + 1]; ++i)
      pairs.push_back({result.input_states[result.states[i]],
                       class_list(result.labels[i], result.class_names)});
    states.push_back({{"name", result.diagnoser.state_label(x)},
                      {"diagnosis", diagnosis_name(result.diagnosis(x))},
                      {"certain", class_list(result.certain[x], result.class_names)},
                      {"possible", class_list(result.possible[x], result.class_names)},
                      {"pairs", std::move(pairs)}});
  }
  report["diagnoser_states"] = std::move(states);
  return report;
}

}  // namespace des
