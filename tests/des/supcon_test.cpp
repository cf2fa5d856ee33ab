#include <catch2/catch.hpp>

#include "des/build_automaton.h"
#include "des/checks/controllability.h"
#include "des/checks/nonblocking.h"
#include "des/operations/synchronous_product.h"
#include "des/support/error.h"
#include "des/synthesis/control_data.h"
#include "des/synthesis/supcon.h"

using namespace des;
using des::test::build;

namespace {

// Wonham's small factory: machine i is idle (marked), working or down.
Automaton machine(int i) {
  const std::string n = std::to_string(i);
  return build("MACH" + n, 3,
               {{0, "a" + n, 1}, {1, "b" + n, 0}, {1, "l" + n, 2}, {2, "m" + n, 0}}, {0},
               {"a" + n, "m" + n});
}

// A one-slot buffer between the machines: MACH1 deposits (b1), MACH2 takes (a2).
Automaton buffer() { return build("BUF", 2, {{0, "b1", 1}, {1, "a2", 0}}, {0}, {"a2"}); }

}  // namespace

// Enumerated by hand: of the 18 tuples, the three where MACH1 works with a full buffer
// are bad (b1 would overflow) and the three where MACH1 is down with a full buffer are
// then unreachable; the 12 survivors have 25 enabled, allowed transitions.
TEST_CASE("small factory: supcon keeps 12 states and 25 transitions") {
  Automaton m1 = machine(1), m2 = machine(2), buf = buffer();
  SupconResult r = supcon({&m1, &m2}, {&buf});
  CHECK(r.stats.product_states == 15);  // bad states are not expanded
  CHECK(r.supervisor.num_states() == 12);
  CHECK(r.supervisor.num_transitions() == 25);
  CHECK(is_controllable({&m1, &m2}, r.supervisor).holds);
  CHECK(is_nonblocking(r.supervisor).holds);
}

TEST_CASE("transfer line: supcon gives Wonham's 28-state, 65-transition supervisor") {
  Automaton m1 = build("M1", 2, {{0, "1", 1}, {1, "2", 0}}, {0}, {"1"});
  Automaton m2 = build("M2", 2, {{0, "3", 1}, {1, "4", 0}}, {0}, {"3"});
  Automaton tu = build("TU", 2, {{0, "5", 1}, {1, "6", 0}, {1, "8", 0}}, {0}, {"5"});
  // B1 holds up to 3 parts: from M1 (2) and rejected by TU (8), taken by M2 (3).
  Automaton b1 = build("B1", 4,
                       {{0, "2", 1}, {1, "2", 2}, {2, "2", 3}, {0, "8", 1}, {1, "8", 2},
                        {2, "8", 3}, {1, "3", 0}, {2, "3", 1}, {3, "3", 2}},
                       {0}, {"3"});
  Automaton b2 = build("B2", 2, {{0, "4", 1}, {1, "5", 0}}, {0}, {"5"});
  SupconResult r = supcon({&m1, &m2, &tu}, {&b1, &b2});
  CHECK(r.supervisor.num_states() == 28);
  CHECK(r.supervisor.num_transitions() == 65);
  CHECK(is_controllable({&m1, &m2, &tu}, r.supervisor).holds);
  CHECK(is_nonblocking(r.supervisor).holds);
}

TEST_CASE("a spec that forbids an uncontrollable event gives the empty supervisor") {
  Automaton plant = build("P", 2, {{0, "u", 1}, {1, "c", 0}}, {0}, {"c"});
  // u is in the spec's alphabet (state 1 is unreachable) but never allowed.
  Automaton spec = build("S", 2, {{0, "c", 0}, {1, "u", 1}}, {0}, {"c"});
  SupconResult r = supcon({&plant}, {&spec});
  CHECK(r.supervisor.num_states() == 0);
  Verdict v = is_controllable({&plant}, spec);
  CHECK_FALSE(v.holds);
  CHECK(v.witness == std::vector<std::string>{"u"});
}

