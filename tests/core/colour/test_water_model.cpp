// The scene's water model on raw frames: water in the fins' box leaves the mask, the model
// follows a change of water colour, and does not learn the fins.
#include <gtest/gtest.h>

#include "colour/blob_extractor.h"
#include "colour/color_segmenter.h"
#include "colour/water_learning.h"
#include "colour/water_model.h"
#include "raw_pool.h"

using namespace divertrack;
using namespace divertrack_test;

namespace {

constexpr int kW = 640, kH = 480;
constexpr int kBlueWater[3] = {30, 80, 150}, kGreenWater[3] = {40, 140, 90};
// Yellow fins, ~0.4% of the frame each.
const RawEllipse kFinA{200, 240, 30, 14, 235, 205, 25};
const RawEllipse kFinB{420, 250, 30, 14, 235, 205, 25};
// A box as loose as a careless calibration: saturated and bright, any hue. It holds both
// waters and the fins.
const HsvBox kLooseBox{0, 179, 100, 255, 100, 255};

// One frame as colorblob runs it.
struct Detector {
  ColorSegmenter seg;
  BlobExtractor ex;
  WaterModel water;
  std::vector<Blob> blobs;
  std::vector<Box> fins;
  bool use_water = true;

  void Frame(const ColorSource &src) {
    seg.UpdateWhiteBalance(src, WhiteBalance::kNone);
    seg.SetWaterColours(water.water());
    seg.Classify(src, kLooseBox);
    BlobParams params;
    params.max_extent = MaxFinExtent();
    ex.Extract(seg.mask(), src, params, &blobs);
    if (!use_water)
      return;
    LearnWater(seg, blobs, &fins, &water);
  }
};

int WaterCell(const int rgb[3]) {
  // Full-range BT.601, as the segmenter maps RGB.
  const int r = rgb[0], g = rgb[1], b = rgb[2];
  const int y = (77 * r + 150 * g + 29 * b + 128) >> 8;
  const int cb = std::min((-43 * r - 85 * g + 128 * b + 32896) >> 8, 255);
  const int cr = std::min((128 * r - 107 * g - 21 * b + 32896) >> 8, 255);
  return WaterModel::Cell(y, cb, cr);
}

bool NearFin(const Blob &b, const RawEllipse &f) {
  return std::abs(b.cx - f.cx) < 3 && std::abs(b.cy - f.cy) < 3;
}

}  // namespace

TEST(WaterModel, WithoutItTheWaterIsOneOversizedBlob) {
  const RawPool pool(kW, kH, kBlueWater, {kFinA, kFinB});
  Detector d;
  d.use_water = false;
  for (int i = 0; i < 10; ++i)
    d.Frame(pool.source());
  double inside, outside;
  MaskCoverage(d.seg.mask(), kFinA.box(), &inside, &outside);
  EXPECT_GT(outside, 0.9) << "the water is in the box";
  // The water holds the fins; it spans the frame, more than fins ever do.
  EXPECT_TRUE(d.blobs.empty());
  BlobParams unlimited;
  unlimited.max_area = 1.0;
  d.ex.Extract(d.seg.mask(), pool.source(), unlimited, &d.blobs);
  ASSERT_EQ(d.blobs.size(), 1u);
  EXPECT_GT(d.blobs[0].box.width, kW * 0.9);
}

TEST(WaterModel, WaterColouredPixelsLeaveTheMaskAndTheFinsRemain) {
  const RawPool pool(kW, kH, kBlueWater, {kFinA, kFinB});
  Detector d;
  int frames = 0;
  while (d.blobs.size() != 2 && frames < 30) {
    d.Frame(pool.source());
    ++frames;
  }
  EXPECT_LE(frames, 10) << "a colour that is most of the frame is water within a few frames";
  ASSERT_EQ(d.blobs.size(), 2u);
  EXPECT_TRUE(NearFin(d.blobs[0], kFinA) || NearFin(d.blobs[0], kFinB));
  EXPECT_TRUE(NearFin(d.blobs[1], kFinA) || NearFin(d.blobs[1], kFinB));
  // The water's rarer shades (its noise) follow as their shares build up.
  double inside, outside;
  MaskCoverage(d.seg.mask(), kFinA.box().Union(kFinB.box()), &inside, &outside);
  EXPECT_LT(outside, 0.1);
  // And it stays so: the fins, accepted, weigh too little to become water however long they
  // stay.
  for (int i = 0; i < 300; ++i)
    d.Frame(pool.source());
  EXPECT_EQ(d.blobs.size(), 2u);
  MaskCoverage(d.seg.mask(), kFinA.box().Union(kFinB.box()), &inside, &outside);
  EXPECT_LT(outside, 0.05);
  const int fin_rgb[3] = {kFinA.r, kFinA.g, kFinA.b};
  EXPECT_FALSE(d.water.water()[WaterCell(fin_rgb)]);
  EXPECT_LT(d.water.Share(WaterCell(fin_rgb)), WaterModelParams().min_share / 4);
}

