// An allocator for the big arrays of a search (nodes, heap, key table, states): above 2 MB it
// maps memory with transparent huge pages (madvise), so that a plan in a fresh process does
// not spend a third of its time in page faults (measured: 5,400 faults and 31 of 78 ms in the
// kernel for the thesis's experiment 4). Below that, and off Linux, it is std::allocator.
#pragma once

#include <cstddef>
#include <memory>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace skillforge {

template <class T>
struct LargePageAllocator {
  using value_type = T;
  static constexpr std::size_t kHuge = std::size_t(2) << 20;

  LargePageAllocator() = default;
  template <class U>
  LargePageAllocator(const LargePageAllocator<U>&) {}

  static std::size_t mapped(std::size_t n) { return (n * sizeof(T) + kHuge - 1) / kHuge * kHuge; }

  T* allocate(std::size_t n) {
#if defined(__linux__)
    if (n * sizeof(T) >= kHuge) {
      void* p = mmap(nullptr, mapped(n), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if (p == MAP_FAILED) throw std::bad_alloc();
      madvise(p, mapped(n), MADV_HUGEPAGE);  // a hint: without THP it is ordinary memory
      return static_cast<T*>(p);
    }
#endif
    return std::allocator<T>().allocate(n);
  }
  void deallocate(T* p, std::size_t n) {
#if defined(__linux__)
    if (n * sizeof(T) >= kHuge) {
      munmap(p, mapped(n));
      return;
    }
#endif
    std::allocator<T>().deallocate(p, n);
  }
  template <class U>
  bool operator==(const LargePageAllocator<U>&) const { return true; }
  template <class U>
  bool operator!=(const LargePageAllocator<U>&) const { return false; }
};

}  // namespace skillforge
