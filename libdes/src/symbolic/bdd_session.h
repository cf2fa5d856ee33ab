#pragma once
// The BuDDy package as one session at a time: BuDDy keeps its node table, caches and
// hooks in globals, so a session holds a process-wide lock for its life. Its errors
// become exceptions (a full node table is ResourceLimit), its own printing is silenced,
// and the peak of the node table is sampled at every garbage collection.

#include <bdd.h>

#include <cstddef>
#include <mutex>

namespace des::detail {

class BddSession {
 public:
  /// `variables` BDD variables; at most `max_nodes` nodes in the table (0: the default,
  /// kDefaultMaxNodes).
  BddSession(int variables, std::size_t max_nodes);
  ~BddSession();
  BddSession(const BddSession&) = delete;
  BddSession& operator=(const BddSession&) = delete;

  /// The most live nodes after a garbage collection, or the nodes in use now (live or
  /// awaiting collection) when that is more.
  std::size_t peak_nodes() const;
  std::size_t max_nodes() const { return max_nodes_; }

  /// 2^25 nodes of 20 bytes: with the operation caches, under 1 GiB.
  static constexpr std::size_t kDefaultMaxNodes = std::size_t{1} << 25;

 private:
  std::unique_lock<std::mutex> lock_;
  std::size_t max_nodes_;
};

}  // namespace des::detail
