#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/frame_rate_estimator.h"

using divertrack::FrameRateEstimator;

TEST(FrameRateEstimator, UnknownUntilTwoIntervals) {
  FrameRateEstimator e;
  e.Add(0.0);
  e.Add(0.04);
  EXPECT_EQ(e.rate(), 0.0);
  e.Add(0.08);
  EXPECT_NEAR(e.rate(), 25.0, 1e-6);
}

TEST(FrameRateEstimator, RobustToADroppedFrameAndStaleTimes) {
  FrameRateEstimator e;
  double t = 0.0;
  for (int i = 0; i < 10; ++i, t += 0.04)
    e.Add(t);
  e.Add(t + 0.04);  // one frame dropped
  e.Add(t);         // going backwards: ignored
  EXPECT_NEAR(e.rate(), 25.0, 1e-6);
}

namespace {

// Frame i of a stream at `fps` starting at `start`, each time off by up to ±jitter of an
// interval (uniform, seeded).
class JitteredTimes {
 public:
  JitteredTimes(double jitter, unsigned seed) : jitter_(-jitter, jitter), rng_(seed) {}
  double At(double start, int i, double fps) { return start + (i + jitter_(rng_)) / fps; }

 private:
  std::uniform_real_distribution<double> jitter_;
  std::mt19937 rng_;
};

// The largest relative departure from `fps` of the estimates after the first `settle` frames
// of `frames` jittered ones.
double WorstError(double jitter, unsigned seed, double fps, int frames, int settle) {
  FrameRateEstimator e;
  JitteredTimes times(jitter, seed);
  double worst = 0.0;
  for (int i = 0; i < frames; ++i) {
    e.Add(times.At(1.0, i, fps));
    if (i >= settle)
      worst = std::max(worst, std::fabs(e.rate() / fps - 1.0));
  }
  return worst;
}

}  // namespace

// fouriergait re-plans (restarts the window) when the estimate moves by 20%: within 8% of
// the true rate, two estimates never differ by that much.
TEST(FrameRateEstimator, SteadyUnderThirtyPercentJitter) {
  for (unsigned seed = 1; seed <= 5; ++seed)
    EXPECT_LT(WorstError(0.3, seed, 30.0, 300, 33), 0.08) << "seed " << seed;
}

TEST(FrameRateEstimator, SteadyUnderFiftyPercentJitter) {
  for (unsigned seed = 1; seed <= 5; ++seed)
    EXPECT_LT(WorstError(0.5, seed, 30.0, 300, 33), 0.08) << "seed " << seed;
}

TEST(FrameRateEstimator, FollowsARealChangeOfRateThroughJitter) {
  // 30 fps, then 20 fps from 5 s on, both with ±50% jitter: within 40 frames of the change
  // the estimate is within 8% of 20 fps, and stays there.
  FrameRateEstimator e;
  JitteredTimes times(0.5, 3);
  for (int i = 0; i < 150; ++i)
    e.Add(times.At(0.0, i, 30.0));
  EXPECT_NEAR(e.rate(), 30.0, 0.08 * 30.0);
  for (int i = 0; i < 200; ++i) {
    e.Add(times.At(5.0, i, 20.0));
    if (i >= 40) {
      ASSERT_NEAR(e.rate(), 20.0, 0.08 * 20.0) << "frame " << i << " at 20 fps";
    }
  }
}
