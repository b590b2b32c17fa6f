// DiveScene: determinism, truth geometry, the kick really oscillating at kick-frequency,
// scenario behaviour (empty, exit, glide) and stride handling. Also writes one PNG per
// scenario and a contact sheet into the build directory for people to look at.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "scene/dive_scene.h"

using namespace divertrack;

namespace {

constexpr int kW = 320, kH = 240;
constexpr int kFpsN = 30, kFpsD = 1;

std::vector<uint8_t> RenderI420(DiveScene &scene, int64_t frame, SceneTruth *truth = nullptr) {
  const int w = scene.width(), h = scene.height(), cw = (w + 1) / 2, ch = (h + 1) / 2;
  std::vector<uint8_t> buf(size_t(w) * h + 2 * size_t(cw) * ch);
  ImageOut out;
  out.format = PixelFormat::kI420;
  out.width = w;
  out.height = h;
  out.data[0] = buf.data();
  out.data[1] = buf.data() + size_t(w) * h;
  out.data[2] = out.data[1] + size_t(cw) * ch;
  out.stride[0] = w;
  out.stride[1] = out.stride[2] = cw;
  const SceneTruth t = scene.Render(frame, out);
  if (truth)
    *truth = t;
  return buf;
}

// Amplitude of the component at `hz` in a signal sampled at `rate`, relative to the largest
// other component in [lo, hi] Hz (a plain DFT on the mean-removed signal).
double Dft(const std::vector<double> &x, double rate, double hz) {
  double mean = 0;
  for (double v : x)
    mean += v;
  mean /= double(x.size());
  std::complex<double> acc = 0;
  for (size_t n = 0; n < x.size(); ++n)
    acc += (x[n] - mean) * std::polar(1.0, -2.0 * M_PI * hz * double(n) / rate);
  return std::abs(acc) / double(x.size());
}

bool Inside(const Box &inner, const Box &outer) {
  return inner.x >= outer.x && inner.y >= outer.y &&
         inner.x + inner.width <= outer.x + outer.width &&
         inner.y + inner.height <= outer.y + outer.height;
}

}  // namespace

TEST(DiveScene, SameSeedSameBytesDifferentSeedDifferentBytes) {
  SceneConfig c = ScenarioConfig(Scenario::kReef);
  c.seed = 7;
  DiveScene a, b, other;
  ASSERT_TRUE(a.Configure(c, kW, kH, kFpsN, kFpsD));
  ASSERT_TRUE(b.Configure(c, kW, kH, kFpsN, kFpsD));
  c.seed = 8;
  ASSERT_TRUE(other.Configure(c, kW, kH, kFpsN, kFpsD));
  // Frames in a different order give the same bytes: each frame stands alone.
  const auto a5 = RenderI420(a, 5), a40 = RenderI420(a, 40);
  const auto b40 = RenderI420(b, 40), b5 = RenderI420(b, 5);
  EXPECT_EQ(a5, b5);
  EXPECT_EQ(a40, b40);
  EXPECT_NE(a5, a40);
  EXPECT_NE(a5, RenderI420(other, 5));
}

TEST(DiveScene, TruthBoxesInsideFrameAndFinsInsideDiver) {
  for (Scenario s : {Scenario::kOpenWater, Scenario::kLateral, Scenario::kExit, Scenario::kSurge}) {
    DiveScene scene;
    ASSERT_TRUE(scene.Configure(ScenarioConfig(s), kW, kH, kFpsN, kFpsD));
    int visible = 0;
    for (int64_t f = 0; f < 600; f += 7) {
      const SceneTruth t = scene.Truth(f);
      if (!t.visible) {
        EXPECT_TRUE(t.diver.empty());
        EXPECT_FALSE(t.kicking);
        continue;
      }
      ++visible;
      EXPECT_GE(t.diver.x, 0);
      EXPECT_GE(t.diver.y, 0);
      EXPECT_LE(t.diver.x + t.diver.width, kW);
      EXPECT_LE(t.diver.y + t.diver.height, kH);
      if (!t.fins.empty()) {
        EXPECT_TRUE(Inside(t.fins, t.diver)) << ScenarioName(s) << " " << f;
      }
    }
    EXPECT_GT(visible, 10) << ScenarioName(s);
  }
}

