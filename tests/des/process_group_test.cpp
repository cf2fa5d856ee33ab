// The process group alone: one process owns every task and gathers only its own bytes,
// ranks of a larger group own disjoint tasks that cover all, the launch is read from
// the launchers' variables, and without a launcher the world is one process, MPI or not.

#include <catch2/catch.hpp>

#include <cstdlib>
#include <initializer_list>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "des/support/process_group.h"

namespace des {
namespace {

// A rank of a group of `size`, for the ownership rule alone.
class Rank final : public ProcessGroup {
 public:
  Rank(unsigned rank, unsigned size) : rank_(rank), size_(size) {}
  unsigned rank() const override { return rank_; }
  unsigned size() const override { return size_; }
  std::vector<std::string> all_gather(std::string_view) const override {
    throw std::logic_error("not gathered");
  }

 private:
  unsigned rank_, size_;
};

const char* const kLaunchVariables[] = {"OMPI_COMM_WORLD_SIZE", "OMPI_COMM_WORLD_RANK",
                                        "PMI_SIZE", "PMI_RANK", "PMIX_RANK"};

// Clears the launchers' variables, sets `set`, and restores them all when it goes.
class LaunchEnvironment {
 public:
  using Values = std::initializer_list<std::pair<const char*, const char*>>;
  explicit LaunchEnvironment(Values set) {
    for (const char* name : kLaunchVariables) {
      if (const char* value = std::getenv(name)) saved_[name] = value;
      ::unsetenv(name);
    }
    for (const auto& [name, value] : set) ::setenv(name, value, 1);
  }
  ~LaunchEnvironment() {
    for (const char* name : kLaunchVariables) ::unsetenv(name);
    for (const auto& [name, value] : saved_) ::setenv(name.c_str(), value.c_str(), 1);
  }
  LaunchEnvironment(const LaunchEnvironment&) = delete;
  LaunchEnvironment& operator=(const LaunchEnvironment&) = delete;

 private:
  std::map<std::string, std::string> saved_;
};

TEST_CASE("process group: one process owns everything and gathers itself") {
  const ProcessGroup& group = single_process();
  CHECK(group.rank() == 0);
  CHECK(group.size() == 1);
  CHECK(group.owned(4) == std::vector<std::size_t>{0, 1, 2, 3});
  CHECK(group.owned(0).empty());
  const std::string bytes("x\0y", 3);
  CHECK(group.all_gather(bytes) == std::vector<std::string>{bytes});
}

TEST_CASE("process group: the ranks own disjoint tasks that cover them all, evenly") {
  for (unsigned size : {1u, 2u, 3u, 7u})
    for (std::size_t count : {std::size_t{0}, std::size_t{1}, std::size_t{5}, std::size_t{100}}) {
      INFO(size << " ranks, " << count << " tasks");
      std::vector<int> owners(count, 0);
      for (unsigned r = 0; r < size; ++r) {
        const Rank rank(r, size);
        const std::vector<std::size_t> tasks = rank.owned(count);
        for (std::size_t k : tasks) {
          CHECK(rank.owner(k) == r);
          ++owners[k];
        }
        // Dealt in rounds: no rank has more than one task over another.
        CHECK(tasks.size() >= count / size);
        CHECK(tasks.size() <= count / size + 1);
      }
      for (std::size_t k = 0; k < count; ++k) CHECK(owners[k] == 1);
      // Each round of `size` tasks gives every rank one.
      for (std::size_t round = 0; round + size <= count; round += size) {
        std::vector<int> got(size, 0);
        for (std::size_t k = round; k < round + size; ++k) ++got[Rank(0, size).owner(k)];
        CHECK(got == std::vector<int>(size, 1));
      }
    }
}

TEST_CASE("process group: a period of the tasks does not fall to one rank") {
  // Every fourth task, on two ranks: k mod 2 would give them all to rank 0.
  const Rank rank(0, 2);
  std::size_t mine = 0;
  for (std::size_t k = 0; k < 400; k += 4) mine += rank.owner(k) == 0;
  CHECK(mine > 30);
  CHECK(mine < 70);
}

TEST_CASE("process group: the launch is read from the launchers' variables") {
  {
    const LaunchEnvironment none{};
    const Launch launch = launch_from_environment();
    CHECK_FALSE(launch.launched);
    CHECK(launch.size == 0);
  }
  {
    const LaunchEnvironment open_mpi(
        {{"OMPI_COMM_WORLD_SIZE", "4"}, {"OMPI_COMM_WORLD_RANK", "3"}});
    const Launch launch = launch_from_environment();
    CHECK(launch.launched);
    CHECK(launch.size == 4);
    CHECK(launch.rank == 3);
  }
  {
    const LaunchEnvironment hydra({{"PMI_SIZE", "2"}, {"PMI_RANK", "1"}});
    const Launch launch = launch_from_environment();
    CHECK(launch.launched);
    CHECK(launch.size == 2);
    CHECK(launch.rank == 1);
  }
  {
    const LaunchEnvironment pmix({{"PMIX_RANK", "5"}});
    const Launch launch = launch_from_environment();
    CHECK(launch.launched);
    CHECK(launch.size == 0);
    CHECK(launch.rank == 5);
  }
  {
    const LaunchEnvironment garbled({{"OMPI_COMM_WORLD_SIZE", "two"}});
    const Launch launch = launch_from_environment();
    CHECK(launch.launched);
    CHECK(launch.size == 0);
  }
}

TEST_CASE("process group: without a launcher the world is one process") {
  const LaunchEnvironment none{};
  const ProcessWorld world;
  CHECK(world.rank() == 0);
  CHECK(world.size() == 1);
  CHECK(world.all_gather("abc") == std::vector<std::string>{"abc"});
}

TEST_CASE("process group: the build says whether it has MPI") {
  CHECK(mpi_built() == static_cast<bool>(DES_MPI_BUILT));
}

// With MPI the world would be joined, which takes a launcher's server to answer.
#if !DES_MPI_BUILT
TEST_CASE("process group: a build without MPI refuses to be one of several processes") {
  const LaunchEnvironment two({{"OMPI_COMM_WORLD_SIZE", "2"}, {"OMPI_COMM_WORLD_RANK", "0"}});
  CHECK_THROWS_WITH(ProcessWorld(), Catch::Contains("built without MPI"));
  const LaunchEnvironment one({{"OMPI_COMM_WORLD_SIZE", "1"}});
  CHECK(ProcessWorld().size() == 1);
}
#endif

}  // namespace
}  // namespace des
