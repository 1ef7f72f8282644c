// Reserving a long vector on transparent huge pages, for the columns of an hour's recording: each
// 4 KiB page first touched costs a fault (about 5 µs on a virtual machine), a 2 MiB one 512 fewer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace chaserig {

// v.reserve(n), then asks the kernel to back the reserved storage's whole 2 MiB pages with huge
// pages before anything touches them (madvise MADV_HUGEPAGE; the kernels' default "madvise"
// policy gives them only where asked). A hint: where the kernel or platform declines, nothing
// changes but the number of page faults.
template <typename T>
void reserve_on_huge_pages(std::vector<T>& v, std::size_t n) {
  v.reserve(n);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;
  const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
  const std::uintptr_t end = begin + v.capacity() * sizeof(T);
  const std::uintptr_t from = (begin + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t to = end & ~(kHuge - 1);
  if (to > from) madvise(reinterpret_cast<void*>(from), to - from, MADV_HUGEPAGE);
#endif
}

}  // namespace chaserig
