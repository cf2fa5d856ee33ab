// Background population of growing arrays: the pages a window ahead of the fill become
// resident without the filling thread touching them, and nothing the filling thread
// writes is ever changed, across growth (forget, move, track again), a whole-array
// request and stop.

#include <catch2/catch.hpp>

#include <sys/mman.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <thread>
#include <vector>

#include "des/support/fault_ahead.h"
#include "des/support/large_array.h"

namespace des {
namespace {

using detail::FaultAhead;

constexpr std::size_t kMiB = std::size_t{1} << 20;

// Whether this kernel populates on request at all (Linux 5.14 and later).
bool kernel_populates() {
#ifdef MADV_POPULATE_WRITE
  const long page = ::sysconf(_SC_PAGESIZE);
  void* probe = ::mmap(nullptr, static_cast<std::size_t>(page), PROT_READ | PROT_WRITE,
                       MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (probe == MAP_FAILED) return false;
  const bool works = ::madvise(probe, static_cast<std::size_t>(page), MADV_POPULATE_WRITE) == 0;
  ::munmap(probe, static_cast<std::size_t>(page));
  return works;
#else
  return false;
#endif
}

// Pages of [begin, begin + bytes) that are resident.
std::size_t resident_pages(const void* begin, std::size_t bytes) {
  const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
  const std::uintptr_t first = (reinterpret_cast<std::uintptr_t>(begin) + page - 1) & ~(page - 1);
  const std::uintptr_t last = (reinterpret_cast<std::uintptr_t>(begin) + bytes) & ~(page - 1);
  if (last <= first) return 0;
  std::vector<unsigned char> in_core((last - first) / page);
  REQUIRE(::mincore(reinterpret_cast<void*>(first), last - first, in_core.data()) == 0);
  std::size_t count = 0;
  for (unsigned char c : in_core) count += c & 1;
  return count;
}

// Polls for an effect of the background thread; the bound is far above any wait seen.
template <typename Condition>
bool eventually(Condition condition) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!condition()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

TEST_CASE("pages ahead of the fill are populated, and only a window ahead") {
  if (!kernel_populates()) {
    WARN("this kernel cannot populate on request: nothing to observe");
    return;
  }
  std::vector<std::uint8_t> array;
  reserve_large(array, 256 * kMiB);
  FaultAhead fault_ahead(1);
  fault_ahead.track(0, array.data(), array.capacity(), 0);
  fault_ahead.filled(0, 16 * kMiB);
  const std::size_t page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  // The first half of the 32 MiB window beyond the fill is populated; nothing was written.
  CHECK(eventually([&] {
    return resident_pages(array.data() + 16 * kMiB, 16 * kMiB) >= 16 * kMiB / page - 1;
  }));
  fault_ahead.stop();
  // Far beyond the window nothing was touched: the array's memory is not all taken.
  CHECK(resident_pages(array.data() + 128 * kMiB, 128 * kMiB) < 128 * kMiB / page / 2);
}

TEST_CASE("a whole-array request populates all of it") {
  if (!kernel_populates()) {
    WARN("this kernel cannot populate on request: nothing to observe");
    return;
  }
  std::vector<std::uint32_t> array;
  reserve_large(array, 24 * kMiB);
  const std::size_t bytes = array.capacity() * sizeof(std::uint32_t);
  FaultAhead fault_ahead(1);
  fault_ahead.track(0, array.data(), bytes, 0);
  fault_ahead.populate_whole(0);
  const std::size_t page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  CHECK(eventually([&] { return resident_pages(array.data(), bytes) >= bytes / page - 2; }));
}

// The explorer's pattern: several arrays appended to in turns, each reallocated as it
// grows (forget before, track after), the window moved on every append.
TEST_CASE("the filling thread's data survive population, growth and stop") {
  FaultAhead fault_ahead(3);
  std::vector<std::uint64_t> arrays[3];
  std::uint64_t value = 0;
  for (std::size_t step = 0; step < 3'000'000; ++step) {
    const std::size_t a = step % 3;
    std::vector<std::uint64_t>& v = arrays[a];
    if (v.size() == v.capacity()) {
      fault_ahead.forget(a);
      reserve_large(v, std::max<std::size_t>(1024, 2 * v.capacity()));
      fault_ahead.track(a, v.data(), v.capacity() * sizeof(std::uint64_t),
                        v.size() * sizeof(std::uint64_t));
    }
    v.push_back(value = value * 6364136223846793005u + 1442695040888963407u);
    fault_ahead.filled(a, v.size() * sizeof(std::uint64_t));
  }
  fault_ahead.stop();
  value = 0;
  bool intact = true;
  for (std::size_t step = 0; step < 3'000'000; ++step) {
    value = value * 6364136223846793005u + 1442695040888963407u;
    intact = intact && arrays[step % 3][step / 3] == value;
  }
  CHECK(intact);
  // Stopped, it may be used again.
  fault_ahead.track(0, arrays[0].data(), arrays[0].capacity() * sizeof(std::uint64_t), 0);
  fault_ahead.populate_whole(0);
}

}  // namespace
}  // namespace des
