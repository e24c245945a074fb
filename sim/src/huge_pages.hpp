#pragma once
// Allocator for the engine's large per-particle and per-cell arrays: blocks of 2 MiB or more are aligned to
// 2 MiB and advised as transparent huge pages (Linux MADV_HUGEPAGE), so that the random accesses of a large
// system (N >= 1e5: hundreds of MB) do not miss the TLB at nearly every event. Elsewhere, or for small blocks,
// it is plain operator new.
#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace roughcool::sim::detail {

template <class T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t huge = std::size_t{2} << 20;

  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

  static constexpr std::align_val_t small_alignment{alignof(T) > 64 ? alignof(T) : 64};

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < huge) return static_cast<T*>(::operator new(bytes, small_alignment));
    const std::size_t rounded = (bytes + huge - 1) / huge * huge;
    void* p = std::aligned_alloc(huge, rounded);
    if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    madvise(p, rounded, MADV_HUGEPAGE);  // advice only: failure leaves ordinary pages
#endif
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) < huge)
      ::operator delete(p, small_alignment);
    else
      std::free(p);
  }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept { return true; }
};

template <class T>
using big_vector = std::vector<T, HugePageAllocator<T>>;

}  // namespace roughcool::sim::detail
