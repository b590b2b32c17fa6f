// The veiling light: a fin seen through water is its colour mixed with the water's, and
// the segmenter recovers it (colour/veiling_light.h, colour/veil_estimate.h).
#include <gtest/gtest.h>

#include "colour/blob_extractor.h"
#include "colour/color_segmenter.h"
#include "colour/hsv_box.h"
#include "colour/veil_estimate.h"
#include "colour/veiling_light.h"
#include "colour/water_learning.h"
#include "colour/water_model.h"
#include "raw_pool.h"

using namespace divertrack;
using namespace divertrack_test;

namespace {

constexpr int kW = 640, kH = 480;
// Green-blue water, as in the footage's open water.
constexpr int kWater[3] = {56, 136, 168};
// The black preset's box, and a black fin (10, 12, 14) seen at transmission t: t J + (1-t) B.
const HsvBox kBlackBox{0, 179, 0, 255, 0, 60};
RawEllipse FinThroughWater(double cx, double t) {
  auto mix = [&](int j, int b) { return int(t * j + (1.0 - t) * b + 0.5); };
  return {cx, 240, 30, 16, mix(10, kWater[0]), mix(12, kWater[1]), mix(14, kWater[2])};
}

VeilingLight Veil(const int rgb[3]) {
  VeilingLight v;
  v.known = true;
  for (int c = 0; c < 3; ++c)
    v.rgb[c] = rgb[c];
  return v;
}

bool IsBlack(const double *j) {
  return kBlackBox.Contains(RgbToHsv(j[0], j[1], j[2]));
}

// One frame as colorblob runs it, the veil learnt from the water as it goes.
struct Detector {
  ColorSegmenter seg;
  BlobExtractor ex;
  WaterModel water;
  VeilingLightEstimate veil;
  std::vector<Blob> blobs;
  std::vector<Box> fins;
  double min_transmission = 0.5;

  void Frame(const ColorSource &src) {
    seg.UpdateWhiteBalance(src, WhiteBalance::kNone);
    seg.SetWaterColours(water.water());
    seg.Classify(src, kBlackBox, nullptr, veil.light(), min_transmission);
    BlobParams params;
    params.max_extent = MaxFinExtent();
    ex.Extract(seg.mask(), src, params, &blobs);
    LearnWater(seg, blobs, &fins, &water);
    veil.Update(seg, water);
  }
};

}  // namespace

TEST(VeilingLight, ABlackFinAtDistanceIsDarkenedWater) {
  const VeilingLight veil = Veil(kWater);
  const RawEllipse far = FinThroughWater(0, 0.55);
  const double seen[3] = {double(far.r), double(far.g), double(far.b)};
  // As seen it is not black: the veil lifts it to half the water's brightness.
  EXPECT_FALSE(SeenThroughVeil(seen, VeilingLight(), 0.5, IsBlack));
  EXPECT_FALSE(SeenThroughVeil(seen, veil, 1.0, IsBlack));
  EXPECT_FALSE(SeenThroughVeil(seen, veil, 0.8, IsBlack)) << "more water than allowed";
  EXPECT_TRUE(SeenThroughVeil(seen, veil, 0.5, IsBlack));
}

TEST(VeilingLight, AnOrangeFinDriftingToOchreIsPulledBackByItsPresetsFloor) {
  // An orange fin (220, 80, 20) seen through green water, as the veil model has it: at a
  // transmission of 0.7 it is (172, 107, 41), hue 15, past the orange box's 13. (The water's
  // absorption of red, which no veil undoes, is not in this model.)
  const int green_water[3] = {60, 170, 90};
  const VeilingLight veil = Veil(green_water);
  const HsvBox orange = PresetBox(ColorPreset::kOrange);
  const auto is_orange = [&](const double *j) {
    return orange.Contains(RgbToHsv(j[0], j[1], j[2]));
  };
  const double fin[3] = {220, 80, 20};
  double seen[3];
  for (int c = 0; c < 3; ++c)
    seen[c] = 0.7 * fin[c] + 0.3 * green_water[c];
  EXPECT_FALSE(SeenThroughVeil(seen, veil, 1.0, is_orange)) << "as seen it is ochre";
  EXPECT_TRUE(SeenThroughVeil(seen, veil, PresetMinTransmission(ColorPreset::kOrange), is_orange));
  // The coloured presets whose lookalikes the veil admits are tested as seen.
  EXPECT_EQ(PresetMinTransmission(ColorPreset::kYellow), 1.0);
  EXPECT_EQ(PresetMinTransmission(ColorPreset::kRed), 1.0);
}

