#include "gait/spectral_peak.h"

#include <algorithm>
#include <cmath>

namespace divertrack {

double InterpolatedPeak(const double *power, int bins, int lo, int hi) {
  lo = std::max(lo, 0);
  hi = std::min(hi, bins - 1);
  if (lo > hi)
    return -1.0;
  int k = lo;
  for (int i = lo + 1; i <= hi; ++i)
    if (power[i] > power[k])
      k = i;
  if (k == 0 || k == bins - 1)
    return k;
  const double tiny = 1e-300;
  const double a = std::log(power[k - 1] + tiny), b = std::log(power[k] + tiny),
               c = std::log(power[k + 1] + tiny);
  const double denom = a - 2.0 * b + c;
  if (!(denom < 0.0))
    return k;  // flat or not a maximum: no refinement
  const double delta = 0.5 * (a - c) / denom;
  return k + std::clamp(delta, -0.5, 0.5);
}

}  // namespace divertrack