TEST_CASE("the closed variant keeps blocking but controllable states") {
  // 0 -c-> 1 (dead end), 0 -d-> 2 marked; controllable c, d.
  Automaton plant = build("P", 3, {{0, "c", 1}, {0, "d", 2}}, {0, 2}, {"c", "d"});
  Automaton spec = build("S", 1, {{0, "c", 0}, {0, "d", 0}}, {0}, {});
  SupconOptions closed;
  closed.prefix_closed = true;
  CHECK(supcon(plant, spec, closed).num_states() == 3);
  CHECK(supcon(plant, spec).num_states() == 2);
}

TEST_CASE("forbidden plant states are avoided, through uncontrollable predecessors too") {
  // 0 -c-> 1 -u-> 2 (forbidden); 0 -d-> 3; all marked
  Automaton plant = build("P", 4, {{0, "c", 1}, {1, "u", 2}, {0, "d", 3}}, {0, 1, 2, 3}, {"c", "d"});
  SupconOptions options;
  options.forbidden = {{{0, 2}}};
  SupconResult r = supcon({&plant}, {}, options);
  CHECK(r.supervisor.num_states() == 2);  // states 0 and 3
  CHECK(r.stats.bad_states == 1);
}

TEST_CASE("contradicting controllability declarations are an error") {
  Automaton a = build("A", 1, {{0, "e", 0}}, {0}, {"e"});
  Automaton b = build("B", 1, {{0, "e", 0}}, {0}, {});
  b.alphabet()[0].control = Control::uncontrollable;
  CHECK_THROWS_AS(supcon(a, b), ModelError);
}

TEST_CASE("nondeterministic inputs are refused by supcon") {
  Automaton a = build("A", 2, {{0, "e", 0}, {0, "e", 1}}, {0});
  CHECK_THROWS_AS(supcon(a, a), ModelError);
}

TEST_CASE("max_states stops the exploration") {
  Automaton m1 = machine(1), m2 = machine(2), buf = buffer();
  SupconOptions options;
  options.max_states = 5;
  CHECK_THROWS_AS(supcon({&m1, &m2}, {&buf}, options), ResourceLimit);
}

TEST_CASE("product of nondeterministic components branches on shared events") {
  Automaton a = build("A", 3, {{0, "e", 1}, {0, "e", 2}}, {1});
  Automaton b = build("B", 2, {{0, "e", 1}, {0, "f", 0}}, {1});
  Automaton p = synchronous_product(a, b);
  CHECK(p.num_states() == 3);  // (0,0) (1,1) (2,1); f is private to B and loops
  CHECK(p.num_transitions() == 3);
  CHECK(p.num_marked() == 1);
  CHECK_FALSE(p.is_deterministic());
  CHECK(p.state_names()[0] == "(0,0)");
}

TEST_CASE("nonblocking witness is a shortest string into a blocking state") {
  Automaton a = build("A", 4, {{0, "x", 1}, {1, "y", 2}, {0, "z", 3}, {3, "w", 3}}, {2});
  Verdict v = is_nonblocking(a);
  CHECK_FALSE(v.holds);
  CHECK(v.witness == std::vector<std::string>{"z"});
}

TEST_CASE("condat of the small factory: a1 off when the buffer is full, a2 when it is empty") {
  Automaton m1 = machine(1), m2 = machine(2), buf = buffer();
  SupconOptions options;
  options.naming = StateNaming::always;
  Automaton sup = supcon({&m1, &m2}, {&buf}, options).supervisor;
  ControlData data = control_data({&m1, &m2}, sup);
  const EventId a1 = sup.alphabet().find("a1"), a2 = sup.alphabet().find("a2");
  for (StateId s = 0; s < sup.num_states(); ++s) {
    const std::string& name = sup.state_names()[s];  // "(m1,m2,buffer)"
    const bool full = name[5] == '1', m2_idle = name[3] == '0';
    std::vector<EventId> expected;
    if (full) expected.push_back(a1);  // MACH1 is never working with a full buffer here
    if (!full && m2_idle) expected.push_back(a2);
    CAPTURE(name);
    CHECK(data.disabled[s] == expected);
  }
}
