#include "huge_pages.hpp"

#include <tbb/parallel_for.h>

#include <sys/mman.h>

#include <algorithm>
#include <cstdint>

namespace dexcube {

void advise_huge_pages(void* p, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  (void)madvise(p, bytes, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

void prefault(void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
  constexpr std::uintptr_t kPage = 4096;
  const auto first = reinterpret_cast<std::uintptr_t>(data), last = first + bytes;
  const std::uintptr_t begin = (first + kPage - 1) & ~(kPage - 1), end = last & ~(kPage - 1);
  if (end <= begin) return;
  const std::uintptr_t huge_begin = (first + kHugePage - 1) & ~(kHugePage - 1), huge_end = last & ~(kHugePage - 1);
  if (huge_end > huge_begin) advise_huge_pages(reinterpret_cast<void*>(huge_begin), huge_end - huge_begin);
  const std::size_t chunks = (end - begin + kHugePage - 1) / kHugePage;
  tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t i) {
    const std::uintptr_t a = begin + i * kHugePage, b = std::min(end, a + kHugePage);
    (void)madvise(reinterpret_cast<void*>(a), b - a, MADV_POPULATE_WRITE);
  });
#else
  (void)data;
  (void)bytes;
#endif
}

}  // namespace dexcube
