#include "common/integer_median.h"

#include <algorithm>

namespace divertrack {

namespace {

constexpr int kHighBins = 256;

// The bin of the histogram h[0..bins) that holds the value of rank `rank`, and how many
// values lie in the bins below it.
int BinOfRank(const int *h, int bins, int rank, int *below) {
  int b = 0, count = 0;
  while (b < bins - 1 && count + h[b] <= rank)
    count += h[b++];
  *below = count;
  return b;
}

}  // namespace

IntegerMedian::IntegerMedian(uint32_t max_value) {
  while ((max_value >> low_bits_) >= uint32_t(kHighBins))
    ++low_bits_;
  high_counts_.assign(kHighBins, 0);
  low_counts_.assign(size_t(1) << low_bits_, 0);
}

uint32_t IntegerMedian::operator()(const uint32_t *values, int n) {
  if (n <= 0 || high_counts_.empty())
    return 0;
  const int rank = n / 2;
  int *high = high_counts_.data(), *low = low_counts_.data();
  std::fill(high, high + kHighBins, 0);
  for (int i = 0; i < n; ++i)
    ++high[std::min<uint32_t>(values[i] >> low_bits_, kHighBins - 1)];
  int below = 0;
  const int bin = BinOfRank(high, kHighBins, rank, &below);
  if (low_bits_ == 0)
    return uint32_t(bin);
  const int low_bins = 1 << low_bits_;
  const uint32_t mask = uint32_t(low_bins - 1);
  std::fill(low, low + low_bins, 0);
  for (int i = 0; i < n; ++i)
    if (std::min<uint32_t>(values[i] >> low_bits_, kHighBins - 1) == uint32_t(bin))
      ++low[values[i] & mask];
  int below_low = 0;
  const int within = BinOfRank(low, low_bins, rank - below, &below_low);
  return (uint32_t(bin) << low_bits_) | uint32_t(within);
}

}  // namespace divertrack
