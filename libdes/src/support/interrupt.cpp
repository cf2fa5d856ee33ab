#include "des/support/interrupt.h"

#include "des/support/error.h"

namespace des {

namespace {
thread_local const std::atomic<bool>* stop_flag = nullptr;
}  // namespace

StopScope::StopScope(const std::atomic<bool>& flag) : outer_(stop_flag) { stop_flag = &flag; }

StopScope::~StopScope() { stop_flag = outer_; }

const std::atomic<bool>* current_stop_flag() { return stop_flag; }

void throw_if_stop_requested() {
  if (stop_flag && stop_flag->load(std::memory_order_relaxed))
    throw Interrupted("interrupted");
}

}  // namespace des
