#include "common/integer_median.h"

#include <cstdint>

#include "common/pixel_loops.h"

namespace divertrack {

DIVERTRACK_PIXEL_LOOP int CountAtMost(const uint32_t *values, int n, uint32_t bound) {
  int count = 0;
  for (int i = 0; i < n; ++i)
    count += values[i] <= bound;
  return count;
}

uint32_t IntegerMedian(const uint32_t *values, int n, uint32_t hint) {
  if (n <= 0)
    return 0;
  const int needed = n / 2 + 1;  // values at most the median, counting it
  // Bracket the median (it lies in [lo, hi]) by steps doubling away from the hint.
  uint32_t lo = 0, hi = UINT32_MAX;
  if (CountAtMost(values, n, hint) >= needed) {
    hi = hint;
    for (uint32_t step = 1; hi > 0; step *= 2) {
      const uint32_t probe = hi > step ? hi - step : 0;
      if (CountAtMost(values, n, probe) < needed) {
        lo = probe + 1;
        break;
      }
      hi = probe;
      if (probe == 0)
        return 0;
    }
  } else {
    lo = hint + 1;
    for (uint32_t step = 1;; step *= 2) {
      const uint32_t probe = UINT32_MAX - lo > step ? lo + step : UINT32_MAX;
      if (CountAtMost(values, n, probe) >= needed) {
        hi = probe;
        break;
      }
      lo = probe + 1;
    }
  }
  while (lo < hi) {
    const uint32_t mid = lo + (hi - lo) / 2;
    if (CountAtMost(values, n, mid) >= needed)
      hi = mid;
    else
      lo = mid + 1;
  }
  return lo;
}

}  // namespace divertrack
