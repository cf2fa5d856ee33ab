// One BuDDy session at a time, its errors as exceptions (see bdd_session.h).

#include "symbolic/bdd_session.h"

#include <algorithm>
#include <exception>
#include <stdexcept>
#include <string>

#include "des/support/error.h"

namespace des::detail {

namespace {

std::mutex& session_mutex() {
  static std::mutex mutex;
  return mutex;
}

// Written only while the session lock is held.
std::size_t peak = 0;
std::size_t limit = 0;

// BuDDy's default handler prints and exits. Every BuDDy frame has unwind tables on
// this platform, so the exception crosses them; the session is torn down with bdd_done
// before BuDDy is used again. While an exception is already in flight (destructors
// releasing their references), errors are ignored.
void on_error(int code) {
  if (std::uncaught_exceptions() > 0) return;
  if (code == BDD_NODENUM || code == BDD_MEMORY)
    throw ResourceLimit("the BDD node table is full (" + std::to_string(limit) +
                        " nodes): the symbolic engine cannot represent this problem "
                        "within its node limit");
  throw std::logic_error(std::string("BDD package: ") + bdd_errstring(code));
}

// After a collection, the nodes still in use are the live ones.
void on_collection(int before, bddGbcStat* stat) {
  if (!before) peak = std::max(peak, static_cast<std::size_t>(stat->nodes - stat->freenodes));
}

}  // namespace

BddSession::BddSession(int variables, std::size_t max_nodes)
    : lock_(session_mutex()), max_nodes_(max_nodes == 0 ? kDefaultMaxNodes : max_nodes) {
  peak = 0;
  limit = max_nodes_;
  const int initial_nodes = static_cast<int>(std::min<std::size_t>(max_nodes_, 1 << 14));
  if (bdd_init(initial_nodes, std::max(initial_nodes / 8, 64)) < 0) throw std::bad_alloc();
  bdd_error_hook(on_error);
  bdd_gbc_hook(on_collection);
  bdd_resize_hook(nullptr);
  bdd_reorder_verbose(0);
  try {
    // Variables first: bdd_done frees their tables whatever fails after.
    bdd_setvarnum(std::max(variables, 1));
    // BuDDy rounds the initial table up to a prime, which may pass a small limit, and
    // wants the limit above the table.
    const std::size_t most = std::max<std::size_t>(max_nodes_, static_cast<std::size_t>(bdd_getallocnum()) + 1);
    bdd_setmaxnodenum(static_cast<int>(std::min<std::size_t>(most, 1u << 30)));
    // Growth in large steps keeps the number of rehashes small for large problems.
    bdd_setmaxincrease(1 << 22);
    // Caches of one entry per 8 nodes, growing with the table.
    bdd_setcacheratio(8);
  } catch (...) {
    bdd_done();
    throw;
  }
}

BddSession::~BddSession() { bdd_done(); }

std::size_t BddSession::peak_nodes() const {
  return std::max(peak, static_cast<std::size_t>(bdd_getnodenum()));
}

}  // namespace des::detail
