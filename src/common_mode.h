// The part of every cell's signal that the whole frame shares: lighting flicker, exposure
// changes, caustic pulses. It is estimated robustly so one kicking diver does not move it.
#pragma once

#include <vector>

namespace divertrack {

class CommonModeEstimator {
 public:
  CommonModeEstimator() = default;
  // level_frames: time constant, in frames, of each cell's running level.
  CommonModeEstimator(int cells, double level_frames);

  void Reset();
  // The median over cells of each cell's relative deviation from its running level, for this
  // frame. Allocates nothing.
  double Update(const float *means);

 private:
  std::vector<double> levels_;
  std::vector<double> scratch_;
  double alpha_ = 0.1;
  bool primed_ = false;
};

}  // namespace divertrack
