// Colour segmentation on rendered underwater frames: gray-world, formats, strides.
#include <gtest/gtest.h>

#include <cmath>

#include "colour/color_segmenter.h"
#include "scene_source.h"

using namespace divertrack;
using namespace divertrack_test;

namespace {

constexpr int kW = 720, kH = 480;

WaterScene Scene() {
  return RenderWaterScene(kW, kH,
                          {Fin(kYellowFin, 200, 160, 60, 35), Fin(kBlueFin, 480, 320, 55, 30)});
}

// Fraction of the mask's blocks inside (and outside) a frame-pixel box that are set.
void Coverage(const cv::Mat &mask, const SceneBox &b, double *inside, double *outside) {
  long in = 0, in_set = 0, out = 0, out_set = 0;
  for (int by = 0; by < mask.rows; ++by)
    for (int bx = 0; bx < mask.cols; ++bx) {
      const int x = 2 * bx, y = 2 * by;
      const bool within = x >= b.x && x + 1 < b.x + b.w && y >= b.y && y + 1 < b.y + b.h;
      const bool set = mask.at<uint8_t>(by, bx) != 0;
      (within ? in : out)++;
      (within ? in_set : out_set) += set;
    }
  *inside = double(in_set) / in;
  *outside = double(out_set) / out;
}

}  // namespace

TEST(ColorSegmenter, GrayWorldNeutralisesTheCast) {
  const WaterScene s = Scene();
  SceneFrame f(s, SceneFormat::kI420);
  ColorSegmenter seg;
  seg.UpdateWhiteBalance(f.source(), WhiteBalance::kGrayWorld, 1.0);
  // Water eats red: the red gain must be the largest, and fully balanced water nearly gray.
  EXPECT_GT(seg.gains().r, 1.5);
  EXPECT_LT(seg.gains().b, 1.0);
  const Hsv water = seg.BalancedHsv(f.source(), kW / 4, 20);
  EXPECT_LT(water.s, 60);
  // The default strength corrects part of the way: gains between none and full.
  const double full_red = seg.gains().r;
  seg.UpdateWhiteBalance(f.source(), WhiteBalance::kGrayWorld);
  EXPECT_NEAR(seg.gains().r, std::pow(full_red, kDefaultGrayWorldStrength), 0.05 * full_red);
  EXPECT_GT(seg.BalancedHsv(f.source(), kW / 4, 20).s, water.s);
  seg.UpdateWhiteBalance(f.source(), WhiteBalance::kNone);
  EXPECT_DOUBLE_EQ(seg.gains().r, 1.0);
  EXPECT_GT(seg.BalancedHsv(f.source(), kW / 4, 20).s, 150) << "unbalanced water is saturated";
}

TEST(ColorSegmenter, PresetsFindTheirFinAndNotTheOther) {
  const WaterScene s = Scene();
  SceneFrame f(s, SceneFormat::kI420);
  ColorSegmenter seg;
  seg.UpdateWhiteBalance(f.source(), WhiteBalance::kGrayWorld);
  double in, out;
  seg.Classify(f.source(), PresetBox(ColorPreset::kYellow));
  Coverage(seg.mask(), s.boxes[0], &in, &out);
  EXPECT_GT(in, 0.6);  // an ellipse fills pi/4 of its box
  EXPECT_LT(out, 0.002);
  seg.Classify(f.source(), PresetBox(ColorPreset::kBlue));
  Coverage(seg.mask(), s.boxes[1], &in, &out);
  EXPECT_GT(in, 0.6);
  EXPECT_LT(out, 0.002);
}

TEST(ColorSegmenter, WithoutWhiteBalanceTheCastHidesTheYellowFin) {
  // The presets are tuned for balanced colours; unbalanced, the fin is green-yellow.
  const WaterScene s = Scene();
  SceneFrame f(s, SceneFormat::kI420);
  ColorSegmenter seg;
  seg.UpdateWhiteBalance(f.source(), WhiteBalance::kNone);
  seg.Classify(f.source(), PresetBox(ColorPreset::kYellow));
  double in, out;
  Coverage(seg.mask(), s.boxes[0], &in, &out);
  EXPECT_LT(in, 0.1);
}