TEST(WaterModel, AMostlyWaterColouredBlobIsRejected) {
  // A patch of the water's colour (a shadowless lit stripe of water, say) with a fin-coloured
  // speck in it: once the water is learnt the patch is no blob, the speck too small for one.
  RawEllipse speck{320, 100, 4, 3, 235, 205, 25};
  const RawPool pool(kW, kH, kBlueWater, {speck, kFinA});
  Detector d;
  for (int i = 0; i < 15; ++i)
    d.Frame(pool.source());
  ASSERT_EQ(d.blobs.size(), 1u);
  EXPECT_TRUE(NearFin(d.blobs[0], kFinA));
}

TEST(WaterModel, AdaptsToAChangeOfWaterColour) {
  const RawPool blue(kW, kH, kBlueWater, {kFinA, kFinB});
  const RawPool green(kW, kH, kGreenWater, {kFinA, kFinB});
  Detector d;
  for (int i = 0; i < 60; ++i)
    d.Frame(blue.source());
  ASSERT_EQ(d.blobs.size(), 2u);
  EXPECT_TRUE(d.water.water()[WaterCell(kBlueWater)]);
  EXPECT_FALSE(d.water.water()[WaterCell(kGreenWater)]);
  // The light changes: green water, in the box as well.
  d.Frame(green.source());
  EXPECT_TRUE(d.blobs.empty()) << "the new water is one blob the size of the frame";
  int frames = 1;
  while (d.blobs.size() != 2 && frames < 60) {
    d.Frame(green.source());
    ++frames;
  }
  EXPECT_LE(frames, 10);
  EXPECT_EQ(d.blobs.size(), 2u);
  EXPECT_TRUE(d.water.water()[WaterCell(kGreenWater)]);
  // The old water is forgotten in a few time constants.
  for (int i = 0; i < 150; ++i)
    d.Frame(green.source());
  EXPECT_FALSE(d.water.water()[WaterCell(kBlueWater)]);
  EXPECT_EQ(d.blobs.size(), 2u);
}

TEST(WaterModel, ResetForgetsTheWater) {
  const RawPool pool(kW, kH, kBlueWater, {kFinA});
  Detector d;
  for (int i = 0; i < 30; ++i)
    d.Frame(pool.source());
  ASSERT_TRUE(d.water.water()[WaterCell(kBlueWater)]);
  d.water.Reset();
  EXPECT_FALSE(d.water.water()[WaterCell(kBlueWater)]);
  EXPECT_EQ(d.water.Share(WaterCell(kBlueWater)), 0.0);
  d.Frame(pool.source());
  EXPECT_TRUE(d.blobs.empty()) << "the water is back in the mask";
}

TEST(WaterModel, WeighsTheFinsAndTheirSurroundingsDown) {
  WaterModel m;
  const int cols = 10, rows = 10, step = 8, offset = 4;
  std::vector<uint16_t> cells(cols * rows, 1);
  // Grid point (i, j) is block (i * 8 + 4, j * 8 + 4), pixel (16 i + 8, 16 j + 8).
  for (int j = 4; j <= 5; ++j)
    for (int i = 4; i <= 5; ++i)
      cells[j * cols + i] = 2;
  const std::vector<Box> fins = {{70, 70, 20, 20}};  // grown by half: 60..100 holds 72 and 88
  const WaterModelParams params;
  for (int f = 0; f < 300; ++f)
    m.Update(cells, cols, rows, step, offset, fins, params);
  // The four points near the fin weigh a quarter: 1 of 97 rather than 4 of 100.
  EXPECT_NEAR(m.Share(2), 1.0 / 97, 1e-3);
  EXPECT_FALSE(m.water()[2]);
  EXPECT_TRUE(m.water()[1]);
  EXPECT_NEAR(m.Share(1), 96.0 / 97, 0.01);  // 1 - (29/30)^300 of it
  // Without the fin they are 4% of the samples: water by 2%.
  for (int f = 0; f < 300; ++f)
    m.Update(cells, cols, rows, step, offset, {}, params);
  EXPECT_NEAR(m.Share(2), 0.04, 0.001);
  EXPECT_TRUE(m.water()[2]);
}
