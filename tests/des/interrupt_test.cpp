// The stop flag of des/support/interrupt.h: a raised flag stops a product exploration of its
// thread with Interrupted once 65536 states are made, a lowered one lets it finish, the
// innermost scope counts and an ended scope leaves the thread unwatched; parallel_for
// hands the caller's flag to its workers.

#include <catch2/catch.hpp>

#include <atomic>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "build_automaton.h"
#include "des/operations/synchronous_product.h"
#include "des/support/error.h"
#include "des/support/interrupt.h"
#include "des/support/parallel_for.h"

using namespace des;

namespace {

// Four independent cycles of 20 states: 160000 product states, beyond one check period.
std::vector<Automaton> cycles() {
  std::vector<Automaton> result;
  for (int k = 0; k < 4; ++k) {
    std::vector<std::tuple<StateId, std::string, StateId>> moves;
    for (StateId s = 0; s < 20; ++s) moves.emplace_back(s, "e" + std::to_string(k), (s + 1) % 20);
    result.push_back(test::build("C" + std::to_string(k), 20, moves, {0}));
  }
  return result;
}


}  // namespace

TEST_CASE("a raised stop flag interrupts the product, a lowered one does not") {
  const std::vector<Automaton> parts = cycles();
  std::atomic<bool> stop{false};
  {
    const StopScope scope(stop);
    CHECK(synchronous_product(pointers(parts)).num_states() == 160000);
    stop = true;
    CHECK_THROWS_AS(synchronous_product(pointers(parts)), Interrupted);
  }
  // The scope has ended: the raised flag no longer watches this thread.
  CHECK(synchronous_product(pointers(parts)).num_states() == 160000);
}

TEST_CASE("the innermost stop scope counts, and another thread is not watched") {
  const std::vector<Automaton> parts = cycles();
  std::atomic<bool> raised{true}, lowered{false};
  const StopScope outer(raised);
  {
    const StopScope inner(lowered);
    CHECK_NOTHROW(synchronous_product(pointers(parts)));
  }
  CHECK_THROWS_AS(synchronous_product(pointers(parts)), Interrupted);
  std::size_t states = 0;
  std::thread other([&] { states = synchronous_product(pointers(parts)).num_states(); });
  other.join();
  CHECK(states == 160000);
}

TEST_CASE("parallel_for's workers watch the caller's stop flag, and stop at their next index") {
  std::atomic<bool> stop{false};
  const StopScope scope(stop);
  std::atomic<std::size_t> done{0};
  // The flag goes up during index 100; no worker starts many more indices after that.
  CHECK_THROWS_AS(parallel_for(100000, 2, [&](unsigned, std::size_t k) {
                    if (k == 100) stop = true;
                    ++done;
                  }),
                  Interrupted);
  CHECK(done < 1000);
  stop = false;
  done = 0;
  parallel_for(1000, 2, [&](unsigned, std::size_t) { ++done; });
  CHECK(done == 1000);
  // One worker runs inline, watched the same way.
  stop = true;
  CHECK_THROWS_AS(parallel_for(10, 1, [&](unsigned, std::size_t) {}), Interrupted);
}
