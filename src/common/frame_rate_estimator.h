// The frame rate of a stream whose caps say 0/1 (variable), from its timestamps.
#pragma once

#include <array>

namespace divertrack {

// Median over the recent frames of the mean interval across kSpan frames: a frame's time
// jitter is divided by kSpan (±50% of an interval moves a mean by an eighth at most, and the
// median of them far less), where a median of single intervals of such a stream wanders by
// a fifth and re-plans the analysis; the median still ignores a dropped or late frame. A new
// rate is followed once about kTimes / 2 + kSpan frames have come at it.
class FrameRateEstimator {
 public:
  void Reset();
  // Adds a frame time; a time that does not advance is ignored.
  void Add(double time_seconds);
  // Frames per second, or 0 until two intervals have been seen.
  double rate() const { return rate_; }

 private:
  static constexpr int kTimes = 33;     // the recent frame times kept
  static constexpr int kSpan = 8;       // frames each mean interval spans (fewer at the start)
  std::array<double, kTimes> times_{};  // a ring: the newest at next_ - 1
  std::array<double, kTimes> spans_{};  // scratch for the median
  int count_ = 0, next_ = 0;
  double rate_ = 0.0;
};

}  // namespace divertrack
