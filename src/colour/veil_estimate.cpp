#include "colour/veil_estimate.h"

#include <cmath>

namespace divertrack {

void VeilingLightEstimate::Update(const ColorSegmenter &segmenter, const WaterModel &water) {
  const int top = water.LargestCell();
  const std::vector<uint16_t> &cells = segmenter.water_grid();
  const std::vector<uint32_t> &indices = segmenter.water_grid_indices();
  if (top < 0 || !water.water()[top] || cells.size() != indices.size())
    return;
  double sum[3] = {0.0, 0.0, 0.0};
  int n = 0;
  for (size_t p = 0; p < cells.size(); ++p) {
    if (cells[p] != top)
      continue;
    double rgb[3];
    segmenter.TableIndexRgb(indices[p], rgb);
    for (int c = 0; c < 3; ++c)
      sum[c] += rgb[c];
    ++n;
  }
  if (n == 0)
    return;
  bool moved = !light_.known;
  for (int c = 0; c < 3; ++c) {
    const double mean = sum[c] / n;
    smooth_[c] = have_ ? smooth_[c] + kSmoothing * (mean - smooth_[c]) : mean;
    moved = moved || std::fabs(smooth_[c] - light_.rgb[c]) > kPublishTolerance;
  }
  have_ = true;
  if (!moved)
    return;
  light_.known = true;
  for (int c = 0; c < 3; ++c)
    light_.rgb[c] = smooth_[c];
}

}  // namespace divertrack
