// The executables' allocation policy (allocation_policy.hpp): a replacement operator new that
// puts blocks of 1 MiB and more on whole 2 MiB pages advised for transparent huge pages, and
// glibc's options that keep freed blocks in the heap. Under the sanitizers, which track their own
// operator new, only the latter.
#include "experiments/allocation_policy.hpp"

#include <cstdint>
#include <cstdlib>
#include <new>

#if defined(__GLIBC__)
#include <malloc.h>
#endif
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace chaserig::experiments {

void reuse_freed_memory() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest (HEAP_MAX_SIZE / 2)
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}

}  // namespace chaserig::experiments

#if defined(__linux__) && defined(MADV_HUGEPAGE) && !defined(CHASERIG_SANITIZER_ALLOCATOR)
// The kernels' default THP policy ("madvise") gives huge pages only to ranges advised, and only
// where a whole aligned 2 MiB lies inside one: a block from malloc seldom holds more than one.
// Aligned and rounded up to whole huge pages, a column of an hour's recording takes 12 faults
// instead of 5,000, and the rounding costs at most one page's zeroing. The default operator
// delete frees with free(), which takes aligned_alloc's blocks too; new[], nothrow new and their
// deletes default to these.
void* operator new(std::size_t size) {
  constexpr std::size_t kHuge = std::size_t{1} << 21;
  constexpr std::size_t kLarge = std::size_t{1} << 20;
  void* p = nullptr;
  if (size >= kLarge && size <= SIZE_MAX - kHuge) {
    const std::size_t rounded = (size + kHuge - 1) & ~(kHuge - 1);
    p = std::aligned_alloc(kHuge, rounded);
    if (p != nullptr) madvise(p, rounded, MADV_HUGEPAGE);  // a hint; refused, nothing changes
  }
  if (p == nullptr) p = std::malloc(size == 0 ? 1 : size);
  while (p == nullptr) {
    std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) throw std::bad_alloc();
    handler();
    p = std::malloc(size == 0 ? 1 : size);
  }
  return p;
}
#endif
