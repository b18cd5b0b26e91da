#include "core/fresh_memory.hpp"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace stipple {

namespace {
constexpr uintptr_t kHugePage = uintptr_t{1} << 21;
}

void ReadPages::releaseBefore(const void* end) {
  const uintptr_t begin = (next_ + kHugePage - 1) & ~(kHugePage - 1);
  const uintptr_t last = reinterpret_cast<uintptr_t>(end) & ~(kHugePage - 1);
  if (last <= begin) return;
#if defined(__linux__)
  // Private anonymous memory reads as zeros after this; nothing of it is read again.
  madvise(reinterpret_cast<void*>(begin), last - begin, MADV_DONTNEED);
#endif
  next_ = last;
}

void adviseHugePages(const void* data, size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (data == nullptr || bytes < 2 * kHugePage) return;
  const uintptr_t begin = (reinterpret_cast<uintptr_t>(data) + kHugePage - 1) & ~(kHugePage - 1);
  const uintptr_t end = (reinterpret_cast<uintptr_t>(data) + bytes) & ~(kHugePage - 1);
  // Only advice: where the kernel has no huge pages, memory is mapped as before.
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

}  // namespace stipple
