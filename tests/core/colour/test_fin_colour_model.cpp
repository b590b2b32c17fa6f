// Calibration by likelihood ratio on raw frames: water 10 degrees of hue from the fins.
#include <gtest/gtest.h>

#include "colour/color_segmenter.h"
#include "colour/fin_colour_model.h"
#include "colour/hsv_calibration.h"
#include "raw_pool.h"

using namespace divertrack;
using namespace divertrack_test;

namespace {

constexpr int kW = 320, kH = 240;
// Dark-blue fins in blue water (OpenCV hue 112.5 against 107.5: 10 degrees), the pool clip's
// failure: the fins' box holds water, and the water's colour is close to theirs.
constexpr int kWater[3] = {30, 80, 150};
const RawEllipse kLeftFin{100, 120, 30, 14, 30, 65, 170};
const RawEllipse kRightFin{220, 120, 30, 14, 30, 65, 170};

struct Calibrated {
  ColorSegmenter seg;
  FinColourModel model;
  HsvBox box;
  bool ok = false;
};

void Calibrate(const ColorSource &src, const Box &region, Calibrated *c) {
  c->seg.UpdateWhiteBalance(src, WhiteBalance::kNone);
  std::vector<Hsv> inside, outside;
  c->seg.SampleRegion(src, region.x, region.y, region.width, region.height, &inside);
  c->seg.SampleOutside(src, region.x, region.y, region.width, region.height, 2, &outside);
  c->ok = c->model.Learn(inside, outside, FinColourParams(), &c->box);
}

// Mask coverage of the water (outside both fins' boxes) and of each fin's box.
void Coverage(const cv::Mat &mask, double *water, double *left, double *right) {
  double unused;
  const Box both = kLeftFin.box().Union(kRightFin.box());
  MaskCoverage(mask, both, &unused, water);
  MaskCoverage(mask, kLeftFin.box(), left, &unused);
  MaskCoverage(mask, kRightFin.box(), right, &unused);
}

}  // namespace

TEST(FinColourModel, PercentilesOfTheFinsBoxTakeInTheWater) {
  // What calibrate did before: the box from the region's percentiles. A quarter of the fins'
  // box is water, more than the 5% the percentiles drop, so the box holds the water.
  const RawPool pool(kW, kH, kWater, {kLeftFin, kRightFin});
  ColorSegmenter seg;
  seg.UpdateWhiteBalance(pool.source(), WhiteBalance::kNone);
  const Box r = kLeftFin.box();
  std::vector<Hsv> inside;
  seg.SampleRegion(pool.source(), r.x, r.y, r.width, r.height, &inside);
  HsvBox box;
  ASSERT_TRUE(LearnHsvBox(inside, CalibrationParams(), &box));
  seg.Classify(pool.source(), box);
  double water, left, right;
  Coverage(seg.mask(), &water, &left, &right);
  EXPECT_GT(water, 0.5) << "the cause the likelihood ratio removes";
}

// Calibrates on `region` of the two-fin pool: the water must leave the mask, both fins stay.
static void ExpectFinsWithoutWater(const Box &region) {
  const RawPool pool(kW, kH, kWater, {kLeftFin, kRightFin});
  Calibrated c;
  Calibrate(pool.source(), region, &c);
  ASSERT_TRUE(c.ok);
  c.seg.Classify(pool.source(), c.box, &c.model);
  double water, left, right;
  Coverage(c.seg.mask(), &water, &left, &right);
  EXPECT_LT(water, 0.01);
  // An ellipse fills pi/4 of its box.
  EXPECT_GT(left, 0.7);
  EXPECT_GT(right, 0.7) << "the other fin, outside the region, is found too";
  EXPECT_FALSE(c.model.Accepts(RgbToHsv(kWater[0], kWater[1], kWater[2])));
  EXPECT_TRUE(c.model.Accepts(RgbToHsv(kLeftFin.r, kLeftFin.g, kLeftFin.b)));
}

TEST(FinColourModel, SeparatesWaterTenDegreesFromTheFins) {
  // The fin's whole box: a fifth of it is water.
  ExpectFinsWithoutWater(kLeftFin.box());
}

TEST(FinColourModel, RegionInsideTheFinIsLearntAgainstTheRestOfTheFrame) {
  ExpectFinsWithoutWater({90, 115, 20, 10});
}

TEST(FinColourModel, RegionOfWaterLearnsNothing) {
  // Water is as common around a patch of water as in it: no colour passes the ratio, and a
  // model learnt before stays as it was.
  const RawPool pool(kW, kH, kWater, {kLeftFin, kRightFin});
  Calibrated c;
  Calibrate(pool.source(), kLeftFin.box(), &c);
  ASSERT_TRUE(c.ok);
  const uint32_t generation = c.model.generation();
  const int bins = c.model.accepted_bins();
  HsvBox box;
  std::vector<Hsv> inside, outside;
  c.seg.SampleRegion(pool.source(), 10, 10, 60, 40, &inside);
  c.seg.SampleOutside(pool.source(), 10, 10, 60, 40, 2, &outside);
  EXPECT_FALSE(c.model.Learn(inside, outside, FinColourParams(), &box));
  EXPECT_EQ(c.model.generation(), generation);
  EXPECT_EQ(c.model.accepted_bins(), bins);
  EXPECT_FALSE(c.model.Learn(inside, {}, FinColourParams(), &box)) << "no surroundings";
}

TEST(FinColourModel, ANewModelRebuildsTheTable) {
  const RawPool pool(kW, kH, kWater, {kLeftFin, kRightFin});
  Calibrated c;
  Calibrate(pool.source(), kLeftFin.box(), &c);
  ASSERT_TRUE(c.ok);
  c.seg.Classify(pool.source(), c.box, &c.model);
  const int builds = c.seg.table_builds();
  c.seg.Classify(pool.source(), c.box, &c.model);
  EXPECT_EQ(c.seg.table_builds(), builds) << "same model: table kept";
  c.seg.Classify(pool.source(), c.box);
  EXPECT_EQ(c.seg.table_builds(), builds + 1) << "without the model";
  double water, left, right;
  Coverage(c.seg.mask(), &water, &left, &right);
  EXPECT_GT(water, 0.1) << "the envelope alone admits the water's shades nearest the fins";
}
