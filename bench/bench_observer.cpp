// des_bench_observer: times the natural observer test (is_natural_observer) and the full
// check with its counterexample (check_natural_observer) on two families of N states:
// "ring", a cycle of kept k-moves with erased u-moves swapping each pair of states (every
// other state marked: an observer, one class of N states), and "random", a deterministic
// automaton with 4 events, 3 of each state's on average, 2 kept (not an observer). One
// JSON line per family and size.
//
// usage: des_bench_observer [N]...   (default 10000 30000 100000)

#include <chrono>
#include <exception>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "des/checks/natural_observer.h"
#include "des/core/automaton.h"
#include "state_counts.h"

namespace {

constexpr int kUsageError = 2;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

des::Alphabet events(int count) {
  std::vector<des::Event> list;
  for (int e = 0; e < count; ++e) list.push_back({"e" + std::to_string(e)});
  return des::Alphabet(std::move(list));
}

// Event 0 (k, kept): i -> i + 1 mod N; event 1 (u, erased): 2j <-> 2j + 1.
des::Automaton ring(des::StateId n) {
  des::RowBuilder rows("ring", 2, n, 2 * static_cast<std::uint64_t>(n));
  for (des::StateId i = 0; i < n; ++i) {
    rows.add(i, 0, (i + 1) % n);
    if ((i ^ 1u) < n) rows.add(i, 1, i ^ 1u);
    if (i % 2 == 0) rows.set_marked(i);
  }
  rows.add_initial(0);
  return std::move(rows).build(events(2));
}

des::Automaton random_automaton(des::StateId n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  des::RowBuilder rows("random", 4, n, 3 * static_cast<std::uint64_t>(n));
  for (des::StateId i = 0; i < n; ++i) {
    for (des::EventId e = 0; e < 4; ++e)
      if (rng() % 4 != 0) rows.add(i, e, static_cast<des::StateId>(rng() % n));
    if (rng() % 10 == 0) rows.set_marked(i);
  }
  rows.add_initial(0);
  return std::move(rows).build(events(4));
}

void run(const std::string& family, const des::Automaton& a, const std::vector<std::uint8_t>& kept) {
  auto start = std::chrono::steady_clock::now();
  const bool holds = des::is_natural_observer(a, kept);
  const double test = seconds_since(start);
  start = std::chrono::steady_clock::now();
  const des::ProjectionVerdict verdict = des::check_natural_observer(a, kept);
  const double check = seconds_since(start);
  std::cout << nlohmann::json{{"family", family},
                              {"states", a.num_states()},
                              {"transitions", a.num_transitions()},
                              {"observer", holds},
                              {"test_seconds", test},
                              {"check_seconds", check},
                              {"witness_length", verdict.verdict.witness.size()}}
                   .dump()
            << std::endl;
}

}  // namespace

int main(int argc, char** argv) {
  const std::optional<std::vector<des::StateId>> counts = des::bench::state_counts(argc, argv, "des_bench_observer [N]...");
  if (!counts) return kUsageError;
  std::vector<des::StateId> sizes = *counts;
  if (sizes.empty()) sizes = {10000, 30000, 100000};
  for (des::StateId n : sizes) {
    run("ring", ring(n), {1, 0});
    run("random", random_automaton(n, n), {1, 1, 0, 0});
  }
  return 0;
}
