// Local modular synthesis on Wonham's small factory and transfer lines: local plants,
// the nonconflict verdict, and, when nonconflicting, the closed loop of all local
// supervisors against the monolithic supcon (des/checks/language.h).

#include <catch2/catch.hpp>

#include <random>
#include <string>
#include <vector>

#include "des/checks/language.h"
#include "des/checks/nonconflict.h"
#include "des/io/automaton_io.h"
#include "des/io/synthesis_problem.h"
#include "des/operations/synchronous_product.h"
#include "des/random_automata.h"
#include "des/support/error.h"
#include "des/synthesis/modular_synthesis.h"
#include "des/synthesis/supcon.h"

using namespace des;

namespace {

const std::string kSpecs = std::string(DES_SOURCE_DIR) + "/specs/des/";


Automaton cycle(const std::string& name, const std::vector<std::pair<std::string, bool>>& events) {
  AutomatonBuilder b(name);
  const auto n = static_cast<StateId>(events.size());
  b.add_states(n);
  b.add_initial(0);
  b.set_marked(0);
  for (StateId s = 0; s < n; ++s)
    b.add_transition(s,
                     b.add_event({events[s].first, events[s].second ? Control::controllable
                                                                     : Control::uncontrollable}),
                     (s + 1) % n);
  return std::move(b).build();
}

// A buffer of `capacity` slots filled by `in`, emptied by `out`; marked when empty.
Automaton buffer(const std::string& name, unsigned capacity, const std::string& in,
                 const std::string& out) {
  AutomatonBuilder b(name);
  const EventId put = b.add_event({in, Control::uncontrollable});
  const EventId take = b.add_event({out, Control::controllable});
  b.add_states(capacity + 1);
  b.add_initial(0);
  b.set_marked(0);
  for (StateId s = 0; s < capacity; ++s) {
    b.add_transition(s, put, s + 1);
    b.add_transition(s + 1, take, s);
  }
  return std::move(b).build();
}

struct Problem {
  std::vector<Automaton> plants, specs;
};

// The bench family transfer-line N K: machines M_i (s_i, f_i) and buffers B_i between
// M_i and M_{i+1}, each local to those two machines.
Problem transfer_line(unsigned n, unsigned capacity) {
  Problem p;
  for (unsigned i = 1; i <= n; ++i)
    p.plants.push_back(cycle("M" + std::to_string(i),
                             {{"s" + std::to_string(i), true}, {"f" + std::to_string(i), false}}));
  for (unsigned i = 1; i < n; ++i)
    p.specs.push_back(buffer("B" + std::to_string(i), capacity, "f" + std::to_string(i),
                             "s" + std::to_string(i + 1)));
  return p;
}

// The closed loop G || S_1 || ... || S_n.
Automaton closed_loop(const Problem& p, const std::vector<LocalSupervisor>& locals) {
  std::vector<const Automaton*> all = pointers(p.plants);
  for (const LocalSupervisor& local : locals) all.push_back(&local.supervisor);
  return synchronous_product(all);
}

std::vector<const Automaton*> with_supervisors(const Problem& p,
                                               const std::vector<LocalSupervisor>& locals) {
  std::vector<const Automaton*> all = pointers(p.plants);
  for (const LocalSupervisor& local : locals) all.push_back(&local.supervisor);
  return all;
}

}  // namespace

TEST_CASE("small factory: buffer and repair priority are nonconflicting and optimal") {
  Problem p;
  p.plants.push_back(read_automaton_file(kSpecs + "small_factory/machine1.json"));
  p.plants.push_back(read_automaton_file(kSpecs + "small_factory/machine2.json"));
  p.specs.push_back(read_automaton_file(kSpecs + "small_factory/buffer.json"));
  // Wonham's second specification: when both machines are down, MACH2 is repaired first
  // (m1 waits while MACH2 is down after its breakdown l2).
  AutomatonBuilder repair("REPAIR");
  const EventId l2 = repair.add_event({"l2", Control::uncontrollable});
  const EventId m1 = repair.add_event({"m1", Control::controllable});
  const EventId m2 = repair.add_event({"m2", Control::controllable});
  repair.add_states(2);
  repair.add_initial(0);
  repair.set_marked(0);
  repair.add_transition(0, m1, 0);
  repair.add_transition(0, l2, 1);
  repair.add_transition(1, m2, 0);
  p.specs.push_back(std::move(repair).build());

  const std::vector<LocalSupervisor> locals = modular_supcon(pointers(p.plants), pointers(p.specs));
  REQUIRE(locals.size() == 2);
  CHECK(locals[0].plants == std::vector<std::size_t>{0, 1});
  CHECK(locals[1].plants == std::vector<std::size_t>{0, 1});
  const NonconflictResult verdict = check_nonconflict(with_supervisors(p, locals));
  CHECK(verdict.verdict == ConflictVerdict::nonconflicting);
  const Automaton monolithic = supcon(pointers(p.plants), pointers(p.specs)).supervisor;
  const Verdict equal = languages_equal(closed_loop(p, locals), monolithic);
  CHECK(equal.holds);
}

