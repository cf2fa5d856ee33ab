// Diagnosability and the diagnoser: the verifier against the definition of Sampath et al.
// 1995 checked on bounded runs, its witnesses replayed, the diagnoser against a subset
// construction of sets of (state, label) pairs written here, textbook systems, the
// assumptions reported, and the refusals.

#include <catch2/catch.hpp>

#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "build_automaton.h"
#include "des/checks/check_property.h"
#include "des/checks/diagnosability.h"
#include "des/checks/diagnoser.h"
#include "des/support/error.h"
#include "random_automata.h"

using namespace des;

namespace {

// The events named in `hidden` made unobservable.
Automaton hide(Automaton a, const std::set<std::string>& hidden) {
  for (EventId e = 0; e < a.alphabet().size(); ++e)
    if (hidden.count(a.alphabet()[e].name)) a.alphabet()[e].observable = false;
  return a;
}

FaultModel model_of(const Automaton& a, const std::vector<FaultClass>& classes) {
  return fault_model(a, classes, {}, "fault");
}

// --- the definition on bounded runs, without the verifier ---------------------------

// Sets of states as bit masks (at most 32 states).
using States = std::uint32_t;

// The states of fault-free runs that are observed as the runs so far, closed under the
// unobservable events that are not faults of the class: the normal look-alikes.
States close_normal(const Automaton& a, const FaultModel& m, std::uint32_t bit, States set) {
  for (bool grown = true; grown;) {
    grown = false;
    for (StateId s = 0; s < a.num_states(); ++s)
      if (set & (1u << s))
        for (const Transition& t : a.transitions_from(s))
          if (!m.observable[t.event] && !(m.fault_mask[t.event] & bit) && !(set & (1u << t.target))) {
            set |= 1u << t.target;
            grown = true;
          }
  }
  return set;
}

// Whether some run s t, s ending in the first fault of the class and |t| = bound, has a
// fault-free run w with P(w) = P(st): the definition fails at n = bound. Depth first over
// (state, fault seen, look-alike states, events of t still due).
bool fails_at(const Automaton& a, const FaultModel& m, std::uint32_t bit, std::size_t bound) {
  States initial = 0;
  for (StateId s : a.initial_states()) initial |= 1u << s;
  initial = close_normal(a, m, bit, initial);
  using Item = std::tuple<StateId, bool, States, std::size_t>;
  std::set<Item> seen;
  std::vector<Item> stack;
  for (StateId s : a.initial_states()) stack.emplace_back(s, false, initial, bound);
  while (!stack.empty()) {
    const Item item = stack.back();
    stack.pop_back();
    const auto [x, faulty, look_alikes, due] = item;
    if (look_alikes == 0) continue;
    if (faulty && due == 0) return true;
    if (!seen.insert(item).second) continue;
    for (const Transition& t : a.transitions_from(x)) {
      States next = look_alikes;
      if (m.observable[t.event]) {
        next = 0;
        for (StateId s = 0; s < a.num_states(); ++s)
          if (look_alikes & (1u << s))
            for (const Transition& u : a.transitions_from(s))
              if (u.event == t.event) next |= 1u << u.target;
        next = close_normal(a, m, bit, next);
      }
      const bool fault = (m.fault_mask[t.event] & bit) != 0;
      stack.emplace_back(t.target, faulty || fault, next, faulty ? due - 1 : due);
    }
  }
  return false;
}

// Beyond n 2^n events after the fault a (state, look-alikes) repeats, so a failure at
// that bound is a failure at every bound: not diagnosable.
bool diagnosable_by_definition(const Automaton& a, const FaultModel& m, std::uint32_t bit) {
  const std::size_t bound = std::size_t{a.num_states()} * (std::size_t{1} << a.num_states()) + 1;
  return !fails_at(a, m, bit, bound);
}

std::vector<std::string> observed(const Automaton& a, const FaultModel& m,
                                  const std::vector<std::string>& word) {
  std::vector<std::string> projection;
  for (const std::string& name : word)
    if (m.observable[a.alphabet().find(name)]) projection.push_back(name);
  return projection;
}

std::vector<std::string> pumped(const Lasso& lasso, int times) {
  std::vector<std::string> word = lasso.prefix;
  for (int i = 0; i < times; ++i) word.insert(word.end(), lasso.cycle.begin(), lasso.cycle.end());
  return word;
}

bool has_fault(const Automaton& a, const FaultModel& m, std::uint32_t bit,
               const std::vector<std::string>& word) {
  for (const std::string& name : word)
    if (m.fault_mask[a.alphabet().find(name)] & bit) return true;
  return false;
}

// The witness of a failing class, replayed: both runs in the language with their cycles
// repeated, the first faulty, the second not, and both observed the same.
void check_witness(const Automaton& a, const FaultModel& m, std::uint32_t bit, const ClassDiagnosis& c) {
  REQUIRE_FALSE(c.faulty.cycle.empty());
  CHECK(has_fault(a, m, bit, c.faulty.prefix));
  CHECK(observed(a, m, c.faulty.prefix) == c.observation.prefix);
  CHECK(observed(a, m, c.normal.prefix) == c.observation.prefix);
  CHECK(observed(a, m, c.faulty.cycle) == c.observation.cycle);
  CHECK(observed(a, m, c.normal.cycle) == c.observation.cycle);
  CHECK(c.unobservable_cycle == c.observation.cycle.empty());
  for (int times : {0, 1, 2, 3}) {
    CHECK(test::in_closed(a, pumped(c.faulty, times)));
    CHECK(test::in_closed(a, pumped(c.normal, times)));
    CHECK_FALSE(has_fault(a, m, bit, pumped(c.normal, times)));
  }
}

// --- the diagnoser by sets of (state, label) pairs, written here --------------------

using Pairs = std::set<std::pair<StateId, std::uint32_t>>;

Pairs unobservable_reach(const Automaton& a, const FaultModel& m, Pairs pairs) {
  std::vector<std::pair<StateId, std::uint32_t>> stack(pairs.begin(), pairs.end());
  while (!stack.empty()) {
    const auto [x, label] = stack.back();
    stack.pop_back();
    for (const Transition& t : a.transitions_from(x))
      if (!m.observable[t.event]) {
        const std::pair<StateId, std::uint32_t> next{t.target, label | m.fault_mask[t.event]};
        if (pairs.insert(next).second) stack.push_back(next);
      }
  }
  return pairs;
}

Pairs members(const DiagnoserResult& d, StateId x) {
  Pairs pairs;
  for (std::uint64_t i = d.offsets[x]; i < d.offsets[x + 1]; ++i) pairs.emplace(d.states[i], d.labels[i]);
  return pairs;
}

void check_diagnoser(const Automaton& a, const FaultModel& m, const DiagnoserResult& d) {
  if (a.initial_states().empty()) {
    CHECK(d.diagnoser.num_states() == 0);
    return;
  }
  Pairs start;
  for (StateId s : a.initial_states()) start.emplace(s, 0);
  std::map<Pairs, StateId> found{{unobservable_reach(a, m, start), 0}};
  std::vector<Pairs> queue{found.begin()->first};
  REQUIRE(d.diagnoser.initial_state() == 0);
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Pairs current = queue[head];
    const StateId x = found.at(current);
    REQUIRE(members(d, x) == current);
    std::uint32_t all = ~0u, any = 0;
    for (const auto& pair : current) {
      all &= pair.second;
      any |= pair.second;
    }
    bool marked = false;
    for (const auto& pair : current) marked = marked || a.is_marked(pair.first);
    CHECK(d.diagnoser.is_marked(x) == marked);
    CHECK(d.certain[x] == all);
    CHECK(d.possible[x] == (any & ~all));
    for (EventId e = 0; e < a.alphabet().size(); ++e) {
      if (!m.observable[e]) continue;
      Pairs next;
      for (const auto& [s, label] : current)
        for (const Transition& t : a.transitions_from(s))
          if (t.event == e) next.emplace(t.target, label);
      next = unobservable_reach(a, m, next);
      const EventId de = d.diagnoser.alphabet().find(a.alphabet()[e].name);
      REQUIRE(de != Alphabet::kNoEvent);
      const StateId y = d.diagnoser.successor(x, de);
      if (next.empty()) {
        CHECK(y == kNoState);
        continue;
      }
      REQUIRE(y != kNoState);
      const auto [at, fresh] = found.emplace(next, y);
      CHECK(at->second == y);
      if (fresh) queue.push_back(next);
    }
  }
  CHECK(found.size() == d.diagnoser.num_states());
  CHECK(d.diagnoser.is_deterministic());
}

