// The chaserig executable's allocation policy: large blocks start on a 2 MiB page advised for
// huge pages, small ones are plain, and freed blocks stay in the heap for reuse.
#include "experiments/allocation_policy.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace chaserig::experiments {
namespace {

constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;

// The sanitizers keep their own operator new and allocator: neither half of the policy applies.
constexpr bool kSanitized = kSanitizerAllocator;

// The VmFlags line of /proc/self/smaps for the mapping holding p ("" when not found).
std::string vm_flags_at(const void* p) {
  std::ifstream smaps("/proc/self/smaps");
  const auto at = reinterpret_cast<std::uintptr_t>(p);
  bool inside = false;
  for (std::string line; std::getline(smaps, line);) {
    std::uintptr_t from = 0, to = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> from >> dash >> to && dash == '-') {
      inside = from <= at && at < to;
    } else if (inside && line.rfind("VmFlags:", 0) == 0) {
      return line;
    }
  }
  return "";
}

TEST(AllocationPolicy, LargeBlocksStartOnAHugePageAdvisedForHugePages) {
  if (kSanitized) GTEST_SKIP() << "built with a sanitizer: operator new is the sanitizer's";
  std::vector<double> column(300'000, 1.5);  // 2.4 MB, as a 20-minute column at 240 Hz
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(column.data()) % kHuge, 0u);
  EXPECT_EQ(column.back(), 1.5);
#if defined(__linux__)
  EXPECT_NE(vm_flags_at(column.data()).find(" hg"), std::string::npos)
      << vm_flags_at(column.data());
#endif
  const auto array = std::make_unique<char[]>(std::size_t{3} << 20);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(array.get()) % kHuge, 0u);
}

TEST(AllocationPolicy, SmallBlocksAndNothrowNewStillWork) {
  const auto small = std::make_unique<int[]>(10);
  small[9] = 7;
  EXPECT_EQ(small[9], 7);
  char* p = new (std::nothrow) char[std::size_t{5} << 20];
  ASSERT_NE(p, nullptr);
  p[(std::size_t{5} << 20) - 1] = 'x';
  delete[] p;
}

#if defined(__GLIBC__)
TEST(AllocationPolicy, FreedBlocksStayInTheHeap) {
  if (kSanitized) GTEST_SKIP() << "built with a sanitizer: the allocator is the sanitizer's";
  reuse_freed_memory();
  const std::size_t before = mallinfo2().fordblks;
  {
    std::vector<char> block(std::size_t{8} << 20, 'a');  // mapped on its own by default
    EXPECT_EQ(block.back(), 'a');
  }
  EXPECT_GE(mallinfo2().fordblks, before + (std::size_t{8} << 20));
}
#endif

}  // namespace
}  // namespace chaserig::experiments
