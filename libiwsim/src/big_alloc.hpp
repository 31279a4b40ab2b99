// SPDX-License-Identifier: MIT
// An allocator for the world's large per-robot arrays (models, states, scratch). Blocks of 1 MiB
// or more are aligned to 2 MiB and offered to the kernel for transparent huge pages
// (madvise MADV_HUGEPAGE), so a step's passes over a thousand robots walk a few huge pages
// instead of hundreds of small ones: fewer TLB misses, about 4% on crowd-1000. Smaller blocks come
// from operator new. Where memory lies never changes a result.
#pragma once
#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace iws {

template <class T>
struct BigAlloc {
  using value_type = T;
  static constexpr size_t kBig = size_t(1) << 20;   // bytes from which a block is "large"
  static constexpr size_t kHuge = size_t(2) << 20;  // a huge page

  BigAlloc() = default;
  template <class U>
  BigAlloc(const BigAlloc<U>&) {}

  T* allocate(size_t n) {
    const size_t bytes = n * sizeof(T);
    if (bytes < kBig) return static_cast<T*>(::operator new(bytes, std::align_val_t(alignof(T))));
    const size_t size = (bytes + kHuge - 1) / kHuge * kHuge;
    void* p = std::aligned_alloc(kHuge, size);
    if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    madvise(p, size, MADV_HUGEPAGE);  // a hint: refused or unsupported changes nothing
#endif
    return static_cast<T*>(p);
  }
  void deallocate(T* p, size_t n) {
    if (n * sizeof(T) < kBig) ::operator delete(p, std::align_val_t(alignof(T)));
    else std::free(p);
  }
  friend bool operator==(const BigAlloc&, const BigAlloc&) { return true; }
  friend bool operator!=(const BigAlloc&, const BigAlloc&) { return false; }
};

template <class T>
using BigVector = std::vector<T, BigAlloc<T>>;

}  // namespace iws