TEST(VeilingLight, AColourDarkerThanTheVeilAloneIsNotSeenThroughIt) {
  const VeilingLight veil = Veil(kWater);
  // Olive kelp: far less blue than the water. Through half the water its blue would be
  // negative: no transmission below ~0.6 explains it, and above that it is not black.
  const double olive[3] = {89, 103, 62};
  EXPECT_FALSE(SeenThroughVeil(olive, veil, 0.5, IsBlack));
  // Once a channel goes negative no lower transmission is tried.
  int tested = 0;
  SeenThroughVeil(olive, veil, 0.1, [&](const double *) {
    ++tested;
    return false;
  });
  EXPECT_LE(tested, 5) << "t = 1, 0.9, 0.8, 0.7 (and 0.6 within the noise)";
}

TEST(VeilingLight, TheTransmissionsTestedEndAtTheFloor) {
  const VeilingLight veil = Veil(kWater);
  const double bright[3] = {250, 250, 250};
  std::vector<double> reds;
  SeenThroughVeil(bright, veil, 0.55, [&](const double *j) {
    reds.push_back(j[0]);
    return false;
  });
  // t = 1, 0.9, 0.8, 0.7, 0.6 and the floor 0.55.
  ASSERT_EQ(reds.size(), 6u);
  EXPECT_DOUBLE_EQ(reds.front(), 250.0);
  EXPECT_NEAR(reds.back(), std::min(255.0, (250 - 0.45 * kWater[0]) / 0.55), 1e-9);
}

TEST(VeilingLight, TheEstimateIsTheWatersOwnColour) {
  const RawPool pool(kW, kH, kWater, {FinThroughWater(200, 0.55)});
  Detector d;
  EXPECT_FALSE(d.veil.light().known) << "no water learnt yet";
  for (int i = 0; i < 10; ++i)
    d.Frame(pool.source());
  ASSERT_TRUE(d.veil.light().known);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(d.veil.light().rgb[c], kWater[c], 6.0) << "channel " << c;
}

TEST(VeilingLight, TheSegmenterFindsABlackFinAtDistanceOnceItKnowsTheWater) {
  const RawEllipse near = FinThroughWater(200, 0.95), far = FinThroughWater(440, 0.55);
  const RawPool pool(kW, kH, kWater, {near, far});
  auto found = [](const std::vector<Blob> &blobs, const RawEllipse &f) {
    for (const Blob &b : blobs)
      if (std::abs(b.cx - f.cx) < 3 && std::abs(b.cy - f.cy) < 3)
        return true;
    return false;
  };
  Detector as_seen;
  as_seen.min_transmission = 1.0;
  Detector veiled;
  for (int i = 0; i < 10; ++i) {
    as_seen.Frame(pool.source());
    veiled.Frame(pool.source());
  }
  EXPECT_TRUE(found(as_seen.blobs, near));
  EXPECT_FALSE(found(as_seen.blobs, far)) << "an absolute value-max misses it";
  EXPECT_TRUE(found(veiled.blobs, near));
  EXPECT_TRUE(found(veiled.blobs, far));
  EXPECT_EQ(veiled.blobs.size(), 2u) << "the water itself is no fin";
  // The table is rebuilt when the light is first known, not every frame for noise.
  const int builds = veiled.seg.table_builds();
  for (int i = 0; i < 30; ++i)
    veiled.Frame(pool.source());
  EXPECT_EQ(veiled.seg.table_builds(), builds);
}