// Random automata over two fault events and three others, some unobservable.
struct Instance {
  Automaton automaton;
  std::vector<FaultClass> classes;
};

Instance random_instance(std::mt19937_64& rng, int round) {
  test::RandomAutomatonOptions options;
  options.states = static_cast<StateId>(2 + test::random_below(rng, 4));
  options.event_names = {"f0", "f1", "a", "b", "c"};
  options.density = 0.35 + 0.1 * static_cast<double>(test::random_below(rng, 4));
  options.observable_probability = 0.7;
  options.deterministic = round % 3 != 0;
  options.initial_states = 2;
  Automaton a = hide(test::random_automaton(rng, options), {"f0", "f1"});
  std::vector<FaultClass> classes;
  if (round % 2 == 0)
    classes = {{"A", {"f0"}}, {"B", {"f1"}}};
  else
    classes = {{"", {"f0", "f1"}}};
  return {std::move(a), std::move(classes)};
}

}  // namespace

TEST_CASE("the verifier agrees with the definition on bounded runs, witnesses replay") {
  std::mt19937_64 rng(20260101);
  int failing = 0, holding = 0;
  for (int round = 0; round < 1000; ++round) {
    const Instance instance = random_instance(rng, round);
    const Automaton& a = instance.automaton;
    const FaultModel m = model_of(a, instance.classes);
    const DiagnosabilityResult result = diagnosability(a, m);
    REQUIRE(result.classes.size() == instance.classes.size());
    for (std::size_t i = 0; i < result.classes.size(); ++i) {
      INFO("round " << round << ", class " << result.classes[i].name);
      const auto bit = std::uint32_t{1} << i;
      const ClassDiagnosis& c = result.classes[i];
      CHECK(c.diagnosable == diagnosable_by_definition(a, m, bit));
      if (c.diagnosable) {
        ++holding;
      } else {
        ++failing;
        check_witness(a, m, bit, c);
      }
    }
  }
  // Both verdicts occur often enough for the agreement to mean something.
  CHECK(failing > 100);
  CHECK(holding > 100);
}

