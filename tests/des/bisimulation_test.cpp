#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <stdexcept>

#include "build_automaton.h"
#include "des/checks/bisimulation.h"
#include "des/checks/language.h"
#include "des/operations/minimize.h"
#include "des/operations/trim.h"
#include "random_automata.h"

using namespace des;

namespace {

/// The largest bisimulation on the states of `u`, by iterated removal: start from all
/// pairs that agree on marking and drop a pair while one side has a move, event matched
/// by name, that the other cannot answer inside the relation.
std::vector<std::vector<bool>> naive_bisimulation(const Automaton& u) {
  const StateId n = u.num_states();
  std::vector<std::vector<bool>> related(n, std::vector<bool>(n));
  for (StateId p = 0; p < n; ++p)
    for (StateId q = 0; q < n; ++q) related[p][q] = u.is_marked(p) == u.is_marked(q);
  auto answered = [&](StateId p, StateId q) {
    for (const Transition& move : u.transitions_from(p)) {
      bool found = false;
      for (const Transition& reply : u.transitions_from(q))
        found = found || (u.alphabet()[reply.event].name == u.alphabet()[move.event].name &&
                          related[move.target][reply.target]);
      if (!found) return false;
    }
    return true;
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (StateId p = 0; p < n; ++p)
      for (StateId q = 0; q < n; ++q)
        if (related[p][q] && (!answered(p, q) || !answered(q, p))) {
          related[p][q] = related[q][p] = false;
          changed = true;
        }
  }
  return related;
}

std::size_t count_classes(const std::vector<std::vector<bool>>& related) {
  std::size_t classes = 0;
  for (std::size_t p = 0; p < related.size(); ++p) {
    bool first = true;
    for (std::size_t q = 0; q < p && first; ++q) first = !related[p][q];
    classes += first ? 1 : 0;
  }
  return classes;
}

/// a's states then b's, events by name; initial states are not needed by the reference.
Automaton side_by_side(const Automaton& a, const Automaton& b) {
  AutomatonBuilder u("union");
  for (const Automaton* x : {&a, &b}) {
    const StateId shift = u.add_states(x->num_states());
    for (StateId s = 0; s < x->num_states(); ++s) {
      u.set_marked(shift + s, x->is_marked(s));
      for (const Transition& t : x->transitions_from(s))
        u.add_transition(shift + s, u.add_event(Event{x->alphabet()[t.event].name}),
                         shift + t.target);
    }
  }
  return std::move(u).build();
}

/// Every initial state of a related to one of b and vice versa, by the naive relation.
bool naive_bisimilar(const Automaton& a, const Automaton& b) {
  const auto related = naive_bisimulation(side_by_side(a, b));
  const StateId shift = a.num_states();
  auto covered = [&](StateId p, const std::vector<StateId>& others, StateId offset) {
    for (StateId q : others)
      if (related[p][q + offset]) return true;
    return false;
  };
  for (StateId p : a.initial_states())
    if (!covered(p, b.initial_states(), shift)) return false;
  for (StateId q : b.initial_states())
    if (!covered(q + shift, a.initial_states(), 0)) return false;
  return true;
}

/// An HML formula read back from its printed form, and evaluated state by state:
/// the reference against which the formulas of the library are checked.
struct Hml {
  enum class Kind { truth, falsity, marked, negation, conjunction, diamond, box } kind;
  std::string event;
  std::vector<Hml> operands;
};

class HmlParser {
 public:
  explicit HmlParser(std::string text) : text_(std::move(text)) {}

  Hml parse() {
    Hml f = conjunction();
    skip_spaces();
    if (at_ != text_.size()) throw std::runtime_error("trailing text in " + text_);
    return f;
  }

 private:
  void skip_spaces() {
    while (at_ < text_.size() && text_[at_] == ' ') ++at_;
  }
  bool take(const std::string& token) {
    skip_spaces();
    if (text_.compare(at_, token.size(), token) != 0) return false;
    at_ += token.size();
    return true;
  }
  Hml conjunction() {
    Hml first = unary();
    if (!take("&")) return first;
    Hml all{Hml::Kind::conjunction, {}, {std::move(first)}};
    do all.operands.push_back(unary());
    while (take("&"));
    return all;
  }
  std::string event(char close) {
    std::string name;
    if (take("\"")) {
      while (text_.at(at_) != '"') {
        if (text_[at_] == '\\') ++at_;
        name += text_.at(at_++);
      }
      ++at_;
    } else {
      while (text_.at(at_) != close) name += text_[at_++];
    }
    if (!take(std::string(1, close))) throw std::runtime_error("unclosed modality in " + text_);
    return name;
  }
  Hml unary() {
    if (take("!")) return {Hml::Kind::negation, {}, {unary()}};
    if (take("<")) {
      std::string name = event('>');
      return {Hml::Kind::diamond, name, {unary()}};
    }
    if (take("[")) {
      std::string name = event(']');
      return {Hml::Kind::box, name, {unary()}};
    }
    if (take("(")) {
      Hml inner = conjunction();
      if (!take(")")) throw std::runtime_error("unbalanced parentheses in " + text_);
      return inner;
    }
    if (take("true")) return {Hml::Kind::truth, {}, {}};
    if (take("false")) return {Hml::Kind::falsity, {}, {}};
    if (take("marked")) return {Hml::Kind::marked, {}, {}};
    throw std::runtime_error("unexpected text at " + std::to_string(at_) + " in " + text_);
  }

