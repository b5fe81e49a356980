#include "apfm/large_page_allocator.h"

#include <sys/mman.h>

#include <cstdint>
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

void adviseHugePages(void* p, std::size_t bytes) noexcept {
  constexpr std::uintptr_t kHugePage = LargePageAllocator<char>::kHugePage;
  const auto from = (reinterpret_cast<std::uintptr_t>(p) + kHugePage - 1) / kHugePage * kHugePage;
  const auto to = (reinterpret_cast<std::uintptr_t>(p) + bytes) / kHugePage * kHugePage;
  if (to > from) (void)::madvise(reinterpret_cast<void*>(from), to - from, MADV_HUGEPAGE);
}

void releasePages(void* p, std::size_t bytes) noexcept {
  constexpr std::uintptr_t kPage = 4096;
  const auto from = (reinterpret_cast<std::uintptr_t>(p) + kPage - 1) / kPage * kPage;
  const auto to = (reinterpret_cast<std::uintptr_t>(p) + bytes) / kPage * kPage;
  if (to > from) (void)::madvise(reinterpret_cast<void*>(from), to - from, MADV_DONTNEED);
}

}  // namespace apfm