TEST_CASE("the diagnoser is the subset construction of (state, label) pairs") {
  std::mt19937_64 rng(7);
  for (int round = 0; round < 300; ++round) {
    INFO("round " << round);
    const Instance instance = random_instance(rng, round);
    DiagnoserRequest request;
    request.automaton = &instance.automaton;
    request.faults = instance.classes;
    const DiagnoserResult d = build_diagnoser(request);
    check_diagnoser(instance.automaton, model_of(instance.automaton, instance.classes), d);
  }
}

// The two situations the definition of Sampath et al. 1995 tells apart, which Cassandras &
// Lafortune (2nd ed., 2.5.3) discuss with diagnosers, in their smallest form (written
// here, not copied from a figure): after the unobservable fault f the system executes a
// and then repeats b, as the fault-free system does after a, so no observation ever tells
// them apart (the diagnoser's uncertain cycle, Sampath et al.'s indeterminate cycle); or
// it repeats c, which only the faulty system does.
TEST_CASE("textbook systems: a fault hidden behind normal behaviour, and one revealed") {
  const Automaton hidden =
      hide(test::build("hidden", 4, {{0, "f", 1}, {1, "a", 2}, {2, "b", 2}, {0, "a", 3}, {3, "b", 3}}, {}), {"f"});
  const FaultModel m = model_of(hidden, {{"", {"f"}}});
  DiagnosabilityResult result = diagnosability(hidden, m);
  REQUIRE(result.classes.size() == 1);
  const ClassDiagnosis& c = result.classes[0];
  CHECK(c.name == "F");
  CHECK_FALSE(c.diagnosable);
  CHECK(c.faulty.prefix == std::vector<std::string>{"f", "a"});
  CHECK(c.faulty.cycle == std::vector<std::string>{"b"});
  CHECK(c.normal.prefix == std::vector<std::string>{"a"});
  CHECK(c.normal.cycle == std::vector<std::string>{"b"});
  CHECK_FALSE(c.unobservable_cycle);
  CHECK(result.live);
  CHECK_FALSE(result.unobservable_cycle);
  // The diagnoser's indeterminate cycle: an uncertain state that b repeats.
  DiagnoserRequest request;
  request.automaton = &hidden;
  request.faults = {{"", {"f"}}};
  DiagnoserResult d = build_diagnoser(request);
  CHECK(d.diagnoser.state_names() == std::vector<std::string>{"{0N,1F}", "{2F,3N}"});
  CHECK(d.diagnosis(1) == Diagnosis::uncertain);
  CHECK(d.diagnoser.successor(1, d.diagnoser.alphabet().find("b")) == 1);

  const Automaton revealed =
      hide(test::build("revealed", 4, {{0, "f", 1}, {1, "a", 2}, {2, "c", 2}, {0, "a", 3}, {3, "b", 3}}, {}), {"f"});
  result = diagnosability(revealed, model_of(revealed, {{"", {"f"}}}));
  CHECK(result.holds());
  request.automaton = &revealed;
  d = build_diagnoser(request);
  CHECK(d.diagnoser.state_names() == std::vector<std::string>{"{0N,1F}", "{2F,3N}", "{2F}", "{3N}"});
  CHECK(d.diagnosis(2) == Diagnosis::faulty);
  CHECK(d.diagnosis(3) == Diagnosis::normal);
  const nlohmann::json stats = stats_json(d);
  CHECK(stats["normal"] == 1);
  CHECK(stats["faulty"] == 1);
  CHECK(stats["uncertain"] == 2);
}