TEST(ColorSegmenter, FormatsAndStridesAgree) {
  const WaterScene s = Scene();
  cv::Mat reference;
  for (SceneFormat fmt : {SceneFormat::kI420, SceneFormat::kNV12, SceneFormat::kBGRx}) {
    for (int pad : {0, 24}) {
      SceneFrame f(s, fmt, pad);
      ColorSegmenter seg;
      seg.UpdateWhiteBalance(f.source(), WhiteBalance::kGrayWorld);
      seg.Classify(f.source(), PresetBox(ColorPreset::kYellow));
      if (reference.empty()) {
        reference = seg.mask().clone();
        continue;
      }
      // Only blocks on the ellipse's rim may differ (rounding in the conversions).
      cv::Mat diff;
      cv::absdiff(reference, seg.mask(), diff);
      const double differing = cv::countNonZero(diff), set = cv::countNonZero(reference);
      EXPECT_LT(differing, 0.05 * set) << SceneFormatName(fmt) << " pad " << pad;
    }
  }
}

TEST(ColorSegmenter, OddSizesCoverTheLastColumnAndRow) {
  const WaterScene s = RenderWaterScene(101, 67, {Fin(kYellowFin, 95, 60, 12, 10)});
  SceneFrame f(s, SceneFormat::kI420, 3);
  ColorSegmenter seg;
  seg.UpdateWhiteBalance(f.source(), WhiteBalance::kGrayWorld);
  seg.Classify(f.source(), PresetBox(ColorPreset::kYellow));
  ASSERT_EQ(seg.mask().cols, 51);
  ASSERT_EQ(seg.mask().rows, 34);
  EXPECT_NE(seg.mask().at<uint8_t>(30, 50), 0) << "the fin reaches the last block column";
}

TEST(ColorSegmenter, AFrameNarrowerThanAWaterGridStepHasNoGrid) {
  // 2x720: one block column, fewer than the water grid's step, so the grid is empty. This
  // checks the shape of what a caller gets. Indexing the empty grid (fixed in 35759a5) shows
  // only under the sanitizer run, which replays such frames in fuzz/analysis and
  // pipeline/sizes: a build without _GLIBCXX_ASSERTIONS passes this test with or without the
  // fix.
  const WaterScene s = RenderWaterScene(2, 720, {});
  for (SceneFormat fmt : {SceneFormat::kI420, SceneFormat::kNV12, SceneFormat::kBGRx}) {
    SceneFrame f(s, fmt);
    ColorSegmenter seg;
    seg.Classify(f.source(), PresetBox(ColorPreset::kYellow));
    EXPECT_EQ(seg.mask().cols, 1) << SceneFormatName(fmt);
    EXPECT_EQ(seg.water_grid_cols(), 0) << SceneFormatName(fmt);
  }
}

TEST(ColorSegmenter, TableIsRebuiltOnlyWhenSomethingChanges) {
  const WaterScene a = Scene();
  WaterParams noisy;
  noisy.seed = 99;  // same scene, other noise: gains move by far less than the tolerance
  const WaterScene b = RenderWaterScene(kW, kH, {Fin(kYellowFin, 200, 160, 60, 35)}, noisy);
  SceneFrame fa(a, SceneFormat::kI420), fb(b, SceneFormat::kI420);
  ColorSegmenter seg;
  const HsvBox yellow = PresetBox(ColorPreset::kYellow);
  seg.UpdateWhiteBalance(fa.source(), WhiteBalance::kGrayWorld);
  seg.Classify(fa.source(), yellow);
  seg.UpdateWhiteBalance(fb.source(), WhiteBalance::kGrayWorld);
  seg.Classify(fb.source(), yellow);
  EXPECT_EQ(seg.table_builds(), 1);
  seg.Classify(fb.source(), PresetBox(ColorPreset::kBlue));
  EXPECT_EQ(seg.table_builds(), 2);
  seg.UpdateWhiteBalance(fb.source(), WhiteBalance::kNone);
  seg.Classify(fb.source(), PresetBox(ColorPreset::kBlue));
  EXPECT_EQ(seg.table_builds(), 3);
}
