// How the chaserig executables allocate (allocation_policy.cpp, linked into the executables, not
// the libraries): large blocks on transparent huge pages, freed memory kept for reuse.
#pragma once

// The sanitizers keep their own operator new and allocator, so under them the replacement
// operator new is left out (CMake's CHASERIG_SANITIZE sets CHASERIG_SANITIZED; GCC and Clang
// each also say so themselves, in their own way).
#if defined(CHASERIG_SANITIZED) || defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define CHASERIG_SANITIZER_ALLOCATOR 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define CHASERIG_SANITIZER_ALLOCATOR 1
#endif
#endif

namespace chaserig::experiments {

#if defined(CHASERIG_SANITIZER_ALLOCATOR)
inline constexpr bool kSanitizerAllocator = true;
#else
inline constexpr bool kSanitizerAllocator = false;
#endif

// A first-touched 4 KiB page costs a fault, 5-13 us each on a virtual machine: an hour's fit
// touches about 150 MiB. glibc maps each block of 128 KiB and more on its own and unmaps it when
// freed (a threshold that rises only after such a free), and returns the heap's free top, so every
// column a fit frees and allocates again is faulted in afresh. From here blocks up to 32 MiB (an
// hour's column at 240 Hz) come from the heap and stay there when freed. For the short-lived
// commands on files; the peak footprint is unchanged.
void reuse_freed_memory();

}  // namespace chaserig::experiments