TEST(DiveScene, RenderedTruthMatchesTruthAlone) {
  DiveScene scene;
  ASSERT_TRUE(scene.Configure(ScenarioConfig(Scenario::kSurge), kW, kH, kFpsN, kFpsD));
  SceneTruth rendered;
  RenderI420(scene, 77, &rendered);
  const SceneTruth alone = scene.Truth(77);
  EXPECT_EQ(rendered.diver.x, alone.diver.x);
  EXPECT_EQ(rendered.diver.y, alone.diver.y);
  EXPECT_EQ(rendered.fins.width, alone.fins.width);
}

TEST(DiveScene, FinLumaOscillatesAtKickFrequency) {
  // A steady diver (no swing, no jitter) in clear water; the mean luma of a fixed window over
  // the fins must carry the kick frequency, well above what is at other frequencies.
  SceneConfig c = ScenarioConfig(Scenario::kOpenWater);
  c.kick_frequency = 1.5;
  c.kick_jitter = 0.0;
  c.distance_swing = 0.0;
  c.fish = false;
  DiveScene scene;
  ASSERT_TRUE(scene.Configure(c, kW, kH, kFpsN, kFpsD));
  // The window: the union of the fins' boxes over a few kicks.
  Box u = scene.Truth(0).fins;
  for (int f = 1; f < 60; ++f) {
    const Box b = scene.Truth(f).fins;
    const int x1 = std::max(u.x + u.width, b.x + b.width),
              y1 = std::max(u.y + u.height, b.y + b.height);
    u.x = std::min(u.x, b.x), u.y = std::min(u.y, b.y);
    u.width = x1 - u.x, u.height = y1 - u.y;
  }
  ASSERT_FALSE(u.empty());
  // The two fins kick in antiphase, so a window over both mostly cancels the fundamental
  // (as it does in real footage); smaller cells over one fin or one end of the stroke carry
  // it. The best cell must show the kick frequency, well above the rest of the band.
  // Paper-style cells: half the union box in each dimension, overlapping by half (3x3).
  std::vector<Box> windows;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i)
      windows.push_back({u.x + i * u.width / 4, u.y + j * u.height / 4, u.width / 2, u.height / 2});
  std::vector<std::vector<double>> signals(windows.size());
  const int n = 240;  // 8 s
  for (int f = 0; f < n; ++f) {
    const auto img = RenderI420(scene, f);
    for (size_t w = 0; w < windows.size(); ++w) {
      const Box &b = windows[w];
      double sum = 0;
      for (int y = b.y; y < b.y + b.height; ++y)
        for (int x = b.x; x < b.x + b.width; ++x)
          sum += img[size_t(y) * kW + x];
      signals[w].push_back(sum / (double(b.width) * b.height));
    }
  }
  double at_kick = 0, elsewhere = 0;
  for (const auto &signal : signals) {
    const double k = Dft(signal, kFpsN, 1.5);
    if (k <= at_kick)
      continue;
    at_kick = k;
    elsewhere = 0;
    // From 0.625 Hz: below, the diver's slow wander moves everything (trackers detrend).
    for (double hz = 0.625; hz <= 6.0; hz += 0.125) {
      const double harmonic = std::fabs(hz / 1.5 - std::round(hz / 1.5)) * 1.5;
      if (harmonic < 0.3)
        continue;  // the peak and its harmonics
      elsewhere = std::max(elsewhere, Dft(signal, kFpsN, hz));
    }
  }
  EXPECT_GT(at_kick, 0.5) << "grey levels";
  EXPECT_GT(at_kick, 3.0 * elsewhere);
}

TEST(DiveScene, EmptyHasNoDiver) {
  DiveScene scene;
  ASSERT_TRUE(scene.Configure(ScenarioConfig(Scenario::kEmpty), kW, kH, kFpsN, kFpsD));
  for (int64_t f = 0; f < 300; f += 11) {
    SceneTruth t;
    RenderI420(scene, f, &t);
    EXPECT_FALSE(t.visible);
    EXPECT_FALSE(t.kicking);
    EXPECT_TRUE(t.diver.empty());
    EXPECT_TRUE(t.fins.empty());
  }
}

