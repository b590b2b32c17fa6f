// Blobs from rendered underwater frames: boxes, areas, filtering, ranking, colours.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "colour/blob_extractor.h"
#include "colour/color_segmenter.h"
#include "scene_source.h"

using namespace divertrack;
using namespace divertrack_test;

namespace {

std::vector<Blob> Find(const WaterScene &s, const HsvBox &box, const BlobParams &params = {},
                       SceneFormat fmt = SceneFormat::kI420) {
  SceneFrame f(s, fmt);
  ColorSegmenter seg;
  seg.UpdateWhiteBalance(f.source(), WhiteBalance::kGrayWorld);
  seg.Classify(f.source(), box);
  BlobExtractor ex;
  std::vector<Blob> blobs;
  ex.Extract(seg.mask(), f.source(), params, &blobs);
  return blobs;
}

void ExpectBoxNear(const Blob &b, const SceneBox &t, int tol = 3) {
  EXPECT_NEAR(b.box.x, t.x, tol);
  EXPECT_NEAR(b.box.y, t.y, tol);
  EXPECT_NEAR(b.box.x + b.box.width, t.x + t.w, tol);
  EXPECT_NEAR(b.box.y + b.box.height, t.y + t.h, tol);
}

}  // namespace

TEST(BlobExtractor, YellowAndBlueFinsWithBoxesWithin3px) {
  const WaterScene s =
      RenderWaterScene(720, 480,
                       {Fin(kYellowFin, 180, 150, 50, 30), Fin(kBlueFin, 470, 330, 45, 28),
                        Fin(kYellowFin, 560, 110, 30, 20)});
  const std::vector<Blob> yellow = Find(s, PresetBox(ColorPreset::kYellow));
  ASSERT_EQ(yellow.size(), 2u);
  ExpectBoxNear(yellow[0], s.boxes[0]);  // the larger first
  ExpectBoxNear(yellow[1], s.boxes[2]);
  EXPECT_NEAR(yellow[0].cx, 180, 1.5);
  EXPECT_NEAR(yellow[0].cy, 150, 1.5);
  EXPECT_NEAR(yellow[0].area, M_PI * 50 * 30, 0.08 * M_PI * 50 * 30);
  // Mean colour is the frame's own (cast included): more green than red, little blue.
  EXPECT_GT(yellow[0].g, yellow[0].r);
  EXPECT_LT(yellow[0].b, yellow[0].r);
  const std::vector<Blob> blue = Find(s, PresetBox(ColorPreset::kBlue));
  ASSERT_EQ(blue.size(), 1u);
  ExpectBoxNear(blue[0], s.boxes[1]);
  EXPECT_GT(blue[0].b, blue[0].g);
}

TEST(BlobExtractor, SameBlobsFromEveryFormat) {
  const WaterScene s = RenderWaterScene(
      640, 360, {Fin(kYellowFin, 200, 120, 40, 25), Fin(kYellowFin, 450, 250, 60, 35)});
  const std::vector<Blob> ref = Find(s, PresetBox(ColorPreset::kYellow));
  ASSERT_EQ(ref.size(), 2u);
  for (SceneFormat fmt : {SceneFormat::kNV12, SceneFormat::kBGRx}) {
    const std::vector<Blob> got = Find(s, PresetBox(ColorPreset::kYellow), {}, fmt);
    ASSERT_EQ(got.size(), ref.size()) << SceneFormatName(fmt);
    for (size_t i = 0; i < ref.size(); ++i) {
      EXPECT_NEAR(got[i].box.x, ref[i].box.x, 2) << SceneFormatName(fmt);
      EXPECT_NEAR(got[i].box.y, ref[i].box.y, 2);
      EXPECT_NEAR(got[i].box.width, ref[i].box.width, 2);
      EXPECT_NEAR(got[i].box.height, ref[i].box.height, 2);
      EXPECT_NEAR(got[i].area, ref[i].area, 0.05 * ref[i].area);
      EXPECT_NEAR(got[i].r, ref[i].r, 6);
      EXPECT_NEAR(got[i].g, ref[i].g, 6);
      EXPECT_NEAR(got[i].b, ref[i].b, 6);
    }
  }
}

TEST(BlobExtractor, AreasBelowMinAreaAreDropped) {
  // 20x14 px ellipse: ~220 px, 0.00064 of 720x480; 120x70: ~6600 px, 0.019.
  const WaterScene s = RenderWaterScene(
      720, 480, {Fin(kYellowFin, 200, 160, 60, 35), Fin(kYellowFin, 520, 300, 10, 7)});
  BlobParams p;
  p.min_area = 0.0003;
  ASSERT_EQ(Find(s, PresetBox(ColorPreset::kYellow), p).size(), 2u);
  p.min_area = 0.005;
  const std::vector<Blob> big = Find(s, PresetBox(ColorPreset::kYellow), p);
  ASSERT_EQ(big.size(), 1u);
  ExpectBoxNear(big[0], s.boxes[0]);
  p.min_area = 0.0;
  p.max_area = 0.005;
  const std::vector<Blob> small = Find(s, PresetBox(ColorPreset::kYellow), p);
  ASSERT_EQ(small.size(), 1u);
  ExpectBoxNear(small[0], s.boxes[1]);
}

