// The one parallel loop: every index runs exactly once at any thread count, a single
// worker runs everything inline and in order, workers are numbered below the count
// parallel_workers gives, and an exception in a worker reaches the caller.

#include <catch2/catch.hpp>

#include <atomic>
#include <cstddef>
#include <stdexcept>
#include <thread>
#include <vector>

#include "des/support/parallel_for.h"

namespace des {
namespace {

TEST_CASE("parallel_for runs every index exactly once") {
  for (unsigned threads : {1u, 2u, 3u, 8u, 0u}) {
    for (std::size_t count : {std::size_t{0}, std::size_t{1}, std::size_t{5}, std::size_t{10007}}) {
      INFO(threads << " threads, " << count << " indices");
      std::vector<std::atomic<int>> runs(count);
      const unsigned workers = parallel_workers(count, threads);
      std::atomic<bool> worker_in_range{true};
      parallel_for(count, threads, [&](unsigned worker, std::size_t k) {
        if (worker >= workers) worker_in_range = false;
        runs[k].fetch_add(1);
      });
      CHECK(worker_in_range);
      for (std::size_t k = 0; k < count; ++k) REQUIRE(runs[k].load() == 1);
    }
  }
}

TEST_CASE("parallel_workers is the thread count, capped by the indices, at least one") {
  CHECK(parallel_workers(100, 4) == 4);
  CHECK(parallel_workers(3, 8) == 3);
  CHECK(parallel_workers(0, 8) == 1);
  CHECK(parallel_workers(100, 1) == 1);
  CHECK(parallel_workers(100, 0) >= 1);
}

TEST_CASE("with one worker parallel_for runs inline, in index order") {
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<std::size_t> order;
  bool inline_only = true;
  parallel_for(50, 1, [&](unsigned worker, std::size_t k) {
    inline_only = inline_only && worker == 0 && std::this_thread::get_id() == caller;
    order.push_back(k);
  });
  CHECK(inline_only);
  std::vector<std::size_t> expected(50);
  for (std::size_t k = 0; k < expected.size(); ++k) expected[k] = k;
  CHECK(order == expected);
}

TEST_CASE("an exception in a worker is rethrown in the caller") {
  for (unsigned threads : {1u, 2u, 4u}) {
    INFO(threads << " threads");
    CHECK_THROWS_WITH(parallel_for(1000, threads,
                                   [&](unsigned, std::size_t k) {
                                     if (k == 17) throw std::runtime_error("index 17");
                                   }),
                      "index 17");
  }
}

}  // namespace
}  // namespace des