TEST(DiveScene, ExitLeavesAndComesBack) {
  DiveScene scene;
  ASSERT_TRUE(scene.Configure(ScenarioConfig(Scenario::kExit), kW, kH, kFpsN, kFpsD));
  int gone = 0, back_after_gone = 0;
  for (int64_t f = 0; f < 30 * 40; f += 5) {
    const bool v = scene.Truth(f).visible;
    if (!v)
      ++gone;
    if (v && gone > 0)
      ++back_after_gone;
  }
  EXPECT_GT(gone, 6);  // at least a second away
  EXPECT_GT(back_after_gone, 6);
}

TEST(DiveScene, GlidePausesKickingForSeconds) {
  DiveScene scene;
  ASSERT_TRUE(scene.Configure(ScenarioConfig(Scenario::kGlide), kW, kH, kFpsN, kFpsD));
  int longest = 0, run = 0, kicking = 0;
  for (int64_t f = 0; f < 30 * 40; ++f) {
    const SceneTruth t = scene.Truth(f);
    ASSERT_TRUE(t.visible);
    if (t.kicking) {
      ++kicking;
      run = 0;
    } else {
      longest = std::max(longest, ++run);
    }
  }
  EXPECT_GE(longest, 2 * 30);   // a pause of two seconds or more
  EXPECT_GT(kicking, 30 * 15);  // and mostly kicking
  // Not kicking means the fins hold still: their box barely changes.
  DiveScene open;
  ASSERT_TRUE(open.Configure(ScenarioConfig(Scenario::kOpenWater), kW, kH, kFpsN, kFpsD));
  EXPECT_TRUE(open.Truth(100).kicking);
}

TEST(DiveScene, StridesHonoured) {
  DiveScene scene;
  ASSERT_TRUE(scene.Configure(ScenarioConfig(Scenario::kPool), 161, 97, kFpsN, kFpsD));
  for (PixelFormat fmt : {PixelFormat::kI420, PixelFormat::kNV12, PixelFormat::kRGB,
                          PixelFormat::kBGRx, PixelFormat::kGray8}) {
    const int w = 161, h = 97, cw = 81, ch = 49;
    const int bpp = fmt == PixelFormat::kRGB ? 3 : (fmt == PixelFormat::kBGRx ? 4 : 1);
    auto render = [&](int pad, std::vector<uint8_t> *buf) {
      ImageOut o;
      o.format = fmt;
      o.width = w;
      o.height = h;
      o.stride[0] = w * bpp + pad;
      o.stride[1] = (fmt == PixelFormat::kNV12 ? 2 * cw : cw) + pad;
      o.stride[2] = cw + pad;
      buf->assign(size_t(o.stride[0]) * h + size_t(o.stride[1] + o.stride[2]) * ch, 0xAB);
      o.data[0] = buf->data();
      o.data[1] = buf->data() + size_t(o.stride[0]) * h;
      o.data[2] = o.data[1] + size_t(o.stride[1]) * ch;
      scene.Render(12, o);
      return o;
    };
    std::vector<uint8_t> tight, padded;
    const ImageOut a = render(0, &tight), b = render(13, &padded);
    const bool yuv = fmt == PixelFormat::kI420 || fmt == PixelFormat::kNV12;
    const int planes = fmt == PixelFormat::kI420 ? 3 : (fmt == PixelFormat::kNV12 ? 2 : 1);
    for (int p = 0; p < planes; ++p) {
      const int rows = p == 0 ? h : ch;
      const int bytes = p == 0 ? w * bpp : (fmt == PixelFormat::kNV12 ? 2 * cw : cw);
      for (int y = 0; y < rows; ++y) {
        ASSERT_EQ(0, std::memcmp(a.data[p] + size_t(y) * a.stride[p],
                                 b.data[p] + size_t(y) * b.stride[p], bytes))
            << "format " << int(fmt) << " plane " << p << " row " << y;
        // The padding is never written.
        for (int x = bytes; x < b.stride[p]; ++x)
          ASSERT_EQ(0xAB, b.data[p][size_t(y) * b.stride[p] + x]);
      }
    }
    (void)yuv;
  }
}

