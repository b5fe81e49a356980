#pragma once

#include <cstddef>
#include <new>

namespace apfm {

/// `bytes` (a multiple of 2 MB) aligned to 2 MB, offered to the kernel as huge pages; throws
/// std::bad_alloc. Freed with freeLargePages.
void* allocateLargePages(std::size_t bytes);
void freeLargePages(void* p) noexcept;
/// Gives the system back the whole pages of [p, p + bytes) (room a buffer reserved and never
/// filled; a huge page half used is split): they read as zeros if touched again.
void releasePages(void* p, std::size_t bytes) noexcept;

/// Offers the whole 2 MB pages of [p, p + bytes) to the kernel as transparent huge pages (a hint;
/// memory already touched keeps its pages): for a big buffer of another allocator, reserved and
/// not yet filled, such as a vector of a run's frames.
void adviseHugePages(void* p, std::size_t bytes) noexcept;

/// A std::allocator for buffers of tens of MB filled once (a long bag's scans): blocks of
/// `kLargeBytes` or more are aligned to 2 MB and offered to the kernel as transparent huge pages
/// (madvise; a hint, where the kernel has them), so that filling 50 MB takes 25 page faults
/// instead of 12,000, which on a virtual machine cost more than the copy itself. Smaller blocks
/// are plain operator new.
template <typename T>
class LargePageAllocator {
 public:
  using value_type = T;
  static constexpr std::size_t kLargeBytes = std::size_t{4} << 20;
  static constexpr std::size_t kHugePage = std::size_t{2} << 20;

  LargePageAllocator() = default;
  template <typename U>
  LargePageAllocator(const LargePageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kLargeBytes) return static_cast<T*>(::operator new(bytes));
    return static_cast<T*>(allocateLargePages((bytes + kHugePage - 1) / kHugePage * kHugePage));
  }

  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) < kLargeBytes) {
      ::operator delete(p);
    } else {
      freeLargePages(p);
    }
  }

  template <typename U>
  bool operator==(const LargePageAllocator<U>&) const noexcept {
    return true;
  }
};

}  // namespace apfm
