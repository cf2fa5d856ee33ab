#pragma once
// Ranks of one process group as threads of this process, for the tests of what is
// spread over processes (des/support/process_group.h): all_gather waits until every rank has put
// its bytes, and may lose one rank's on the way (to see the loss refused).

#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "des/support/process_group.h"

class ThreadWorld {
 public:
  explicit ThreadWorld(unsigned size, std::optional<unsigned> lose = std::nullopt)
      : size_(size), lose_(lose), slots_(size) {}

  class Rank final : public des::ProcessGroup {
   public:
    Rank(ThreadWorld& world, unsigned rank) : world_(world), rank_(rank) {}
    unsigned rank() const override { return rank_; }
    unsigned size() const override { return world_.size_; }
    std::vector<std::string> all_gather(std::string_view local) const override {
      return world_.gather(rank_, local);
    }

   private:
    ThreadWorld& world_;
    unsigned rank_;
  };

  // Runs run(rank) on every rank at once; the results in rank order. A rank that throws
  // releases the others from their all-gather, and the first failure is rethrown.
  template <class Run>
  auto on_all(const Run& run) -> std::vector<decltype(run(std::declval<const Rank&>()))> {
    std::vector<decltype(run(std::declval<const Rank&>()))> results(size_);
    std::vector<std::exception_ptr> failures(size_);
    std::vector<std::thread> threads;
    for (unsigned r = 0; r < size_; ++r)
      threads.emplace_back([&, r] {
        const Rank rank(*this, r);
        try {
          results[r] = run(rank);
        } catch (...) {
          failures[r] = std::current_exception();
          const std::lock_guard<std::mutex> lock(mutex_);
          broken_ = true;
          changed_.notify_all();
        }
      });
    for (std::thread& thread : threads) thread.join();
    for (const std::exception_ptr& failure : failures)
      if (failure) std::rethrow_exception(failure);
    return results;
  }

 private:
  std::vector<std::string> gather(unsigned rank, std::string_view local) {
    std::unique_lock<std::mutex> lock(mutex_);
    slots_[rank] = std::string(local);
    const std::size_t round = round_;
    if (++arrived_ == size_) {
      gathered_ = slots_;
      if (lose_) gathered_[*lose_].clear();
      arrived_ = 0;
      ++round_;
      changed_.notify_all();
    } else {
      changed_.wait(lock, [&] { return round_ != round || broken_; });
      if (round_ == round) throw std::runtime_error("another rank failed");
    }
    return gathered_;
  }

  unsigned size_;
  std::optional<unsigned> lose_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::string> slots_, gathered_;
  unsigned arrived_ = 0;
  std::size_t round_ = 0;
  bool broken_ = false;
};