// Sampath et al. 1995's failure types: diagnosability per class, one failing and one not.
TEST_CASE("fault classes are decided one by one, faults of the others being unobservable events") {
  const Automaton g = hide(test::build("types", 6,
                                       {{0, "f1", 1}, {1, "a", 2}, {2, "c", 2},
                                        {0, "f2", 3}, {3, "a", 4}, {4, "b", 4},
                                        {0, "a", 5}, {5, "b", 5}},
                                       {}),
                           {"f1", "f2"});
  const std::vector<FaultClass> classes{{"F1", {"f1"}}, {"F2", {"f2"}}};
  const DiagnosabilityResult result = diagnosability(g, model_of(g, classes));
  REQUIRE(result.classes.size() == 2);
  CHECK(result.classes[0].diagnosable);
  CHECK_FALSE(result.classes[1].diagnosable);
  CHECK(result.classes[1].faulty.prefix == std::vector<std::string>{"f2", "a"});
  // One class of both faults is not diagnosable either: f2 stays hidden.
  CHECK_FALSE(diagnosability(g, model_of(g, {{"", {"f1", "f2"}}})).holds());

  DiagnoserRequest request;
  request.automaton = &g;
  request.faults = classes;
  const DiagnoserResult d = build_diagnoser(request);
  CHECK(d.diagnoser.state_names()[0] == "{0N,1F1,3F2}");
  const nlohmann::json report = to_json(d);
  CHECK(report["classes"] == nlohmann::json{"F1", "F2"});
  CHECK(report["diagnoser_states"][0]["possible"] == nlohmann::json{"F1", "F2"});
  CHECK(report["diagnoser_states"][0]["pairs"][1] == nlohmann::json{"1", {"F1"}});
}

TEST_CASE("the assumptions are reported, not required") {
  // A fault after which the system stops: no continuation is long, so it is
  // diagnosable by the definition, and the language is not live.
  const Automaton stops = hide(test::build("stops", 2, {{0, "f", 1}, {0, "a", 0}}, {}), {"f"});
  DiagnosabilityResult result = diagnosability(stops, model_of(stops, {{"", {"f"}}}));
  CHECK(result.holds());
  CHECK_FALSE(result.live);
  CHECK(result.dead_end == std::vector<std::string>{"f"});
  CHECK(to_json(result)["dead_end"] == nlohmann::json{"f"});
  // A fault followed by a cycle of unobservable events: never observed again.
  const Automaton silent =
      hide(test::build("silent", 2, {{0, "f", 1}, {1, "u", 1}, {0, "a", 0}}, {}), {"f", "u"});
  result = diagnosability(silent, model_of(silent, {{"", {"f"}}}));
  REQUIRE_FALSE(result.holds());
  CHECK(result.live);
  CHECK(result.unobservable_cycle);
  CHECK(result.classes[0].unobservable_cycle);
  CHECK(result.classes[0].faulty.cycle == std::vector<std::string>{"u"});
  CHECK(result.classes[0].normal.cycle.empty());
  CHECK(to_json(result)["classes"][0]["reason"] == "unobservable cycle");
  // A fault-free unobservable cycle while the faulty run waits is no witness: the faulty
  // run must move in the cycle.
  const Automaton waits =
      hide(test::build("waits", 3, {{0, "f", 1}, {1, "a", 1}, {0, "u", 2}, {2, "u", 2}, {2, "b", 2}}, {}),
           {"f", "u"});
  CHECK(diagnosability(waits, model_of(waits, {{"", {"f"}}})).holds());
}

