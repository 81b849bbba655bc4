#pragma once
/// Transparent huge pages for the meshers' big per-point arrays: one page fault per
/// 2 MiB instead of per 4 KiB, and fewer TLB misses on their scattered reads.
#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace sdmesh::detail {

/// Asks the kernel (Linux; elsewhere a no-op) to back the whole 2 MiB pages inside
/// [data, data + bytes) with huge pages. Call before the first touch; a hint only.
inline void advise_huge_pages(const void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;
  if (bytes < 2 * kHuge) return;
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

/// v.assign(n, value) on memory advised for huge pages.
template <class T>
void assign_huge(std::vector<T>& v, std::size_t n, const T& value) {
  v.clear();
  v.shrink_to_fit();
  v.reserve(n);
  advise_huge_pages(v.data(), n * sizeof(T));
  v.assign(n, value);
}

}  // namespace sdmesh::detail
