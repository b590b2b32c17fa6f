// Learning an HSV box: robust to outliers, circular in hue.
#include <gtest/gtest.h>

#include <random>

#include "colour/hsv_calibration.h"

using namespace divertrack;

namespace {

std::vector<Hsv> Samples(int n, double h, double s, double v, double sigma, uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<Hsv> out;
  for (int i = 0; i < n; ++i) {
    int hh = int(std::lround(h + noise(rng) / 4)) % kHueLimit;
    if (hh < 0)
      hh += kHueLimit;
    out.push_back({uint8_t(hh), uint8_t(std::clamp(std::lround(s + noise(rng)), 0L, 255L)),
                   uint8_t(std::clamp(std::lround(v + noise(rng)), 0L, 255L))});
  }
  return out;
}

}  // namespace

TEST(HsvCalibration, CoversTheSamplesAndIgnoresOutliers) {
  std::vector<Hsv> s = Samples(2000, 30, 180, 200, 6, 1);
  // 3% of the region is something else entirely (background at the region's edge).
  for (int i = 0; i < 60; ++i)
    s.push_back({100, 40, 80});
  HsvBox box;
  ASSERT_TRUE(LearnHsvBox(s, CalibrationParams(), &box));
  EXPECT_FALSE(box.wraps());
  EXPECT_TRUE(box.Contains({30, 180, 200}));
  EXPECT_FALSE(box.Contains({100, 40, 80})) << "outliers stretched the box";
  EXPECT_LE(box.hue_max - box.hue_min, 20);
  EXPECT_GT(box.sat_min, 120);
  EXPECT_GT(box.val_min, 140);
  int inside = 0;
  for (const Hsv &c : Samples(2000, 30, 180, 200, 6, 2))
    inside += box.Contains(c);
  EXPECT_GT(inside, 1960) << "fresh samples of the same colour must fall inside";
}

TEST(HsvCalibration, RedPatchGivesAWrappingBox) {
  HsvBox box;
  ASSERT_TRUE(LearnHsvBox(Samples(2000, 179, 200, 180, 8, 3), CalibrationParams(), &box));
  EXPECT_TRUE(box.wraps()) << box.hue_min << "-" << box.hue_max;
  EXPECT_TRUE(box.ContainsHue(178));
  EXPECT_TRUE(box.ContainsHue(1));
  EXPECT_FALSE(box.ContainsHue(90));
  EXPECT_FALSE(box.ContainsHue(30));
}

TEST(HsvCalibration, AchromaticPatchTakesEveryHue) {
  HsvBox box;
  ASSERT_TRUE(LearnHsvBox(Samples(500, 60, 10, 240, 5, 4), CalibrationParams(), &box));
  EXPECT_EQ(box.hue_min, 0);
  EXPECT_EQ(box.hue_max, 179);
  EXPECT_LT(box.sat_max, 60);
}

TEST(HsvCalibration, TooFewSamplesLeaveTheBoxAlone) {
  HsvBox box{1, 2, 3, 4, 5, 6};
  EXPECT_FALSE(LearnHsvBox(Samples(kMinCalibrationSamples - 1, 30, 180, 200, 3, 5),
                           CalibrationParams(), &box));
  EXPECT_EQ(box, (HsvBox{1, 2, 3, 4, 5, 6}));
}

TEST(HsvCalibration, ClipsTheRegionToTheFrame) {
  const Box inside = ClipRegion(10, 20, 30, 40, 640, 480);
  EXPECT_EQ(inside.x, 10);
  EXPECT_EQ(inside.y, 20);
  EXPECT_EQ(inside.width, 30);
  EXPECT_EQ(inside.height, 40);
  const Box corner = ClipRegion(620, -10, 40, 30, 640, 480);
  EXPECT_EQ(corner.x, 620);
  EXPECT_EQ(corner.y, 0);
  EXPECT_EQ(corner.width, 20);
  EXPECT_EQ(corner.height, 20);
  EXPECT_TRUE(ClipRegion(640, 0, 40, 30, 640, 480).empty()) << "right of the frame";
  EXPECT_TRUE(ClipRegion(-40, -30, 40, 30, 640, 480).empty()) << "above and left, touching";
  EXPECT_TRUE(ClipRegion(0, 0, 0, 30, 640, 480).empty());
  EXPECT_TRUE(ClipRegion(2147483600, 0, 1000, 30, 640, 480).empty()) << "x + w overflows an int";
}