TEST(BlobExtractor, MaxBlobsKeepsTheLargest) {
  std::vector<SceneEllipse> fins;
  for (int i = 0; i < 5; ++i)
    fins.push_back(Fin(kYellowFin, 80 + 140 * i, 240, 20 + 5 * i, 20));
  const WaterScene s = RenderWaterScene(720, 480, fins);
  BlobParams p;
  p.max_blobs = 3;
  const std::vector<Blob> blobs = Find(s, PresetBox(ColorPreset::kYellow), p);
  ASSERT_EQ(blobs.size(), 3u);
  ExpectBoxNear(blobs[0], s.boxes[4]);
  ExpectBoxNear(blobs[1], s.boxes[3]);
  ExpectBoxNear(blobs[2], s.boxes[2]);
}

TEST(BlobExtractor, LowFillIsRejected) {
  // A thin diagonal streak fills little of its box.
  WaterScene s = RenderWaterScene(400, 300, {Fin(kYellowFin, 100, 100, 40, 25)});
  for (int i = 0; i < 200; ++i)
    for (int t = -6; t <= 6; ++t) {
      uint8_t *p = &s.rgb[(size_t(50 + i) * s.width + 180 + i + t) * 3];
      const uint8_t *fin = s.pixel(100, 100);
      p[0] = fin[0];
      p[1] = fin[1];
      p[2] = fin[2];
    }
  BlobParams p;
  p.min_fill = 0.0;
  EXPECT_EQ(Find(s, PresetBox(ColorPreset::kYellow), p).size(), 2u);
  p.min_fill = 0.25;
  const std::vector<Blob> blobs = Find(s, PresetBox(ColorPreset::kYellow), p);
  ASSERT_EQ(blobs.size(), 1u);
  ExpectBoxNear(blobs[0], s.boxes[0]);
}

TEST(BlobExtractor, RedPresetWrapsAroundZeroHue) {
  const WaterScene s = RenderWaterScene(
      720, 480, {Fin(kRedFin, 250, 200, 50, 30), Fin(kOrangeFin, 500, 300, 50, 30)});
  SceneFrame f(s, SceneFormat::kI420);
  ColorSegmenter seg;
  seg.UpdateWhiteBalance(f.source(), WhiteBalance::kGrayWorld);
  // The balanced red fin really straddles 0: some hues near 179, some near 0.
  int high = 0, low = 0;
  for (int by = 95; by < 105; ++by)
    for (int bx = 115; bx < 135; ++bx) {
      const int h = seg.BalancedHsv(f.source(), bx, by).h;
      high += h >= 170;
      low += h <= 8;
    }
  EXPECT_GT(high, 10);
  EXPECT_GT(low, 10);
  const std::vector<Blob> red = Find(s, PresetBox(ColorPreset::kRed));
  ASSERT_EQ(red.size(), 1u);
  ExpectBoxNear(red[0], s.boxes[0]);
  // Either half of the wrapped range alone breaks the fin up or misses it.
  HsvBox upper = PresetBox(ColorPreset::kRed);
  upper.hue_max = 179;
  const std::vector<Blob> part = Find(s, upper);
  EXPECT_TRUE(part.empty() || part[0].area < 0.8 * red[0].area);
  const std::vector<Blob> orange = Find(s, PresetBox(ColorPreset::kOrange));
  ASSERT_EQ(orange.size(), 1u);
  ExpectBoxNear(orange[0], s.boxes[1]);
}

TEST(BlobExtractor, StridedOddFrame) {
  const WaterScene s = RenderWaterScene(333, 211, {Fin(kBlueFin, 300, 190, 30, 20)});
  const std::vector<Blob> blobs = Find(s, PresetBox(ColorPreset::kBlue));
  ASSERT_EQ(blobs.size(), 1u);
  ExpectBoxNear(blobs[0], s.boxes[0]);
  EXPECT_LE(blobs[0].box.x + blobs[0].box.width, 333);
  EXPECT_LE(blobs[0].box.y + blobs[0].box.height, 211);
}