TEST_CASE("check_property decides diagnosable and reports every class") {
  const Automaton g = hide(test::build("types", 6,
                                       {{0, "f1", 1}, {1, "a", 2}, {2, "c", 2},
                                        {0, "f2", 3}, {3, "a", 4}, {4, "b", 4},
                                        {0, "a", 5}, {5, "b", 5}},
                                       {}),
                           {"f1", "f2"});
  CheckRequest request;
  request.property = Property::diagnosable;
  request.inputs = {&g};
  request.faults = parse_fault_classes({"F1=f1", "F2=f2"}, "--fault");
  CheckResult result = check_property(request);
  nlohmann::json line = to_json(result);
  CHECK(line["property"] == "diagnosable");
  CHECK(line["holds"] == false);
  CHECK(line["witness"] == nlohmann::json{"f2", "a", "b"});
  CHECK(line["look_alike"] == nlohmann::json{"a", "b"});
  CHECK(line["classes"][0]["diagnosable"] == true);
  CHECK(line["classes"][1]["diagnosable"] == false);
  CHECK(line["classes"][1]["observation"] == nlohmann::json{{"prefix", {"a"}}, {"cycle", {"b"}}});
  CHECK_THAT(failure_message(result), Catch::StartsWith("diagnosable: does not hold: after a fault of class 'F2'"));
  // With c unobservable too, F1 fails as well (silently), and both are named.
  request.events.observable = std::vector<std::string>{"a", "b"};
  result = check_property(request);
  CHECK_THAT(result.verdict.explanation, Catch::Contains("besides: 'F2'"));
  request.faults = parse_fault_classes({"F1=f1"}, "--fault");
  request.events.observable.reset();
  line = to_json(check_property(request));
  CHECK(line["holds"] == true);
  CHECK(line["classes"].size() == 1);
  CHECK(line.contains("live"));
  CHECK_FALSE(line.contains("witness"));
  CHECK(parse_property("diagnosable", "check") == Property::diagnosable);
}

TEST_CASE("fault classes: parsing, and the refusals naming the list") {
  const std::vector<FaultClass> parsed = parse_fault_classes({"A=f1,f2", "f3"}, "--fault");
  REQUIRE(parsed.size() == 2);
  CHECK(parsed[0].name == "A");
  CHECK(parsed[0].events == std::vector<std::string>{"f1", "f2"});
  CHECK(parsed[1].name.empty());
  CHECK(parsed[1].events == std::vector<std::string>{"f3"});
  CHECK_THROWS_WITH(parse_fault_classes({"A="}, "--fault"), Catch::Contains("names no fault event"));
  CHECK_THROWS_WITH(parse_fault_classes({"=f"}, "--fault"), Catch::Contains("empty name"));
  CHECK_THROWS_WITH(parse_fault_classes({"N=f"}, "--fault"), Catch::Contains("'N'"));

  const Automaton g = hide(test::build("g", 2, {{0, "f", 1}, {0, "g", 1}, {1, "a", 0}}, {}), {"f", "g"});
  CHECK_THROWS_AS(fault_model(g, {{"", {"zz"}}}, {}, "--fault"), InputError);
  CHECK_THROWS_WITH(fault_model(g, {{"", {"zz"}}}, {}, "--fault"), Catch::Contains("event 'zz' occurs in no input"));
  CHECK_THROWS_WITH(fault_model(g, {{"", {"a"}}}, {}, "--fault"), Catch::Contains("fault event 'a' is observable"));
  EventOverrides observe_f;
  observe_f.observable = std::vector<std::string>{"a", "f"};
  CHECK_THROWS_WITH(fault_model(g, {{"", {"f"}}}, observe_f, "--fault"), Catch::Contains("'f' is observable"));
  CHECK_THROWS_WITH(fault_model(g, {{"A", {"f"}}, {"A", {"g"}}}, {}, "--fault"), Catch::Contains("given twice"));
  CHECK_THROWS_WITH(fault_model(g, {}, {}, "--fault"), Catch::Contains("no fault class"));
  const FaultModel two = fault_model(g, {{"", {"f"}}, {"", {"g"}}}, {}, "--fault");
  CHECK(two.class_names == std::vector<std::string>{"F1", "F2"});
  try {
    fault_model(g, {{"", {"zz"}}}, {}, "--fault");
  } catch (const InputError& e) {
    CHECK(e.file() == "--fault");
  }
}

TEST_CASE("max_states bounds the verifier and the diagnoser") {
  const Automaton g =
      hide(test::build("g", 4, {{0, "f", 1}, {1, "a", 2}, {2, "b", 2}, {0, "a", 3}, {3, "b", 3}}, {}), {"f"});
  const FaultModel m = model_of(g, {{"", {"f"}}});
  CHECK_THROWS_AS(diagnosability(g, m, 2), ResourceLimit);
  CHECK_NOTHROW(diagnosability(g, m, 100));
  DiagnoserRequest request;
  request.automaton = &g;
  request.faults = {{"", {"f"}}};
  request.max_states = 1;
  CHECK_THROWS_AS(build_diagnoser(request), ResourceLimit);
}
