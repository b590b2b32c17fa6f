// The part of every cell's signal that the whole frame shares: lighting flicker, exposure
// changes, caustic pulses. It is estimated robustly so one kicking diver does not move it.
#pragma once

#include <cstddef>
#include <vector>

namespace divertrack {

class CommonModeEstimator {
 public:
  CommonModeEstimator() = default;
  CommonModeEstimator(int cells, int window);

  // For each of the window's frames, the median over cells of each cell's relative deviation
  // from its own window mean. Cell c's window (oldest first) starts at
  // windows + c * cell_stride. Writes `window` values; allocates nothing.
  //
  // Relative deviations make a multiplicative flicker read the same in dark and bright cells;
  // taking the means over the window itself (not a running level) keeps the estimate an
  // exact scaled copy of the shared waveform, so a per-cell regression removes it entirely.
  void Estimate(const float *windows, std::size_t cell_stride, double *common);

 private:
  int cells_ = 0, window_ = 0;
  std::vector<double> means_;
  std::vector<double> scratch_;
};

}  // namespace divertrack