TEST(BlobExtractor, CleanedMaskEqualsWholeFrameMorphology) {
  // Specks, pinholed blobs and blobs on the frame's edges, in one corner or spread out: the
  // clean-up restricted to the set pixels' box must give the whole-frame result, and so must
  // the blobs labelled in it. One extractor for every mask, as an element uses it: its
  // buffers hold the previous frames' pixels around the box.
  std::mt19937 rng(9);
  const int w = 180, h = 120;
  SceneFrame frame(RenderWaterScene(2 * w, 2 * h, {}), SceneFormat::kI420);
  BlobExtractor ex;
  for (int trial = 0; trial < 40; ++trial) {
    cv::Mat mask = cv::Mat::zeros(h, w, CV_8UC1);
    const int spread = trial % 2 ? w : 30;
    std::uniform_int_distribution<int> x(0, spread - 1), y(0, std::min(h, spread) - 1);
    for (int k = 0; k < 4; ++k)
      cv::ellipse(mask, cv::Point(x(rng), y(rng)), cv::Size(2 + x(rng) % 12, 2 + y(rng) % 8), 0, 0,
                  360, 255, cv::FILLED);
    for (int k = 0; k < 30; ++k)
      mask.at<uint8_t>(y(rng), x(rng)) ^= 255;  // specks and pinholes
    if (trial % 5 == 0)
      mask.row(h - 1).colRange(w / 2, w).setTo(255);
    for (int open : {0, 2, 3, 5})
      for (int close : {0, 3, 4}) {
        BlobParams params;
        params.open_size = open;
        params.close_size = close;
        std::vector<Blob> blobs;
        ex.Extract(mask, frame.source(), params, &blobs);
        cv::Mat expected = mask.clone();
        if (open > 1)
          cv::morphologyEx(expected, expected, cv::MORPH_OPEN,
                           cv::getStructuringElement(cv::MORPH_RECT, cv::Size(open, open)));
        if (close > 1)
          cv::morphologyEx(expected, expected, cv::MORPH_CLOSE,
                           cv::getStructuringElement(cv::MORPH_RECT, cv::Size(close, close)));
        ASSERT_EQ(ex.cleaned().size(), expected.size());
        EXPECT_EQ(cv::countNonZero(ex.cleaned() != expected), 0)
            << "trial " << trial << " open " << open << " close " << close;
        // The blobs' boxes: the whole frame's components that pass the size and fill tests.
        cv::Mat labels, stats, centroids;
        const int n = cv::connectedComponentsWithStats(expected, labels, stats, centroids, 8);
        std::vector<std::array<int, 4>> want, got;
        for (int i = 1; i < n; ++i) {
          const int *st = stats.ptr<int>(i);
          const double area = st[cv::CC_STAT_AREA];
          if (area >= params.min_area * w * h && area <= params.max_area * w * h &&
              area >= params.min_fill * st[cv::CC_STAT_WIDTH] * st[cv::CC_STAT_HEIGHT])
            want.push_back({2 * st[cv::CC_STAT_LEFT], 2 * st[cv::CC_STAT_TOP],
                            2 * st[cv::CC_STAT_WIDTH], 2 * st[cv::CC_STAT_HEIGHT]});
        }
        for (const Blob &b : blobs)
          got.push_back({b.box.x, b.box.y, b.box.width, b.box.height});
        std::sort(want.begin(), want.end());
        std::sort(got.begin(), got.end());
        if (want.size() <= size_t(params.max_blobs)) {
          EXPECT_EQ(got, want) << "trial " << trial << " open " << open << " close " << close;
        }
      }
  }
}

TEST(BlobExtractor, ABlobWiderThanFinsCanBeIsRejected) {
  // The bound from the fins' physics: 0.6 m 1 m away across a 50 degree field of view.
  EXPECT_NEAR(MaxFinExtent(), 0.6 / (2 * std::tan(25 * M_PI / 180)), 1e-9);
  EXPECT_GT(MaxFinExtent(), 0.6);
  EXPECT_LT(MaxFinExtent(), 0.7);
  const int w = 720, h = 480;
  const WaterScene s = RenderWaterScene(
      w, h, {Fin(kYellowFin, 360, 120, 0.35 * w, 40), Fin(kYellowFin, 360, 360, 0.25 * w, 40)});
  BlobParams unlimited;
  ASSERT_EQ(Find(s, PresetBox(ColorPreset::kYellow), unlimited).size(), 2u);
  BlobParams gated;
  gated.max_extent = MaxFinExtent();
  // 0.70 of the frame's width is more than any fin; 0.50 is a fin close by.
  const std::vector<Blob> blobs = Find(s, PresetBox(ColorPreset::kYellow), gated);
  ASSERT_EQ(blobs.size(), 1u);
  ExpectBoxNear(blobs[0], s.boxes[1]);
  // The extent is the longer side, whichever it is.
  const WaterScene tall = RenderWaterScene(w, h, {Fin(kYellowFin, 360, 240, 30, 0.34 * w)});
  EXPECT_TRUE(Find(tall, PresetBox(ColorPreset::kYellow), gated).empty());
  EXPECT_EQ(Find(tall, PresetBox(ColorPreset::kYellow), unlimited).size(), 1u);
}
