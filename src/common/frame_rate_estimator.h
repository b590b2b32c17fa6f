// The frame rate of a stream whose caps say 0/1 (variable), from its timestamps.
#pragma once

#include <array>

namespace divertrack {

// Median of the most recent frame intervals: robust to a dropped frame or a late one.
class FrameRateEstimator {
 public:
  void Reset();
  // Adds a frame time; a time that does not advance is ignored.
  void Add(double time_seconds);
  // Frames per second, or 0 until two intervals have been seen.
  double rate() const { return rate_; }

 private:
  static constexpr int kIntervals = 15;
  std::array<double, kIntervals> intervals_{};
  int count_ = 0, next_ = 0;
  double last_ = 0.0;
  bool have_last_ = false;
  double rate_ = 0.0;
};

}  // namespace divertrack
