#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "common/integer_median.h"

using divertrack::CountAtMost;
using divertrack::IntegerMedian;

namespace {

uint32_t ByNthElement(std::vector<uint32_t> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

TEST(IntegerMedian, MatchesASelectionOverEveryRangeAndCount) {
  std::mt19937 rng(7);
  // Block sums of 1x1 to 21x21 pixels (the silhouette extractor's blocks up to 3840 wide).
  for (uint32_t max_value : {255u, 255u * 4, 255u * 16, 255u * 100, 255u * 441}) {
    for (int n : {1, 2, 3, 180, 181, 21600}) {
      std::vector<uint32_t> v(n);
      // Uniform values, and values crowded into a few adjacent ones (flat water).
      for (int crowded = 0; crowded < 2; ++crowded) {
        const uint32_t base = rng() % (max_value + 1);
        for (uint32_t &x : v)
          x = crowded ? std::min<uint32_t>(max_value, base + rng() % 3)
                      : uint32_t(rng() % (max_value + 1));
        const uint32_t expected = ByNthElement(v);
        ASSERT_EQ(IntegerMedian(v.data(), n), expected)
            << "max " << max_value << " n " << n << " crowded " << crowded;
        // A guess only changes the search's path: far below, far above, close, exact.
        for (uint32_t hint : {0u, max_value, 0xffffffffu, expected, expected + 1,
                              expected > 0 ? expected - 1 : 0u, uint32_t(rng() % (max_value + 1))})
          ASSERT_EQ(IntegerMedian(v.data(), n, hint), expected) << "hint " << hint;
      }
    }
  }
}

TEST(IntegerMedian, TheExtremesAndAConstant) {
  std::vector<uint32_t> v = {4080, 0, 4080};
  EXPECT_EQ(IntegerMedian(v.data(), 3), 4080u);
  v = {0, 0, 4080};
  EXPECT_EQ(IntegerMedian(v.data(), 3), 0u);
  v = {0xffffffffu, 1, 0xfffffffeu};  // no overflow at the top of the range
  EXPECT_EQ(IntegerMedian(v.data(), 3), 0xfffffffeu);
  v.assign(1000, 17);
  EXPECT_EQ(IntegerMedian(v.data(), 1000), 17u);
  EXPECT_EQ(IntegerMedian(v.data(), 0), 0u);
}

TEST(CountAtMost, CountsTheBoundItself) {
  const std::vector<uint32_t> v = {5, 3, 9, 3, 0};
  EXPECT_EQ(CountAtMost(v.data(), 5, 3), 3);
  EXPECT_EQ(CountAtMost(v.data(), 5, 2), 1);
  EXPECT_EQ(CountAtMost(v.data(), 5, 9), 5);
  EXPECT_EQ(CountAtMost(v.data(), 0, 9), 0);
}
