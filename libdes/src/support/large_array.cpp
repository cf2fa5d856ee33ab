// Huge-page advice for large arrays (see large_array.h), given only when the tuning
// switch is on. O(1).

#include "des/support/large_array.h"

#include <sys/mman.h>

#include <cstdint>

#include "des/support/platform.h"

namespace des {

bool advise_large_array(void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  // Below a few huge pages the advice saves little and may cost a compaction.
  constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;
  if (bytes < 4 * kHuge || !platform::tuning_enabled()) return false;
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
  return end > begin && ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE) == 0;
#else
  (void)data;
  (void)bytes;
  return false;
#endif
}

}  // namespace des
