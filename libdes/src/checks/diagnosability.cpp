// Diagnosability per fault class by the verifier of Yoo & Lafortune 2002: the pairs (x1,
// label, x2) of a run that may have the class's faults and a run that has none, explored
// breadth-first, and their strongly connected components for an indeterminate cycle.
// O(n^2 m) time and O(n^2) pairs per class in the worst case.

#include "des/checks/diagnosability.h"

#include <algorithm>
#include <utility>

#include "des/operations/strongly_connected.h"
#include "des/support/error.h"
#include "des/support/hash_mix.h"
#include "des/support/id_index.h"

namespace des {

namespace {

using detail::IdIndex;

constexpr std::size_t kMaxClasses = 32;
constexpr const char* kReservedInNames = ",+={}";

std::vector<std::string> split_events(const std::string& text) {
  std::vector<std::string> events;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    std::size_t end = text.find(',', begin);
    if (end == std::string::npos) end = text.size();
    if (end > begin) events.push_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
  return events;
}

// Diagnoser states are named "{1N,3F}" after their pairs, so a class name must not be
// "N" nor contain what separates the pairs.
void require_class_name(const std::string& name, const std::string& source) {
  if (name.empty()) throw InputError(source, "", "a fault class has an empty name");
  if (name == "N" || name.find_first_of(kReservedInNames) != std::string::npos)
    throw InputError(source, "", "fault class name '" + name + "' is N or contains one of " +
                                     kReservedInNames);
}

// Which run of a verifier pair moves: both on an observable event, the first or the
// second alone on an unobservable one.
enum Move : std::uint8_t { kBoth, kFirst, kSecond };

struct Pair {
  StateId first, second;
  std::uint32_t faulty;  // 1 once the first run has had a fault of the class
};

// The verifier of one class, its reachable pairs numbered breadth-first, each with the
// move that first reached it, so that a pair's path back to an initial pair is the
// shortest.
class Verifier {
 public:
  static constexpr std::uint32_t kNone = static_cast<std::uint32_t>(-1);

  Verifier(const Automaton& automaton, const FaultModel& model, std::uint32_t fault_bit)
      : automaton_(automaton), model_(model), bit_(fault_bit) {}

  // Calls visit(event, move, target pair) for every move of `p`. The second run never
  // takes a fault of the class; no fault is observable, so joint moves keep the label.
  template <class Visit>
  void for_each_move(const Pair& p, const Visit& visit) const {
    const TransitionRange from1 = automaton_.transitions_from(p.first);
    const TransitionRange from2 = automaton_.transitions_from(p.second);
    for (const Transition& t : from1)
      if (!model_.observable[t.event])
        visit(t.event, kFirst,
              Pair{t.target, p.second, p.faulty | ((model_.fault_mask[t.event] & bit_) ? 1u : 0u)});
    for (const Transition& t : from2)
      if (!model_.observable[t.event] && !(model_.fault_mask[t.event] & bit_))
        visit(t.event, kSecond, Pair{p.first, t.target, p.faulty});
    const Transition* i = from1.begin();
    const Transition* j = from2.begin();
    while (i != from1.end() && j != from2.end()) {
      if (i->event != j->event) {
        (i->event < j->event ? i : j)++;
        continue;
      }
      const EventId e = i->event;
      const Transition* i_end = i;
      while (i_end != from1.end() && i_end->event == e) ++i_end;
      const Transition* j_end = j;
      while (j_end != from2.end() && j_end->event == e) ++j_end;
      if (model_.observable[e])
        for (const Transition* a = i; a != i_end; ++a)
          for (const Transition* b = j; b != j_end; ++b)
            visit(e, kBoth, Pair{a->target, b->target, p.faulty});
      i = i_end;
      j = j_end;
    }
  }

  std::uint32_t find(const Pair& p) const {
    return index_.find(hash(p), [&](std::uint32_t id) { return same(pairs_[id], p); });
  }