TEST_CASE("Wonham's transfer line with rework: the modular supervisors conflict") {
  const SynthesisProblem file = read_synthesis_problem_file(kSpecs + "transfer_line/problem.json");
  Problem p{file.plants, file.specs};
  const std::vector<LocalSupervisor> locals = modular_supcon(pointers(p.plants), pointers(p.specs));
  REQUIRE(locals.size() == 2);
  CHECK(locals[1].plants == std::vector<std::size_t>{1, 2});  // B2 is between M2 and TU
  const std::vector<const Automaton*> all = with_supervisors(p, locals);
  const NonconflictResult verdict = check_nonconflict(all);
  CHECK(verdict.verdict == ConflictVerdict::conflicting);
  CHECK(compositional_nonconflict(all) == ConflictVerdict::conflicting);
  CHECK_FALSE(verdict.detail.witness.empty());
  CHECK_FALSE(verdict.subset.empty());
}

TEST_CASE("transfer lines: modular equals monolithic, compositional agrees with explicit") {
  for (unsigned n = 2; n <= 5; ++n)
    for (unsigned capacity = 1; capacity <= 2; ++capacity) {
      const Problem p = transfer_line(n, capacity);
      const std::vector<LocalSupervisor> locals =
          modular_supcon(pointers(p.plants), pointers(p.specs));
      for (std::size_t s = 0; s < locals.size(); ++s)
        CHECK(locals[s].plants == std::vector<std::size_t>{s, s + 1});
      INFO("N = " << n << ", K = " << capacity);
      const std::vector<const Automaton*> all = with_supervisors(p, locals);
      CHECK(check_nonconflict(all).verdict == ConflictVerdict::nonconflicting);
      CHECK(compositional_nonconflict(all) == ConflictVerdict::nonconflicting);
      const Automaton monolithic = supcon(pointers(p.plants), pointers(p.specs)).supervisor;
      CHECK(languages_equal(closed_loop(p, locals), monolithic).holds);
    }
}

TEST_CASE("transfer line of 30 machines: decided compositionally") {
  const Problem p = transfer_line(30, 2);
  ModularOptions options;
  options.threads = 2;
  const std::vector<LocalSupervisor> locals =
      modular_supcon(pointers(p.plants), pointers(p.specs), options);
  REQUIRE(locals.size() == 29);
  const NonconflictResult verdict = check_nonconflict(with_supervisors(p, locals));
  CHECK(verdict.verdict == ConflictVerdict::nonconflicting);
  CHECK(verdict.method == "compositional");
}

TEST_CASE("a specification sharing no plant event is refused") {
  Problem p = transfer_line(2, 1);
  p.specs.push_back(buffer("stray", 1, "x", "y"));
  CHECK_THROWS_AS(modular_supcon(pointers(p.plants), pointers(p.specs)), ModelError);
}

TEST_CASE("random product systems: nonconflicting local supervisors equal the monolithic one") {
  // Plants with pairwise disjoint alphabets (a product system, as de Queiroz & Cury
  // assume), specifications over random plant events. Always Lm(monolithic) is in
  // Lm(modular closed loop); when the check says nonconflicting, the languages are equal.
  std::mt19937_64 rng(0x60d0'0001);
  std::size_t nonconflicting = 0, compared = 0;
  for (int instance = 0; instance < 1500; ++instance) {
    Problem p;
    const std::size_t plants = 2 + test::random_below(rng, 2);
    std::vector<std::string> events;
    for (std::size_t c = 0; c < plants; ++c) {
      test::RandomAutomatonOptions o;
      o.states = static_cast<StateId>(1 + test::random_below(rng, 3));
      o.density = 0.7;
      o.marked_probability = 0.6;
      for (int e = 0; e < 2; ++e) o.event_names.push_back("p" + std::to_string(c) + "e" + std::to_string(e));
      Automaton plant = test::random_automaton(rng, o);
      for (EventId e = 0; e < plant.alphabet().size(); ++e)
        plant.alphabet()[e].control = e == 0 ? Control::controllable : Control::uncontrollable;
      plant.set_name("G" + std::to_string(c));
      for (const Event& e : plant.alphabet()) events.push_back(e.name);
      p.plants.push_back(std::move(plant));
    }
    for (int s = 0; s < 2; ++s) {
      test::RandomAutomatonOptions o;
      o.states = static_cast<StateId>(1 + test::random_below(rng, 3));
      o.density = 0.8;
      o.marked_probability = 0.7;
      for (const std::string& e : events)
        if (test::random_chance(rng, 0.5)) o.event_names.push_back(e);
      if (o.event_names.empty()) o.event_names.push_back(events.front());
      Automaton spec = test::random_automaton(rng, o);
      for (EventId e = 0; e < spec.alphabet().size(); ++e)
        spec.alphabet()[e].control = Control::unspecified;
      spec.set_name("E" + std::to_string(s));
      p.specs.push_back(std::move(spec));
    }
    const std::vector<LocalSupervisor> locals =
        modular_supcon(pointers(p.plants), pointers(p.specs));
    const Automaton modular = closed_loop(p, locals);
    const Automaton monolithic = supcon(pointers(p.plants), pointers(p.specs)).supervisor;
    INFO("instance " << instance);
    REQUIRE(marked_language_included(monolithic, modular).holds);
    if (check_nonconflict(with_supervisors(p, locals)).verdict != ConflictVerdict::nonconflicting)
      continue;
    ++nonconflicting;
    compared += modular.num_states() > 0;
    REQUIRE(languages_equal(modular, monolithic).holds);
  }
  INFO(nonconflicting << " nonconflicting, " << compared << " of them nonempty");
  CHECK(nonconflicting > 300);
  CHECK(compared > 100);
}