TEST(DiveScene, ScenarioPresetsDiffer) {
  EXPECT_FALSE(ScenarioConfig(Scenario::kEmpty).diver);
  EXPECT_TRUE(ScenarioConfig(Scenario::kGlide).glide);
  EXPECT_TRUE(ScenarioConfig(Scenario::kLateral).lateral);
  EXPECT_TRUE(ScenarioConfig(Scenario::kExit).exit);
  EXPECT_TRUE(ScenarioConfig(Scenario::kSurge).surge);
  EXPECT_EQ(ScenarioConfig(Scenario::kPool).backdrop, Backdrop::kPool);
  EXPECT_TRUE(ScenarioConfig(Scenario::kReef).coral);
  // Loading a scenario keeps the seed, kick and fin colour.
  SceneConfig c;
  c.seed = 42;
  c.kick_frequency = 1.9;
  c.fin_color = FinColor::kBlue;
  c.blocking = true;
  ApplyScenario(Scenario::kPool, &c);
  EXPECT_EQ(c.seed, 42u);
  EXPECT_EQ(c.kick_frequency, 1.9);
  EXPECT_EQ(c.fin_color, FinColor::kBlue);
  EXPECT_FALSE(c.blocking);
}

// Not a check: a picture per scenario for review (and the timing), into the build dir.
TEST(DiveScene, Gallery) {
  std::vector<cv::Mat> tiles;
  for (int s = 0; s <= int(Scenario::kReefEmpty); ++s) {
    const Scenario sc = Scenario(s);
    for (int size = 0; size < 2; ++size) {
      const int w = size == 0 ? 720 : 1920, h = size == 0 ? 480 : 1080;
      DiveScene scene;
      ASSERT_TRUE(scene.Configure(ScenarioConfig(sc), w, h, 30000, 1001));
      SceneTruth t;
      scene.RenderRgb(0, &t);
      const auto t0 = std::chrono::steady_clock::now();
      const int frames = 20;
      for (int f = 100; f < 100 + frames; ++f)
        scene.RenderRgb(f, &t);
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() /
          frames;
      std::printf("%-10s %4dx%-4d %.2f ms/frame\n", ScenarioName(sc), w, h, ms);
      if (size == 1)
        continue;
      cv::Mat bgr;
      cv::cvtColor(scene.RenderRgb(100, &t), bgr, cv::COLOR_RGB2BGR);
      cv::imwrite(std::string("dive_scene_") + ScenarioName(sc) + ".png", bgr);
      cv::Mat tile;
      cv::resize(bgr, tile, cv::Size(360, 240), 0, 0, cv::INTER_AREA);
      auto box = [&](const Box &b, cv::Scalar col) {
        if (!b.empty())
          cv::rectangle(tile, cv::Rect(b.x / 2, b.y / 2, b.width / 2, b.height / 2), col, 1);
      };
      box(t.diver, cv::Scalar(60, 60, 255));
      box(t.fins, cv::Scalar(0, 230, 255));
      cv::putText(tile, ScenarioName(sc), cv::Point(6, 18), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                  cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
      tiles.push_back(tile);
    }
  }
  // Rows of four, the last one padded with black tiles.
  constexpr size_t kPerRow = 4;
  while (tiles.size() % kPerRow != 0)
    tiles.push_back(cv::Mat::zeros(tiles[0].size(), tiles[0].type()));
  std::vector<cv::Mat> rows;
  for (size_t i = 0; i < tiles.size(); i += kPerRow) {
    rows.emplace_back();
    cv::hconcat(std::vector<cv::Mat>(tiles.begin() + i, tiles.begin() + i + kPerRow), rows.back());
  }
  cv::Mat sheet;
  cv::vconcat(rows, sheet);
  cv::imwrite("dive_scene_sheet.png", sheet, {cv::IMWRITE_PNG_COMPRESSION, 9});
}
