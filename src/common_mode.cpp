#include "common_mode.h"

#include <algorithm>

namespace divertrack {

CommonModeEstimator::CommonModeEstimator(int cells, double level_frames)
    : levels_(cells, 0.0), scratch_(cells, 0.0), alpha_(1.0 / std::max(1.0, level_frames)) {}

void CommonModeEstimator::Reset() { primed_ = false; }

double CommonModeEstimator::Update(const float *means) {
  const size_t n = levels_.size();
  if (n == 0) return 0.0;
  if (!primed_) {
    for (size_t i = 0; i < n; ++i) levels_[i] = means[i];
    primed_ = true;
  }
  // Relative deviations, so that a multiplicative flicker reads the same in dark and bright
  // cells; the offset keeps near-black cells from dominating.
  constexpr double kDarkOffset = 8.0;
  for (size_t i = 0; i < n; ++i) {
    scratch_[i] = (means[i] - levels_[i]) / (levels_[i] + kDarkOffset);
    levels_[i] += alpha_ * (means[i] - levels_[i]);
  }
  auto mid = scratch_.begin() + n / 2;
  std::nth_element(scratch_.begin(), mid, scratch_.end());
  return *mid;
}

}  // namespace divertrack