  std::string text_;
  std::size_t at_ = 0;
};

/// The states of `a` that satisfy `f`.
std::vector<bool> satisfying(const Automaton& a, const Hml& f) {
  const StateId n = a.num_states();
  std::vector<bool> result(n);
  switch (f.kind) {
    case Hml::Kind::truth:
    case Hml::Kind::falsity:
      result.assign(n, f.kind == Hml::Kind::truth);
      break;
    case Hml::Kind::marked:
      for (StateId s = 0; s < n; ++s) result[s] = a.is_marked(s);
      break;
    case Hml::Kind::negation: {
      const std::vector<bool> inner = satisfying(a, f.operands[0]);
      for (StateId s = 0; s < n; ++s) result[s] = !inner[s];
      break;
    }
    case Hml::Kind::conjunction:
      result.assign(n, true);
      for (const Hml& g : f.operands) {
        const std::vector<bool> part = satisfying(a, g);
        for (StateId s = 0; s < n; ++s) result[s] = result[s] && part[s];
      }
      break;
    case Hml::Kind::diamond:
    case Hml::Kind::box: {
      const bool diamond = f.kind == Hml::Kind::diamond;
      const std::vector<bool> inner = satisfying(a, f.operands[0]);
      for (StateId s = 0; s < n; ++s) {
        bool value = !diamond;
        for (const Transition& t : a.transitions_from(s))
          if (a.alphabet()[t.event].name == f.event && inner[t.target] == diamond) value = diamond;
        result[s] = value;
      }
      break;
    }
  }
  return result;
}

bool holds_initially(const Automaton& a, const Hml& f) {
  const std::vector<bool> sat = satisfying(a, f);
  for (StateId s : a.initial_states())
    if (sat[s]) return true;
  return false;
}

/// The formula of a negative verdict holds in some initial state of one automaton and in
/// none of the other's.
void require_distinguishes(const BisimulationVerdict& verdict, const Automaton& a,
                           const Automaton& b) {
  REQUIRE(verdict.formula);
  const std::string text = to_string(*verdict.formula);
  INFO("formula " << text);
  const Hml f = HmlParser(text).parse();
  CHECK(holds_initially(verdict.holds_in_a ? a : b, f));
  CHECK_FALSE(holds_initially(verdict.holds_in_a ? b : a, f));
}

/// A shortest string in the closed or marked language of one automaton only.
void require_shortest_witness(const std::vector<std::string>& w, const Automaton& a,
                              const Automaton& b) {
  INFO("witness of length " << w.size());
  CHECK((test::in_closed(a, w) != test::in_closed(b, w) ||
         test::in_marked(a, w) != test::in_marked(b, w)));
  if (w.empty()) return;
  const test::BoundedLanguage la = test::bounded_language(a, w.size() - 1);
  const test::BoundedLanguage lb = test::bounded_language(b, w.size() - 1);
  CHECK(la.closed == lb.closed);
  CHECK(la.marked == lb.marked);
}

/// Each state of `a` becomes one to three clones; a clone answers every move of its
/// original by moves to clones of the target (one in the deterministic case), so the
/// result is bisimilar to `a`.
Automaton cloned(const Automaton& a, std::mt19937_64& rng, bool deterministic) {
  AutomatonBuilder b("clone");
  for (const Event& e : a.alphabet()) b.add_event(Event{e.name});
  std::vector<std::vector<StateId>> clones(a.num_states());
  for (StateId s = 0; s < a.num_states(); ++s) {
    const auto copies = static_cast<StateId>(1 + test::random_below(rng, 3));
    for (StateId c = 0; c < copies; ++c) {
      clones[s].push_back(b.add_states(1));
      b.set_marked(clones[s].back(), a.is_marked(s));
    }
  }
  auto some_clone = [&](StateId s) { return clones[s][test::random_below(rng, clones[s].size())]; };
  for (StateId s : a.initial_states()) b.add_initial(some_clone(s));
  for (StateId s = 0; s < a.num_states(); ++s)
    for (StateId c : clones[s])
      for (const Transition& t : a.transitions_from(s)) {
        b.add_transition(c, t.event, some_clone(t.target));
        if (!deterministic && test::random_chance(rng, 0.3))
          b.add_transition(c, t.event, some_clone(t.target));
      }
  return std::move(b).build();
}

/// One transition removed or one marking flipped: often, not always, a difference.
Automaton perturbed(const Automaton& a, std::mt19937_64& rng) {
  AutomatonBuilder b("perturbed", a.alphabet());
  b.add_states(a.num_states());
  for (StateId s : a.initial_states()) b.add_initial(s);
  const auto flip = static_cast<StateId>(test::random_below(rng, a.num_states()));
  const bool drop = a.num_transitions() > 0 && test::random_chance(rng, 0.5);
  const auto dropped = drop ? test::random_below(rng, a.num_transitions()) : a.num_transitions();
  for (StateId s = 0; s < a.num_states(); ++s) {
    b.set_marked(s, a.is_marked(s) != (!drop && s == flip));
    for (auto t = a.offsets()[s]; t < a.offsets()[s + 1]; ++t)
      if (t != dropped) b.add_transition(s, a.transitions()[t].event, a.transitions()[t].target);
  }
  return std::move(b).build();
}

test::RandomAutomatonOptions small_options(std::mt19937_64& rng, bool deterministic) {
  test::RandomAutomatonOptions o;
  o.states = static_cast<StateId>(1 + test::random_below(rng, 6));
  o.events = static_cast<EventId>(1 + test::random_below(rng, 3));
  o.density = 0.3 + 0.5 * static_cast<double>(test::random_below(rng, 100)) / 100.0;
  o.deterministic = deterministic;
  o.initial_states = static_cast<StateId>(1 + test::random_below(rng, 2));
  return o;
}

}  // namespace

