// Memory for the paving's box stores: huge pages where Linux gives them.
// Operating-system code only; the paver's results do not depend on it.
//
// Fresh memory costs a page fault per 4 KiB page on first write, which is
// slow on some virtual machines (this project's among them): an epsilon =
// 0.01 paving writes about 50 MB of boxes, 19k faults in 4 KiB pages.
// Large blocks are therefore asked for huge pages (2 MiB, where Linux gives
// them; docs/performance.md has the counts and times); the contents and
// the results are the same without.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>

namespace dexcube {

inline constexpr std::size_t kHugePage = std::size_t{1} << 21;

// madvise(MADV_HUGEPAGE) on Linux; nothing elsewhere. Errors are ignored:
// the advice only changes how fast the memory is.
void advise_huge_pages(void* p, std::size_t bytes);

// Populates [data, data + bytes) for writing in parallel 2 MiB chunks
// (Linux's MADV_POPULATE_WRITE; its contents are not changed), so that its
// page faults are not taken one by one by a serial write after it. Its
// whole 2 MiB pages are first asked for huge pages. Nothing elsewhere.
void prefault(void* data, std::size_t bytes);

// std::allocator, but blocks of 1 MiB and more are 2 MiB aligned, rounded up
// to whole 2 MiB pages, and asked for huge pages.
template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) {}

  static bool huge(std::size_t n) { return n * sizeof(T) >= kHugePage / 2; }
  static std::size_t rounded(std::size_t n) { return (n * sizeof(T) + kHugePage - 1) / kHugePage * kHugePage; }

  T* allocate(std::size_t n) {
    if (!huge(n)) return std::allocator<T>().allocate(n);
    void* p = std::aligned_alloc(kHugePage, rounded(n));
    if (!p) throw std::bad_alloc();
    advise_huge_pages(p, rounded(n));
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) {
    if (!huge(n)) std::allocator<T>().deallocate(p, n);
    else std::free(p);
  }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const { return true; }
};

}  // namespace dexcube
