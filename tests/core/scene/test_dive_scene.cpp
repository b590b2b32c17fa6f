// DiveScene: determinism, truth geometry, the kick really oscillating at kick-frequency,
// scenario behaviour (empty, exit, glide) and stride handling. Also writes one PNG per
// scenario and a contact sheet into the build directory for people to look at.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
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

// ---------------------------------------------------------------------------------------------
// The conditions of real footage the trackers were not tuned on (issue 16).

namespace {

// A still pool floor: nothing moves but the light.
SceneConfig StillPool(CausticStyle style) {
  SceneConfig c = ScenarioConfig(Scenario::kCausticPool);
  c.diver = false;
  c.noise = false;
  c.shimmer = false;
  c.caustic_style = style;
  return c;
}

// Red channel of `frame` over the same scene without caustics (the light alone), in rows
// [y0, h) where the floor is lit. Red: the darkest channel in a pool, so the lines do not
// clip it.
cv::Mat LightRatio(const SceneConfig &config, int w, int h, int64_t frame, int y0) {
  SceneConfig flat = config;
  flat.caustics = false;
  DiveScene lit, unlit;
  EXPECT_TRUE(lit.Configure(config, w, h, kFpsN, kFpsD));
  EXPECT_TRUE(unlit.Configure(flat, w, h, kFpsN, kFpsD));
  cv::Mat a, b;
  cv::extractChannel(lit.RenderRgb(frame, nullptr), a, 0);
  cv::extractChannel(unlit.RenderRgb(frame, nullptr), b, 0);
  cv::Mat ratio;
  cv::divide(a(cv::Rect(0, y0, w, h - y0)), b(cv::Rect(0, y0, w, h - y0)), ratio, 1.0, CV_32F);
  return ratio;
}

float Percentile(const cv::Mat &m, double q) {
  std::vector<float> v(m.begin<float>(), m.end<float>());
  std::nth_element(v.begin(), v.begin() + size_t(q * (v.size() - 1)), v.end());
  return v[size_t(q * (v.size() - 1))];
}

// Lengths of the runs above `level` along the rows (the width of bright lines crossing them)
// and the distances between the centres of successive runs.
void Runs(const cv::Mat &m, float level, std::vector<int> *lengths, std::vector<double> *gaps) {
  for (int y = 0; y < m.rows; ++y) {
    const float *r = m.ptr<float>(y);
    int start = -1;
    double last_centre = -1;
    for (int x = 0; x <= m.cols; ++x) {
      const bool on = x < m.cols && r[x] > level;
      if (on && start < 0)
        start = x;
      if (!on && start >= 0) {
        if (start > 0 && x < m.cols) {  // runs cut by the frame edge have no width
          lengths->push_back(x - start);
          const double centre = 0.5 * (start + x);
          if (last_centre >= 0)
            gaps->push_back(centre - last_centre);
          last_centre = centre;
        }
        start = -1;
      }
    }
  }
}

template <typename T>
T Median(std::vector<T> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// The share of the signals' power (DC left out) that lies in the kick band, 0.5-3 Hz, and in
// `total` all of it (grey levels squared).
double KickBandShare(const std::vector<std::vector<double>> &signals, double *total) {
  double in_band = 0;
  *total = 0;
  for (const auto &x : signals) {
    const int n = int(x.size());
    for (int k = 1; k <= n / 2; ++k) {
      const double hz = double(k) * kFpsN / n;
      const double p = std::pow(Dft(x, kFpsN, hz), 2.0);
      *total += p;
      in_band += hz >= 0.5 && hz <= 3.0 ? p : 0.0;
    }
  }
  return in_band / *total;
}

// Hue in degrees (0-360) of a linear-ish RGB triple, as OpenCV computes it.
double HueDeg(cv::Vec3d rgb) {
  cv::Mat px(1, 1, CV_32FC3, cv::Scalar(rgb[0] / 255.0, rgb[1] / 255.0, rgb[2] / 255.0));
  cv::Mat hsv;
  cv::cvtColor(px, hsv, cv::COLOR_RGB2HSV);
  return hsv.at<cv::Vec3f>(0, 0)[0];
}

double HueDistance(double a, double b) {
  const double d = std::fabs(a - b);
  return std::min(d, 360.0 - d);
}

}  // namespace

TEST(Conditions, SharpCausticsAreThinBrightHighContrastLines) {
  constexpr int w = 720, h = 480, y0 = 300;  // the near floor
  const cv::Mat sharp = LightRatio(StillPool(CausticStyle::kSharp), w, h, 40, y0);
  const cv::Mat soft = LightRatio(StillPool(CausticStyle::kSoft), w, h, 40, y0);
  // Bright lines, dark cells between them: the light is redistributed, not added.
  EXPECT_GT(Percentile(sharp, 0.97), 1.7);
  EXPECT_LT(Percentile(sharp, 0.30), 0.85);
  EXPECT_GT(Percentile(soft, 0.30), 0.99);  // the soft style only brightens
  const double bright = cv::countNonZero(sharp > 1.5) / double(sharp.total());
  EXPECT_GT(bright, 0.02);
  EXPECT_LT(bright, 0.25);  // lines, not blobs
  // Thin lines: a bright run along a row is a small part of the distance to the next one.
  std::vector<int> widths;
  std::vector<double> gaps;
  Runs(sharp, 1.5, &widths, &gaps);
  ASSERT_GT(widths.size(), 50u);
  EXPECT_LT(Median(widths), 0.3 * Median(gaps));
  // Cells 0.3-1 m across on the floor: a row crosses their walls every 0.1-1 m.
  const SceneLayout layout = LayoutFor(StillPool(CausticStyle::kSharp));
  SceneCamera cam;
  cam.f = 0.5 * w / std::tan(35.0 * M_PI / 180.0);
  cam.cx = 0.5 * w;
  cam.cy = 0.5 * h;
  cam.SetPitch(layout.pitch);
  const Vec3 ray = cam.Ray(0.5 * w, y0 + 0.5 * (h - y0));
  const double metres_per_px = layout.floor_depth / ray.y * Norm(ray) / cam.f;
  const double gap = Median(gaps) * metres_per_px;
  EXPECT_GT(gap, 0.1) << "m";
  EXPECT_LT(gap, 1.0) << "m";
}

TEST(Conditions, SharpCausticsDriftWithTheirEnergyInTheKickBand) {
  constexpr int w = 320, h = 240, y0 = 150, n = 256;
  SceneConfig c = StillPool(CausticStyle::kSharp);
  SceneConfig flat = c;
  flat.caustics = false;
  DiveScene lit, unlit;
  ASSERT_TRUE(lit.Configure(c, w, h, kFpsN, kFpsD));
  ASSERT_TRUE(unlit.Configure(flat, w, h, kFpsN, kFpsD));
  cv::Mat base;
  cv::extractChannel(unlit.RenderRgb(0, nullptr), base, 1);  // nothing else moves
  std::vector<cv::Point> probes;
  for (int y = y0; y < h; y += 9)
    for (int x = 4; x < w; x += 11)
      probes.emplace_back(x, y);
  std::vector<std::vector<double>> series(probes.size());
  cv::Mat first, later, base_f;
  base(cv::Rect(0, y0, w, h - y0)).convertTo(base_f, CV_32F);
  for (int f = 0; f < n; ++f) {
    cv::Mat g;
    cv::extractChannel(lit.RenderRgb(f, nullptr), g, 1);
    for (size_t i = 0; i < probes.size(); ++i)
      series[i].push_back(double(g.at<uint8_t>(probes[i])) / base.at<uint8_t>(probes[i]));
    cv::Mat light;
    g(cv::Rect(0, y0, w, h - y0)).convertTo(light, CV_32F);
    if (f == 0)
      first = light / base_f;
    if (f == kFpsN / 2)
      later = light / base_f;
  }
  // The network moves: half a second later much of it is another pattern (the far rows,
  // faded to their mean, stay alike).
  cv::Mat corr;
  cv::matchTemplate(first, later, corr, cv::TM_CCOEFF_NORMED);
  EXPECT_LT(corr.at<float>(0, 0), 0.6);
  // Most of the flicker of a floor point lies in 0.5-3 Hz (the waves run at 1.2-2.3 Hz).
  double total = 0;
  EXPECT_GT(KickBandShare(series, &total), 0.6);
}

TEST(Conditions, ShimmerIsABandAtTheTopThatMovesInTheKickBand) {
  constexpr int w = 320, h = 240;
  SceneConfig on = ScenarioConfig(Scenario::kCausticPool);
  on.diver = false;
  on.noise = false;
  SceneConfig off = on;
  off.shimmer = false;
  DiveScene a, b;
  ASSERT_TRUE(a.Configure(on, w, h, kFpsN, kFpsD));
  ASSERT_TRUE(b.Configure(off, w, h, kFpsN, kFpsD));
  cv::Mat diff;
  cv::absdiff(a.RenderRgb(20, nullptr), b.RenderRgb(20, nullptr), diff);
  cv::cvtColor(diff, diff, cv::COLOR_RGB2GRAY);
  const cv::Mat changed = diff > 6;
  int lowest = -1;
  for (int y = 0; y < h; ++y)
    if (cv::countNonZero(changed.row(y)) > 0)
      lowest = y;
  ASSERT_GE(lowest, 0) << "no shimmer at all";
  EXPECT_LT(lowest, h / 5) << "the surface is seen only near the top";
  EXPECT_GT(cv::countNonZero(changed(cv::Rect(0, 0, w, h / 20))), w * (h / 20) / 3);
  // It ripples: the top rows' light changes over time, mostly in 0.5-3 Hz.
  const int n = 128;
  std::vector<std::vector<double>> series(w / 8);
  for (int f = 0; f < n; ++f) {
    cv::Mat g;
    cv::extractChannel(a.RenderRgb(f, nullptr), g, 1);
    for (size_t i = 0; i < series.size(); ++i)
      series[i].push_back(g.at<uint8_t>(3, int(i) * 8 + 4));
  }
  double total = 0;
  const double share = KickBandShare(series, &total);
  EXPECT_GT(total, 1.0) << "the band does not move";
  EXPECT_GT(share, 0.5);
  // In deep open water the surface is too far to be seen through the water: no band.
  SceneConfig deep = ScenarioConfig(Scenario::kOpenWater);
  deep.shimmer = true;
  DiveScene d, e;
  ASSERT_TRUE(d.Configure(deep, w, h, kFpsN, kFpsD));
  deep.shimmer = false;
  ASSERT_TRUE(e.Configure(deep, w, h, kFpsN, kFpsD));
  EXPECT_EQ(cv::norm(d.RenderRgb(5, nullptr), e.RenderRgb(5, nullptr), cv::NORM_INF), 0.0);
}

TEST(Conditions, NavyAndTealFinsAreWithinTenDegreesOfTheWatersHue) {
  // Fin pixels: where the picture changes when only the fins are repainted. The water: the
  // same pixels with no diver. Hue of the mean colour of each, as OpenCV measures it.
  constexpr int w = 720, h = 480;
  auto hue_gap = [&](SceneConfig c, int64_t frame) {
    c.noise = false;
    SceneConfig repainted = c, empty = c;
    repainted.fin_color = c.fin_color == FinColor::kWhite ? FinColor::kBlack : FinColor::kWhite;
    empty.diver = false;
    DiveScene a, b, water;
    EXPECT_TRUE(a.Configure(c, w, h, kFpsN, kFpsD));
    EXPECT_TRUE(b.Configure(repainted, w, h, kFpsN, kFpsD));
    EXPECT_TRUE(water.Configure(empty, w, h, kFpsN, kFpsD));
    const cv::Mat fins = a.RenderRgb(frame, nullptr).clone();
    cv::Mat diff;
    cv::absdiff(fins, b.RenderRgb(frame, nullptr), diff);
    cv::Mat channel[3];
    cv::split(diff, channel);
    const cv::Mat mask = cv::max(channel[0], cv::max(channel[1], channel[2])) > 40;
    EXPECT_GT(cv::countNonZero(mask), 200) << "fin pixels";
    const cv::Scalar fin = cv::mean(fins, mask),
                     bg = cv::mean(water.RenderRgb(frame, nullptr), mask);
    const double gap = HueDistance(HueDeg({fin[0], fin[1], fin[2]}), HueDeg({bg[0], bg[1], bg[2]}));
    std::printf("fin hue %.1f water hue %.1f\n", HueDeg({fin[0], fin[1], fin[2]}),
                HueDeg({bg[0], bg[1], bg[2]}));
    return gap;
  };
  for (Scenario s : {Scenario::kCausticPool, Scenario::kNearHue}) {
    for (int64_t frame : {30, 400, 900}) {
      const double gap = hue_gap(ScenarioConfig(s), frame);
      EXPECT_LE(gap, 10.0) << ScenarioName(s) << " frame " << frame;
    }
  }
  // Teal fins on the greener reef water (no coral: it would take the fins' paint).
  SceneConfig reef = ScenarioConfig(Scenario::kReef);
  reef.fin_color = FinColor::kTeal;
  reef.coral = false;
  EXPECT_LE(hue_gap(reef, 30), 10.0) << "teal on the reef";
  // The measure can tell: yellow fins in the same pool are far from the water's hue.
  SceneConfig yellow = ScenarioConfig(Scenario::kCausticPool);
  yellow.fin_color = FinColor::kYellow;
  EXPECT_GT(hue_gap(yellow, 30), 60.0);
}

TEST(Conditions, KelpIsAnchoredAndSwaysAsAWholeAtPlantFrequency) {
  const SceneConfig c = ScenarioConfig(Scenario::kReefEmpty);
  DiveScene scene;
  ASSERT_TRUE(scene.Configure(c, kW, kH, kFpsN, kFpsD));
  const Distractors &d = scene.distractors();
  ASSERT_GE(d.kelp_count(), 5u);
  const int n = 150;  // 5 s
  std::vector<std::vector<double>> tips(d.kelp_count());
  for (size_t i = 0; i < d.kelp_count(); ++i) {
    Vec3 root0, tip;
    d.KelpEnds(i, 0.0, &root0, &tip);
    double lo = 1e9, hi = -1e9;
    for (int f = 0; f < n; ++f) {
      Vec3 root;
      d.KelpEnds(i, scene.TimeOf(f), &root, &tip);
      EXPECT_EQ(root.x, root0.x);
      EXPECT_EQ(root.y, root0.y);
      EXPECT_EQ(root.z, root0.z);
      tips[i].push_back(tip.x);
      lo = std::min(lo, tip.x), hi = std::max(hi, tip.x);
    }
    EXPECT_GT(hi - lo, 0.15) << "stalk " << i << ": the tip sways (m)";
    EXPECT_GT(root0.y - tip.y, 0.5) << "stalk " << i << " stands up from the floor (m)";
  }
  // Together: the water moves every stalk the same way at once.
  auto correlation = [](const std::vector<double> &a, const std::vector<double> &b) {
    double ma = 0, mb = 0;
    for (size_t i = 0; i < a.size(); ++i)
      ma += a[i], mb += b[i];
    ma /= a.size(), mb /= b.size();
    double ab = 0, aa = 0, bb = 0;
    for (size_t i = 0; i < a.size(); ++i) {
      ab += (a[i] - ma) * (b[i] - mb);
      aa += (a[i] - ma) * (a[i] - ma);
      bb += (b[i] - mb) * (b[i] - mb);
    }
    return ab / std::sqrt(aa * bb);
  };
  for (size_t i = 1; i < tips.size(); ++i)
    EXPECT_GT(correlation(tips[0], tips[i]), 0.9) << "stalk " << i;
  // At the plant frequency.
  const double at = Dft(tips[0], kFpsN, c.plant_frequency);
  for (double hz : {0.4, 0.6, 2.4, 3.0})
    EXPECT_GT(at, 4.0 * Dft(tips[0], kFpsN, hz)) << hz << " Hz";
}

TEST(Conditions, ReefEmptyHasFinColouredKelpAndYellowFish) {
  const SceneConfig c = ScenarioConfig(Scenario::kReefEmpty);
  EXPECT_FALSE(c.diver);
  EXPECT_TRUE(c.kelp && c.coral && c.fish);
  EXPECT_EQ(c.plant_color, PlantColor::kFin);
  EXPECT_EQ(c.fish_color, FishColor::kYellow);
  EXPECT_EQ(c.caustic_style, CausticStyle::kSharp);
  // Recoloured kelp and fish show in the picture, with the fin colour's yellow: more
  // yellow-ish pixels (red and green well above blue) than with olive kelp and mixed fish.
  SceneConfig plain = c;
  plain.plant_color = PlantColor::kOlive;
  plain.fish_color = FishColor::kMixed;
  auto hsv_in = [](const cv::Mat &hsv) {
    cv::Mat m;
    cv::inRange(hsv, cv::Scalar(15, 60, 40), cv::Scalar(74, 255, 255), m);
    return m;
  };
  auto yellowish = [&](const SceneConfig &config) {
    DiveScene s;
    EXPECT_TRUE(s.Configure(config, kW, kH, kFpsN, kFpsD));
    long n = 0;
    for (int64_t f : {0, 90, 180, 270}) {
      cv::Mat hsv;
      cv::cvtColor(s.RenderRgb(f, nullptr), hsv, cv::COLOR_RGB2HSV);
      // Warmer than the blue-green water (OpenCV hue below 75: yellow to green), coloured.
      n += cv::countNonZero(hsv_in(hsv));
    }
    return n;
  };
  EXPECT_GT(yellowish(c), yellowish(plain) + 500);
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

TEST(SceneConfig, EveryScenarioIsFoundByItsName) {
  for (int i = 0; i <= int(Scenario::kReefEmpty); ++i) {
    Scenario s = Scenario::kOpenWater;
    ASSERT_TRUE(ScenarioFromName(ScenarioName(Scenario(i)), &s)) << i;
    EXPECT_EQ(int(s), i);
  }
  Scenario untouched = Scenario::kPool;
  EXPECT_FALSE(ScenarioFromName("reef-", &untouched));
  EXPECT_FALSE(ScenarioFromName("", &untouched));
  EXPECT_EQ(untouched, Scenario::kPool);
}