TEST_CASE("bisimulation classes are those of the naive greatest bisimulation") {
  std::mt19937_64 rng(2024);
  for (int round = 0; round < 1500; ++round) {
    const bool deterministic = round % 2 == 0;
    test::RandomAutomatonOptions o = small_options(rng, deterministic);
    o.states = static_cast<StateId>(1 + test::random_below(rng, 9));
    const Automaton a = test::random_automaton(rng, o);
    INFO("round " << round);
    const auto related = naive_bisimulation(a);
    const BisimulationClasses classes = bisimulation_classes(a);
    REQUIRE(classes.class_of.size() == a.num_states());
    for (StateId p = 0; p < a.num_states(); ++p)
      for (StateId q = 0; q < a.num_states(); ++q)
        REQUIRE((classes.class_of[p] == classes.class_of[q]) == related[p][q]);
    REQUIRE(classes.count == count_classes(related));

    // The quotient: as many states as classes, each bisimilar to the states it stands for.
    const Automaton quotient = bisimulation_quotient(a);
    REQUIRE(quotient.num_states() == classes.count);
    CHECK(quotient.name() == a.name());
    CHECK(bisimilar(a, quotient).bisimilar);
    const auto across = naive_bisimulation(side_by_side(a, quotient));
    for (StateId s = 0; s < a.num_states(); ++s)
      REQUIRE(across[s][a.num_states() + classes.class_of[s]]);
    for (StateId s : a.initial_states())
      CHECK(std::count(quotient.initial_states().begin(), quotient.initial_states().end(),
                       classes.class_of[s]) == 1);
    CHECK(quotient.initial_states().size() <= a.initial_states().size());
    // On deterministic automata bisimilarity is equality of closed and marked languages.
    if (deterministic)
      CHECK(bisimulation_quotient(accessible(a)).num_states() == minimize(a).num_states());
  }
}

