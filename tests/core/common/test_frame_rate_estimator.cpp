#include <gtest/gtest.h>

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