  // The id of `p`, recording it (reached from `parent` by `event`, `move`) when new.
  std::pair<std::uint32_t, bool> insert(const Pair& p, std::uint32_t parent, EventId event, Move move) {
    const auto id = static_cast<std::uint32_t>(pairs_.size());
    const auto [at, fresh] =
        index_.insert(hash(p), id, [&](std::uint32_t other) { return same(pairs_[other], p); });
    if (fresh) {
      pairs_.push_back(p);
      parent_.push_back(parent);
      event_.push_back(event);
      move_.push_back(move);
    }
    return {at, fresh};
  }

  const std::vector<Pair>& pairs() const { return pairs_; }
  std::uint32_t parent(std::uint32_t id) const { return parent_[id]; }
  EventId event(std::uint32_t id) const { return event_[id]; }
  Move move(std::uint32_t id) const { return move_[id]; }

 private:
  static std::uint64_t hash(const Pair& p) {
    return detail::mix64(detail::mix64(detail::kHashSeed + p.first) +
                         ((std::uint64_t{p.second} << 1) | p.faulty));
  }
  static bool same(const Pair& a, const Pair& b) {
    return a.first == b.first && a.second == b.second && a.faulty == b.faulty;
  }

  const Automaton& automaton_;
  const FaultModel& model_;
  std::uint32_t bit_;
  IdIndex index_;
  std::vector<Pair> pairs_;
  std::vector<std::uint32_t> parent_;
  std::vector<EventId> event_;
  std::vector<Move> move_;
};

struct Step {
  EventId event;
  Move move;
};

// Splits a path of the verifier into the strings of its two runs and their projection.
void add_steps(const Automaton& automaton, const std::vector<Step>& steps,
               std::vector<std::string>& faulty, std::vector<std::string>& normal,
               std::vector<std::string>& observation) {
  for (const Step& s : steps) {
    const std::string& name = automaton.alphabet()[s.event].name;
    if (s.move != kSecond) faulty.push_back(name);
    if (s.move != kFirst) normal.push_back(name);
    if (s.move == kBoth) observation.push_back(name);
  }
}

// The class's verdict: the verifier explored, the pairs whose first run is faulty joined
// by an automaton of their moves (event 0: the first run moves, 1: only the second), and
// a cycle sought in one of its components through a move of the first run.
ClassDiagnosis diagnose_class(const Automaton& automaton, const FaultModel& model,
                              std::size_t class_index, std::size_t max_states) {
  ClassDiagnosis diagnosis;
  diagnosis.name = model.class_names[class_index];
  const auto bit = std::uint32_t{1} << class_index;
  for (EventId e = 0; e < automaton.alphabet().size(); ++e)
    if (model.fault_mask[e] & bit) diagnosis.faults.push_back(automaton.alphabet()[e].name);

  Verifier verifier(automaton, model, bit);
  AutomatonBuilder moves("verifier", Alphabet({Event{"first"}, Event{"second"}}));
  const auto bounded = [&](std::size_t count) {
    if (max_states != 0 && count > max_states)
      throw ResourceLimit("diagnosable: the verifier of class '" + diagnosis.name + "' exceeds " +
                          std::to_string(max_states) + " states");
  };
  for (StateId x : automaton.initial_states())
    for (StateId y : automaton.initial_states()) {
      verifier.insert({x, y, 0}, Verifier::kNone, 0, kBoth);
      bounded(verifier.pairs().size());
    }
  for (std::uint32_t id = 0; id < verifier.pairs().size(); ++id) {
    const Pair p = verifier.pairs()[id];
    verifier.for_each_move(p, [&](EventId e, Move move, const Pair& q) {
      const std::uint32_t target = verifier.insert(q, id, e, move).first;
      bounded(verifier.pairs().size());
      if (p.faulty) moves.add_transition(id, move == kSecond ? 1 : 0, target);
    });
  }
  const auto count = static_cast<std::uint32_t>(verifier.pairs().size());
  diagnosis.verifier_states = count;
  moves.add_states(count);
  const Automaton graph = std::move(moves).build();
  const StronglyConnectedComponents scc = strongly_connected_components(graph);

  // The first pair in breadth-first order on such a cycle gives a short prefix.
  std::uint32_t from = Verifier::kNone, to = Verifier::kNone;
  for (std::uint32_t u = 0; u < count && from == Verifier::kNone; ++u)
    for (const Transition& t : graph.transitions_from(u))
      if (t.event == 0 && scc.component[t.target] == scc.component[u]) {
        from = u;
        to = t.target;
        break;
      }
  if (from == Verifier::kNone) return diagnosis;
  diagnosis.diagnosable = false;

  std::vector<Step> prefix;
  for (std::uint32_t id = from; verifier.parent(id) != Verifier::kNone; id = verifier.parent(id))
    prefix.push_back({verifier.event(id), verifier.move(id)});
  std::reverse(prefix.begin(), prefix.end());

  // The cycle: the first run's move from -> to, then a shortest path back within the
  // component.
  std::vector<Step> cycle;
  bool closed = false;
  verifier.for_each_move(verifier.pairs()[from], [&](EventId e, Move move, const Pair& q) {
    if (!closed && move != kSecond && verifier.find(q) == to) {
      cycle.push_back({e, move});
      closed = true;
    }
  });
  const std::size_t component = scc.component[from];
  std::vector<std::uint32_t> back(count, Verifier::kNone);
  std::vector<Step> via(count);
  std::vector<std::uint32_t> queue{to};
  back[to] = to;
  for (std::size_t head = 0; head < queue.size() && back[from] == Verifier::kNone; ++head) {
    const std::uint32_t u = queue[head];
    verifier.for_each_move(verifier.pairs()[u], [&](EventId e, Move move, const Pair& q) {
      const std::uint32_t v = verifier.find(q);
      if (back[v] != Verifier::kNone || scc.component[v] != component) return;
      back[v] = u;
      via[v] = {e, move};
      queue.push_back(v);
    });
  }
  std::vector<Step> return_path;
  for (std::uint32_t id = from; id != to; id = back[id]) return_path.push_back(via[id]);
  cycle.insert(cycle.end(), return_path.rbegin(), return_path.rend());

  add_steps(automaton, prefix, diagnosis.faulty.prefix, diagnosis.normal.prefix,
            diagnosis.observation.prefix);
  add_steps(automaton, cycle, diagnosis.faulty.cycle, diagnosis.normal.cycle,
            diagnosis.observation.cycle);
  diagnosis.unobservable_cycle = diagnosis.observation.cycle.empty();
  return diagnosis;
}

// Sampath et al.'s two assumptions on the accessible part: a breadth-first search for
// the shortest string to a state without transitions, and the components of the
// unobservable moves for a cycle.
void check_assumptions(const Automaton& automaton, const FaultModel& model,
                       DiagnosabilityResult& result) {
  const StateId n = automaton.num_states();
  std::vector<StateId> parent(n, kNoState);
  std::vector<EventId> via(n, 0);
  std::vector<StateId> queue;
  for (StateId s : automaton.initial_states())
    if (parent[s] == kNoState) {
      parent[s] = s;
      queue.push_back(s);
    }
  AutomatonBuilder silent("unobservable", automaton.alphabet());
  StateId dead = kNoState;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const StateId s = queue[head];
    if (automaton.transitions_from(s).empty() && dead == kNoState) dead = s;
    for (const Transition& t : automaton.transitions_from(s)) {
      if (!model.observable[t.event]) silent.add_transition(s, t.event, t.target);
      if (parent[t.target] != kNoState) continue;
      parent[t.target] = s;
      via[t.target] = t.event;
      queue.push_back(t.target);
    }
  }
  if (dead != kNoState) {
    result.live = false;
    for (StateId s = dead; parent[s] != s; s = parent[s])
      result.dead_end.push_back(automaton.alphabet()[via[s]].name);
    std::reverse(result.dead_end.begin(), result.dead_end.end());
  }
  silent.add_states(n);
  const Automaton graph = std::move(silent).build();
  const StronglyConnectedComponents scc = strongly_connected_components(graph);
  for (StateId s = 0; s < n && !result.unobservable_cycle; ++s)
    for (const Transition& t : graph.transitions_from(s))
      if (scc.component[t.target] == scc.component[s]) result.unobservable_cycle = true;
}

nlohmann::json lasso_json(const Lasso& lasso) {
  return {{"prefix", lasso.prefix}, {"cycle", lasso.cycle}};
}

}  // namespace

