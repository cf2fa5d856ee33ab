// des_bench_diagnosability: times the verifier of des check diagnosable on seeded sparse
// automata of 10^4 to 10^5 states (or all at the sizes given): three observable
// transitions per state, an unobservable event on 5% of the states and the fault on 1%.
// "random": the fault leads anywhere; "mirror": it leads into a faulty copy (half of the
// states) that behaves as the original except that one event is renamed, so the
// verifier's faulty pairs track each other; "ambiguous": as random over 4 observable
// events instead of 20, so that unrelated states often share an observation and the
// verifier nears its n^2 bound (10^3 and 3 10^3 states only by default). One JSON line
// per automaton: sizes, verifier states, verdict, seconds.
//
// usage: des_bench_diagnosability [STATES]...

#include <chrono>
#include <cstdint>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "des/checks/diagnosability.h"
#include "des/support/splitmix64.h"
#include "state_counts.h"

namespace {

constexpr int kUsageError = 2;
constexpr des::EventId kObservable = 20;

// Events 0..19 observable, 20 the unobservable u, 21 the fault f, 22 the renamed event
// of the mirror's copy.
des::Alphabet bench_alphabet() {
  std::vector<des::Event> events;
  for (des::EventId e = 0; e < kObservable; ++e) events.push_back({"e" + std::to_string(e)});
  events.push_back({"u", des::Control::uncontrollable, false});
  events.push_back({"f", des::Control::uncontrollable, false});
  events.push_back({"alarm"});
  return des::Alphabet(std::move(events));
}

struct Family {
  const char* name;
  bool mirror;
  des::EventId events;  // the observable events drawn from, 4 or 20
};

// `total` states; the mirror's original is half of them.
des::Automaton sparse(des::StateId total, const Family& family, std::uint64_t seed) {
  des::SplitMix64 rng(seed);
  const bool mirror = family.mirror;
  const des::StateId n = mirror ? total / 2 : total;
  des::AutomatonBuilder b(family.name, bench_alphabet());
  b.add_states(total);
  b.add_initial(0);
  b.reserve_transitions(std::size_t{total} * 4);
  for (des::StateId s = 0; s < n; ++s) {
    const auto first = static_cast<des::EventId>(rng.next() % family.events);
    for (des::EventId k = 0; k < 3; ++k) {
      const des::EventId e = (first + 7 * k) % family.events;
      const auto target = static_cast<des::StateId>(rng.next() % n);
      b.add_transition(s, e, target);
      if (mirror) b.add_transition(n + s, e == 0 ? kObservable + 2 : e, n + target);
    }
    const std::uint64_t draw = rng.next() % 100;
    const auto target = static_cast<des::StateId>(rng.next() % n);
    if (draw < 5) {
      b.add_transition(s, kObservable, target);
      if (mirror) b.add_transition(n + s, kObservable, n + target);
    } else if (draw == 5) {
      b.add_transition(s, kObservable + 1, mirror ? n + s : target);
    }
  }
  return std::move(b).build();
}

void run(des::StateId n, const Family& family) {
  const des::Automaton a = sparse(n, family, 0x5eed + n);
  const auto start = std::chrono::steady_clock::now();
  const des::FaultModel model = des::fault_model(a, {{"", {"f"}}}, {}, "fault");
  const des::DiagnosabilityResult result = des::diagnosability(a, model);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << nlohmann::json{{"family", a.name()},
                              {"states", a.num_states()},
                              {"transitions", a.num_transitions()},
                              {"verifier_states", result.classes.front().verifier_states},
                              {"diagnosable", result.holds()},
                              {"seconds", seconds}}
                   .dump()
            << std::endl;
}

}  // namespace

int main(int argc, char** argv) {
  const std::optional<std::vector<des::StateId>> counts = des::bench::state_counts(argc, argv, "des_bench_diagnosability [STATES]...");
  if (!counts) return kUsageError;
  std::vector<des::StateId> sizes = *counts;
  const bool given = !sizes.empty();
  if (!given) sizes = {10000, 30000, 100000};
  for (const Family& family : {Family{"random", false, 20}, Family{"mirror", true, 20}})
    for (des::StateId n : sizes) run(n, family);
  for (des::StateId n : given ? sizes : std::vector<des::StateId>{1000, 3000})
    run(n, Family{"ambiguous", false, 4});
  return 0;
}
