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
  const auto at = [this](int age) { return times_[(next_ - 1 - age + 2 * kTimes) % kTimes]; };
  if (count_ > 0 && t <= at(0))
    return;
  times_[next_] = t;
  next_ = (next_ + 1) % kTimes;
  count_ = std::min(count_ + 1, kTimes);
  if (count_ < 3)
    return;
  const int span = std::min(kSpan, count_ - 1);
  const int spans = count_ - span;
  for (int i = 0; i < spans; ++i)
    spans_[i] = (at(i) - at(i + span)) / span;
  auto mid = spans_.begin() + spans / 2;
  std::nth_element(spans_.begin(), mid, spans_.begin() + spans);
  rate_ = *mid > 0.0 ? 1.0 / *mid : 0.0;
}

}  // namespace divertrack