std::vector<FaultClass> parse_fault_classes(const std::vector<std::string>& values,
                                            const std::string& source) {
  std::vector<FaultClass> classes;
  for (const std::string& value : values) {
    FaultClass fault;
    const std::size_t equals = value.find('=');
    if (equals != std::string::npos) {
      fault.name = value.substr(0, equals);
      require_class_name(fault.name, source);
    }
    fault.events = split_events(equals == std::string::npos ? value : value.substr(equals + 1));
    if (fault.events.empty()) throw InputError(source, "", "'" + value + "' names no fault event");
    classes.push_back(std::move(fault));
  }
  return classes;
}

FaultModel fault_model(const Automaton& automaton, const std::vector<FaultClass>& classes,
                       const EventOverrides& events, const std::string& fault_source) {
  if (classes.empty()) throw InputError(fault_source, "", "no fault class given");
  if (classes.size() > kMaxClasses)
    throw InputError(fault_source, "", std::to_string(classes.size()) +
                                           " fault classes given; at most 32 are supported");
  Alphabet alphabet = automaton.alphabet();
  if (events.observable) set_observable(alphabet, *events.observable, events.observable_source);
  FaultModel model;
  model.fault_mask.assign(alphabet.size(), 0);
  for (const Event& e : alphabet) model.observable.push_back(e.observable ? 1 : 0);
  for (std::size_t i = 0; i < classes.size(); ++i) {
    std::string name = classes[i].name;
    if (name.empty()) name = classes.size() == 1 ? "F" : "F" + std::to_string(i + 1);
    require_class_name(name, fault_source);
    if (std::find(model.class_names.begin(), model.class_names.end(), name) != model.class_names.end())
      throw InputError(fault_source, "", "fault class '" + name + "' is given twice");
    if (classes[i].events.empty())
      throw InputError(fault_source, "", "fault class '" + name + "' has no events");
    for (const std::string& event : classes[i].events) {
      const EventId id = alphabet.find(event);
      if (id == Alphabet::kNoEvent)
        throw InputError(fault_source, "", "event '" + event + "' occurs in no input");
      if (alphabet[id].observable)
        throw InputError(fault_source, "",
                         "fault event '" + event + "' is observable, and a fault must not be "
                         "(declare it \"observable\": false or leave it out of " +
                             events.observable_source + ")");
      model.fault_mask[id] |= std::uint32_t{1} << i;
    }
    model.class_names.push_back(std::move(name));
  }
  return model;
}