TEST_CASE("bisimilar agrees with the naive relation, with checked formulas and witnesses") {
  std::mt19937_64 rng(77);
  int equal = 0, different = 0, with_witness = 0;
  for (int round = 0; round < 1500; ++round) {
    const bool deterministic = round % 2 == 0;
    const Automaton a = test::random_automaton(rng, small_options(rng, deterministic));
    Automaton b;
    switch (round % 3) {
      case 0:
        b = test::random_automaton(rng, small_options(rng, deterministic));
        break;
      case 1:
        b = cloned(a, rng, deterministic);
        break;
      default:
        b = perturbed(cloned(a, rng, deterministic), rng);
    }
    INFO("round " << round);
    const BisimulationVerdict verdict = bisimilar(a, b);
    REQUIRE(verdict.bisimilar == naive_bisimilar(a, b));
    CHECK(verdict.blocks == count_classes(naive_bisimulation(side_by_side(a, b))));
    if (round % 3 == 1) CHECK(verdict.bisimilar);
    if (verdict.bisimilar) {
      ++equal;
      CHECK_FALSE(verdict.formula);
      CHECK_FALSE(verdict.witness);
      continue;
    }
    ++different;
    require_distinguishes(verdict, a, b);
    REQUIRE(verdict.witness.has_value() == (a.is_deterministic() && b.is_deterministic()));
    if (verdict.witness) {
      ++with_witness;
      require_shortest_witness(*verdict.witness, a, b);
    }
  }
  CHECK(equal > 500);
  CHECK(different > 500);
  CHECK(with_witness > 250);
}

TEST_CASE("a.(b+c) and a.b+a.c have the same traces and are not bisimilar") {
  const Automaton choice_late =
      test::build("late", 4, {{0, "a", 1}, {1, "b", 2}, {1, "c", 3}}, {2, 3});
  const Automaton choice_early =
      test::build("early", 5, {{0, "a", 1}, {0, "a", 2}, {1, "b", 3}, {2, "c", 4}}, {3, 4});
  CHECK(languages_equal(choice_late, choice_early).holds);
  const BisimulationVerdict verdict = bisimilar(choice_late, choice_early);
  CHECK_FALSE(verdict.bisimilar);
  CHECK_FALSE(verdict.witness);
  require_distinguishes(verdict, choice_late, choice_early);
  CHECK(to_string(*verdict.formula) == "<a>(<b>true & <c>true)");
  CHECK(verdict.explanation ==
        "the formula holds in initial state 0 of 'late' but in no initial state of 'early'");
  CHECK(bisimulation_quotient(choice_early).num_states() == 4);

  const BisimulationVerdict reversed = bisimilar(choice_early, choice_late);
  CHECK_FALSE(reversed.bisimilar);
  require_distinguishes(reversed, choice_early, choice_late);
}

TEST_CASE("formulas print in the documented syntax") {
  using Kind = HmlFormula::Kind;
  const HmlFormula truth{Kind::truth, {}, {}};
  const HmlFormula marked{Kind::marked, {}, {}};
  auto diamond = [](std::string e, HmlFormula f) {
    return HmlFormula{Kind::diamond, std::move(e), {std::move(f)}};
  };
  auto negation = [](HmlFormula f) { return HmlFormula{Kind::negation, {}, {std::move(f)}}; };
  CHECK(to_string(diamond("a", negation(diamond("b", negation(marked))))) == "<a>[b]marked");
  const HmlFormula both{Kind::conjunction, {},
                        {diamond("b", truth), negation(diamond("c", truth))}};
  CHECK(to_string(diamond("a", both)) == "<a>(<b>true & !<c>true)");
  CHECK(to_string(both) == "<b>true & !<c>true");
  CHECK(to_string(negation(both)) == "!(<b>true & !<c>true)");
  CHECK(to_string(negation(truth)) == "false");
  CHECK(to_string(negation(diamond("a", diamond("c", negation(marked))))) == "[a][c]marked");
  CHECK(to_string(negation(diamond("a", both))) == "[a]!(<b>true & !<c>true)");
  CHECK(to_string(negation(negation(marked))) == "marked");
  CHECK(to_string(diamond("go home", diamond("say \"hi\"", truth))) ==
        "<\"go home\"><\"say \\\"hi\\\"\">true");
  CHECK(to_string(diamond("", marked)) == "<\"\">marked");
}

TEST_CASE("events are matched by name, whatever their ids") {
  AutomatonBuilder x("x");
  const EventId up = x.add_event(Event{"up"}), down = x.add_event(Event{"down"});
  x.add_states(2);
  x.add_initial(0);
  x.set_marked(0);
  x.add_transition(0, up, 1);
  x.add_transition(1, down, 0);
  const Automaton a = std::move(x).build();
  const Automaton b =
      test::build("y", 2, {{1, "down", 0}, {0, "up", 1}, {0, "never", 0}}, {0});
  const BisimulationVerdict verdict = bisimilar(a, b);
  CHECK_FALSE(verdict.bisimilar);
  require_distinguishes(verdict, a, b);
  CHECK(to_string(*verdict.formula) == "!<never>true");

  const Automaton c = test::build("z", 3, {{2, "down", 0}, {0, "up", 2}, {1, "never", 1}}, {0});
  CHECK(bisimilar(a, c).bisimilar);
  CHECK(bisimilar(a, c).blocks == 3);
}

