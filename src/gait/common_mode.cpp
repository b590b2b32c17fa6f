#include "gait/common_mode.h"

#include <algorithm>

namespace divertrack {

namespace {
// Keeps near-black cells, whose relative deviations are all noise, from dominating.
constexpr double kDarkOffset = 8.0;
}  // namespace

CommonModeEstimator::CommonModeEstimator(int cells, int window)
    : cells_(cells), window_(window), means_(cells, 0.0), scratch_(cells, 0.0) {}

void CommonModeEstimator::Estimate(const float *windows, std::size_t cell_stride, double *common) {
  if (cells_ == 0)
    return;
  for (int c = 0; c < cells_; ++c) {
    const float *x = windows + c * cell_stride;
    double sum = 0.0;
    for (int k = 0; k < window_; ++k)
      sum += x[k];
    means_[c] = sum / window_;
  }
  const auto mid = scratch_.begin() + cells_ / 2;
  for (int k = 0; k < window_; ++k) {
    for (int c = 0; c < cells_; ++c)
      scratch_[c] = (windows[c * cell_stride + k] - means_[c]) / (means_[c] + kDarkOffset);
    std::nth_element(scratch_.begin(), mid, scratch_.end());
    common[k] = *mid;
  }
}

}  // namespace divertrack