bool DiagnosabilityResult::holds() const {
  return std::all_of(classes.begin(), classes.end(),
                     [](const ClassDiagnosis& c) { return c.diagnosable; });
}

DiagnosabilityResult diagnosability(const Automaton& automaton, const FaultModel& faults,
                                    std::size_t max_states) {
  DiagnosabilityResult result;
  check_assumptions(automaton, faults, result);
  for (std::size_t i = 0; i < faults.class_names.size(); ++i)
    result.classes.push_back(diagnose_class(automaton, faults, i, max_states));
  return result;
}

nlohmann::json to_json(const DiagnosabilityResult& result) {
  nlohmann::json classes = nlohmann::json::array();
  for (const ClassDiagnosis& c : result.classes) {
    nlohmann::json line = {{"name", c.name},
                           {"faults", c.faults},
                           {"diagnosable", c.diagnosable},
                           {"verifier_states", c.verifier_states}};
    if (!c.diagnosable) {
      line["reason"] = c.unobservable_cycle ? "unobservable cycle" : "indeterminate cycle";
      line["faulty"] = lasso_json(c.faulty);
      line["normal"] = lasso_json(c.normal);
      line["observation"] = lasso_json(c.observation);
    }
    classes.push_back(std::move(line));
  }
  nlohmann::json report = {{"classes", std::move(classes)},
                           {"live", result.live},
                           {"unobservable_cycle", result.unobservable_cycle}};
  if (!result.live) report["dead_end"] = result.dead_end;
  return report;
}

}  // namespace des
