#include "gait/cell_sampler.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/pixel_loops.h"

namespace divertrack {

namespace {

std::vector<double> Gaussian(int n, double sigma_fraction) {
  std::vector<double> g(n);
  const double sigma = std::max(0.5, n * sigma_fraction);
  const double centre = 0.5 * (n - 1);
  for (int i = 0; i < n; ++i) {
    const double d = (i - centre) / sigma;
    g[i] = std::exp(-0.5 * d * d);
  }
  return g;
}

// 8-bit pixels times 16-bit weights summed in 32 bits: GCC turns this into pmaddwd.
int32_t WeightedRowSum(const int16_t *weights, const uint8_t *pixels, int n) {
  int32_t acc = 0;
  for (int i = 0; i < n; ++i)
    acc += static_cast<int32_t>(weights[i]) * pixels[i];
  return acc;
}

}  // namespace

CellSampler::CellSampler(const CellGrid &grid, double sigma_fraction) : grid_(grid) {
  if (grid_.empty())
    return;
  const std::vector<double> gx = Gaussian(grid_.cell_width(), sigma_fraction);
  double gx_sum = 0.0;
  for (double v : gx)
    gx_sum += v;
  // Largest scale that keeps a weight in int16 and a full row of 255s in int32.
  const double scale =
      std::min(16384.0, 0.99 * std::numeric_limits<int32_t>::max() / 255.0 / gx_sum);
  column_weights_.resize(gx.size());
  column_weight_sum_ = 0;
  for (size_t i = 0; i < gx.size(); ++i) {
    column_weights_[i] = static_cast<int16_t>(std::lround(gx[i] * scale));
    column_weight_sum_ += column_weights_[i];
  }
  column_weight_sum_ = std::max<int64_t>(1, column_weight_sum_);
  // Zero weights up to a whole number of vectors: the dot product then has no scalar tail.
  // Only for the cell columns whose padded span stays inside the row (the last may not).
  padded_width_ = (grid_.cell_width() + kWeightPadding - 1) / kWeightPadding * kWeightPadding;
  column_weights_.resize(size_t(padded_width_), 0);
  padded_columns_ = 0;
  while (padded_columns_ < grid_.columns() &&
         grid_.origin_x() + padded_columns_ * grid_.step_x() + padded_width_ <= grid_.frame_width())
    ++padded_columns_;

  row_weights_ = Gaussian(grid_.cell_height(), sigma_fraction);
  double gy_sum = 0.0;
  for (double v : row_weights_)
    gy_sum += v;
  for (double &v : row_weights_)
    v /= gy_sum;

  luma_row_.resize(grid_.frame_width());
  row_sums_.resize(grid_.columns());
  accumulators_.resize(grid_.size());
}

DIVERTRACK_PIXEL_LOOP void CellSampler::Sample(const LumaSource &src, float *means) {
  if (grid_.empty())
    return;
  std::fill(accumulators_.begin(), accumulators_.end(), 0.0);
  const int columns = grid_.columns(), rows = grid_.rows();
  const int cw = grid_.cell_width(), ch = grid_.cell_height();
  const int sx = grid_.step_x(), sy = grid_.step_y();
  const int ox = grid_.origin_x(), oy = grid_.origin_y();
  const int y_end = oy + (rows - 1) * sy + ch;

  for (int y = oy; y < y_end; ++y) {
    const uint8_t *line;
    if (src.contiguous()) {
      line = src.row(y);
    } else {
      ExtractLumaRow(src, y, luma_row_.data());
      line = luma_row_.data();
    }
    for (int c = 0; c < columns; ++c)
      row_sums_[c] = WeightedRowSum(column_weights_.data(), line + ox + c * sx,
                                    c < padded_columns_ ? padded_width_ : cw);

    // Cell rows r with oy + r*sy <= y < oy + r*sy + ch.
    const int rel = y - oy;
    const int r_last = std::min(rows - 1, rel / sy);
    const int r_first = rel < ch ? 0 : (rel - ch) / sy + 1;
    for (int r = r_first; r <= r_last; ++r) {
      const double wy = row_weights_[rel - r * sy];
      double *acc = &accumulators_[r * columns];
      for (int c = 0; c < columns; ++c)
        acc[c] += wy * row_sums_[c];
    }
  }
  const double norm = 1.0 / static_cast<double>(column_weight_sum_);
  for (int i = 0; i < grid_.size(); ++i)
    means[i] = static_cast<float>(accumulators_[i] * norm);
}

}  // namespace divertrack
