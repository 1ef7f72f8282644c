// reserve_on_huge_pages: the capacity asked for, the contents kept, whether or not the kernel
// gives huge pages (only the number of page faults may differ).
#include "fitting/core/huge_pages.hpp"

#include <gtest/gtest.h>

namespace chaserig {
namespace {

TEST(HugePages, ReservesWhatIsAskedAndKeepsTheContents) {
  std::vector<double> v = {1.0, 2.0, 3.0};
  reserve_on_huge_pages(v, std::size_t{1} << 20);  // 8 MiB: whole huge pages inside
  EXPECT_GE(v.capacity(), std::size_t{1} << 20);
  EXPECT_EQ(v, (std::vector<double>{1.0, 2.0, 3.0}));
  v.resize(std::size_t{1} << 20, 4.0);
  EXPECT_EQ(v.back(), 4.0);
  std::vector<int> small;
  reserve_on_huge_pages(small, 10);  // under one huge page: only reserved
  EXPECT_GE(small.capacity(), 10u);
}

}  // namespace
}  // namespace chaserig
