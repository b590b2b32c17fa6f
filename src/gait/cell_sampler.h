// Spatial sampling: one Gaussian-weighted mean intensity per cell per frame (paper, Sec. III-A).
#pragma once

#include <cstdint>
#include <vector>

#include "common/luma_source.h"
#include "gait/cell_grid.h"

namespace divertrack {

// The Gaussian is separable, so each row is reduced once per cell column (an integer dot
// product that vectorises) and the row sums are then weighted per cell row. Every pixel is
// read once; the cost is about (cell_width / step_x) multiply-adds per pixel.
class CellSampler {
 public:
  // sigma_fraction: the Gaussian's standard deviation as a fraction of the cell size.
  explicit CellSampler(const CellGrid &grid, double sigma_fraction = 0.25);

  const CellGrid &grid() const { return grid_; }

  // Writes grid().size() means, 0..255, row-major. The source must match the grid's frame
  // size. Allocates nothing.
  void Sample(const LumaSource &src, float *means);

 private:
  CellGrid grid_;
  // Weights are zero-padded to a multiple of this many (two AVX2 vectors of int16).
  static constexpr int kWeightPadding = 32;
  std::vector<int16_t> column_weights_;  // fixed-point weights shared by all columns, padded
  int padded_width_ = 0;                 // the padded length
  int padded_columns_ = 0;               // the first cell columns read with the padded length
  int64_t column_weight_sum_ = 1;
  std::vector<double> row_weights_;  // cell_height weights summing to 1
  std::vector<uint8_t> luma_row_;    // a de-interleaved row for packed/RGB layouts
  std::vector<int32_t> row_sums_;    // per cell column, for the current row
  std::vector<double> accumulators_;
};

}  // namespace divertrack