TEST_CASE("initial state sets are compared both ways") {
  // States 0 and 1 of `two` behave as 0 and 1 of `one`, which has only 0 initial.
  const Automaton one = test::build("one", 2, {{0, "a", 1}}, {1});
  const Automaton two = test::build("two", 2, {{0, "a", 1}}, {1}, {}, {0, 1});
  const BisimulationVerdict forward = bisimilar(two, one);
  CHECK_FALSE(forward.bisimilar);
  CHECK(forward.holds_in_a);
  CHECK_FALSE(forward.witness);  // `two` has two initial states
  require_distinguishes(forward, two, one);
  CHECK(to_string(*forward.formula) == "marked");

  const BisimulationVerdict backward = bisimilar(one, two);
  CHECK_FALSE(backward.holds_in_a);
  require_distinguishes(backward, one, two);

  const Automaton none = test::build("none", 1, {}, {}, {}, {});
  const Automaton also_none = test::build("also none", 2, {{0, "a", 1}}, {}, {}, {});
  CHECK(bisimilar(none, also_none).bisimilar);
  const BisimulationVerdict empty = bisimilar(one, none);
  CHECK_FALSE(empty.bisimilar);
  REQUIRE(empty.formula);
  CHECK(to_string(*empty.formula) == "true");
  CHECK(empty.explanation.find("'none' has no initial state") != std::string::npos);
  REQUIRE(empty.witness);
  CHECK(empty.witness->empty());

  const Automaton no_states = test::build("nothing", 0, {}, {}, {}, {});
  CHECK(bisimilar(no_states, no_states).bisimilar);
  CHECK(bisimulation_quotient(no_states).num_states() == 0);
}

TEST_CASE("the formula search stops at its bound and the witness remains") {
  // a^k with the end marked against a^(k+1): only a formula of depth k tells them apart.
  auto chain = [](const std::string& name, StateId length) {
    std::vector<std::tuple<StateId, std::string, StateId>> edges;
    for (StateId s = 0; s < length; ++s) edges.emplace_back(s, "a", s + 1);
    return test::build(name, length + 1, edges, {length});
  };
  const Automaton shorter = chain("shorter", 30), longer = chain("longer", 31);
  const BisimulationVerdict full = bisimilar(shorter, longer);
  REQUIRE(full.formula);
  require_distinguishes(full, shorter, longer);
  REQUIRE(full.witness);
  CHECK(full.witness->size() == 30);

  BisimulationOptions tight;
  tight.max_formula_size = 10;
  const BisimulationVerdict bounded = bisimilar(shorter, longer, tight);
  CHECK_FALSE(bounded.bisimilar);
  CHECK_FALSE(bounded.formula);
  REQUIRE(bounded.witness);
  CHECK(bounded.witness->size() == 30);
  CHECK(bounded.explanation.rfind("no distinguishing formula within 10 ", 0) == 0);
}

TEST_CASE("the quotient keeps name, alphabet, marking and initial states") {
  // 1 and 2 are bisimilar (b to a marked dead end), and so are 0 and 3 (start into them).
  AutomatonBuilder builder("plant");
  Event start{"start"};
  start.control = Control::controllable;
  const EventId s = builder.add_event(start), b = builder.add_event(Event{"b"});
  builder.add_event(Event{"unused"});
  builder.add_states(5);
  builder.add_initial(0);
  builder.add_initial(3);
  builder.set_marked(4);
  builder.add_transition(0, s, 1);
  builder.add_transition(0, s, 2);
  builder.add_transition(1, b, 4);
  builder.add_transition(2, b, 4);
  builder.add_transition(3, s, 1);
  const Automaton a = std::move(builder).build();
  const Automaton q = bisimulation_quotient(a);
  CHECK(q.name() == "plant");
  REQUIRE(q.alphabet().size() == 3);
  CHECK(q.alphabet()[0].controllable());
  CHECK(q.alphabet()[2].name == "unused");
  REQUIRE(q.num_states() == 3);  // {0, 3}, {1, 2}, {4}
  CHECK(q.initial_states() == std::vector<StateId>{0});
  CHECK(q.marked() == std::vector<std::uint8_t>{0, 0, 1});
  CHECK(q.num_transitions() == 2);
  CHECK(q.successor(0, s) == 1);
  CHECK(q.successor(1, b) == 2);
  CHECK(q.is_deterministic());
}
