#pragma once
// Stopping a long operation from outside, for a front end whose user may stop it (the
// Python module on Ctrl-C): a flag the caller owns, watched by the product explorer,
// which every product-based operation (composition, synthesis, the checks) runs in the
// caller's thread, by supcon's fixpoint once per round, by the symbolic engine once
// per image sweep, by parallel_for once per index (in every worker), by minimisation,
// supervisor reduction and the formation's simulation at their outer loops. The explorer reads it once per 65536 new product states, which costs
// nothing measurable (docs/benchmarks.md). The other phases of an operation run to
// their end.

#include <atomic>

namespace des {

static_assert(std::atomic<bool>::is_always_lock_free,
              "a signal handler must be able to raise the stop flag");

/// While alive, the product explorations of this thread throw Interrupted at their next
/// check once `flag` is true; a signal handler may set it. Scopes nest: the innermost
/// one's flag counts.
class StopScope {
 public:
  explicit StopScope(const std::atomic<bool>& flag);
  ~StopScope();
  StopScope(const StopScope&) = delete;
  StopScope& operator=(const StopScope&) = delete;

 private:
  const std::atomic<bool>* outer_;
};

/// Throws Interrupted when the flag of this thread's innermost StopScope is set.
void throw_if_stop_requested();

/// The flag of this thread's innermost StopScope, or null: parallel_for hands it to its
/// workers, which then stop at their next index once it is set.
const std::atomic<bool>* current_stop_flag();

}  // namespace des
