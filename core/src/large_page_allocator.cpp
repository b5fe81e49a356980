#include "apfm/large_page_allocator.h"

#include <sys/mman.h>

#include <cstdlib>

namespace apfm {

void* allocateLargePages(std::size_t bytes) {
  constexpr std::size_t kHugePage = LargePageAllocator<char>::kHugePage;
  void* p = std::aligned_alloc(kHugePage, bytes);
  if (!p) throw std::bad_alloc();
  // A hint: where the kernel has no transparent huge pages, the block is plain memory.
  (void)::madvise(p, bytes, MADV_HUGEPAGE);
  return p;
}

void freeLargePages(void* p) noexcept { std::free(p); }

}  // namespace apfm
