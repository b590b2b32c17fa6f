// CueAgreement (fusion/cue_agreement.h): the share of recent frames in which gait and colour
// pointed at the same place, from a neutral prior.
#include <gtest/gtest.h>

#include "fusion/cue_agreement.h"

using namespace divertrack;

namespace {

// `seconds` of frames at `fps`, agreeing in `share` of them (spread evenly).
double RateAfter(double seconds, double fps, double share) {
  CueAgreement a;
  const int frames = int(seconds * fps);
  double owed = 0.0;
  for (int i = 0; i < frames; ++i) {
    owed += share;
    const bool agree = owed >= 0.5;
    if (agree)
      owed -= 1.0;
    a.Update(i / fps, agree);
  }
  return a.rate();
}

}  // namespace

TEST(CueAgreement, StartsNeutral) {
  EXPECT_DOUBLE_EQ(CueAgreement().rate(), CueAgreement::kPriorRate);
}

TEST(CueAgreement, FollowsTheShareOfAgreeingFrames) {
  // Steady state: kMemory seconds of evidence beside the prior's kPriorWeight.
  const auto steady = [](double share) {
    return (share * CueAgreement::kMemory + CueAgreement::kPriorRate * CueAgreement::kPriorWeight) /
           (CueAgreement::kMemory + CueAgreement::kPriorWeight);
  };
  EXPECT_NEAR(RateAfter(60.0, 30.0, 0.9), steady(0.9), 0.01);
  EXPECT_NEAR(RateAfter(60.0, 30.0, 0.2), steady(0.2), 0.01);
  EXPECT_LT(RateAfter(60.0, 30.0, 0.2), 0.3);
  // A second of agreement outweighs the prior; a tenth of one barely moves it.
  EXPECT_GT(RateAfter(1.0, 30.0, 1.0), 0.6);
  EXPECT_LT(RateAfter(0.1, 30.0, 0.0), CueAgreement::kPriorRate);
  EXPECT_GT(RateAfter(0.1, 30.0, 0.0), 0.45);
}

TEST(CueAgreement, MeansTheSameAtAnyFrameRate) {
  for (double share : {0.2, 0.7})
    EXPECT_NEAR(RateAfter(5.0, 10.0, share), RateAfter(5.0, 60.0, share), 0.03) << share;
}

TEST(CueAgreement, ForgetsOverItsMemory) {
  // Ten memories of disagreement, then three of agreement: the rate is the recent one's.
  CueAgreement a;
  double t = 0.0;
  for (; t < 10 * CueAgreement::kMemory; t += 0.1)
    a.Update(t, false);
  EXPECT_LT(a.rate(), 0.1);
  for (const double end = t + 3 * CueAgreement::kMemory; t < end; t += 0.1)
    a.Update(t, true);
  EXPECT_GT(a.rate(), 0.85);
}
