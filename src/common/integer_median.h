// The median of small non-negative integers (block sums of pixels), exactly and in linear
// time: a count of the values' high bits finds the bin that holds the median's rank, and a
// count of the low bits of the values in that bin finds it within the bin. A selection
// (std::nth_element) costs several times more, most where most values are alike (flat
// water puts nearly all of a frame's contrasts in one bin).
#pragma once

#include <cstdint>
#include <vector>

namespace divertrack {

class IntegerMedian {
 public:
  IntegerMedian() = default;
  // Values will lie in [0, max_value].
  explicit IntegerMedian(uint32_t max_value);
  // The element of rank n / 2 (the upper median for even n) of values[0..n); 0 for n = 0.
  // Allocates nothing.
  uint32_t operator()(const uint32_t *values, int n);

 private:
  int low_bits_ = 0;
  std::vector<int> high_counts_, low_counts_;
};

}  // namespace divertrack
