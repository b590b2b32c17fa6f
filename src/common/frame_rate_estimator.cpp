#include "common/frame_rate_estimator.h"

#include <algorithm>
#include <cmath>

namespace divertrack {

void FrameRateEstimator::Reset() {
  *this = FrameRateEstimator();
}

void FrameRateEstimator::Add(double t) {
  if (!std::isfinite(t))
    return;
  if (have_last_ && t <= last_)
    return;
  if (have_last_) {
    intervals_[next_] = t - last_;
    next_ = (next_ + 1) % kIntervals;
    count_ = std::min(count_ + 1, kIntervals);
  }
  last_ = t;
  have_last_ = true;
  if (count_ < 2)
    return;
  std::array<double, kIntervals> sorted = intervals_;
  auto end = sorted.begin() + count_;
  auto mid = sorted.begin() + count_ / 2;
  std::nth_element(sorted.begin(), mid, end);
  rate_ = *mid > 0.0 ? 1.0 / *mid : 0.0;
}

}  // namespace divertrack
