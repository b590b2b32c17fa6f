// KickLocalizer: finds the oscillating pixels inside a coarse region.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "gait/kick_localizer.h"

namespace {

using divertrack::Box;
using divertrack::KickLocalizer;
using divertrack::LumaSource;

constexpr int kWidth = 320, kHeight = 240, kWindow = 30;
constexpr double kRate = 30.0;

struct Frames {
  std::vector<uint8_t> pixels = std::vector<uint8_t>(kWidth * kHeight);
  LumaSource source() {
    LumaSource s;
    s.data = pixels.data();
    s.width = kWidth;
    s.height = kHeight;
    s.stride = kWidth;
    return s;
  }
};

// Noise, a 20x20 patch flickering at `hz` centred on (px, py), and a brighter square (sx, sy)
// that only ramps up (a diver's body drifting over a tile).
void Paint(Frames *f, int frame, std::mt19937 *rng, double hz, int px, int py, int sx, int sy) {
  std::normal_distribution<double> noise(0.0, 2.0);
  const double t = frame / kRate;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      double v = 100.0 + noise(*rng);
      if (std::abs(x - px) < 10 && std::abs(y - py) < 10)
        v += 30.0 * std::sin(2.0 * M_PI * hz * t);
      if (std::abs(x - sx) < 20 && std::abs(y - sy) < 20)
        v += 2.0 * frame;
      f->pixels[y * kWidth + x] = static_cast<uint8_t>(std::clamp(v, 0.0, 255.0));
    }
}

TEST(KickLocalizer, FindsTheOscillationNotTheRamp) {
  KickLocalizer loc(kWidth, kHeight, 20, 20, kWindow, 1.0);
  Frames f;
  std::mt19937 rng(3);
  const int px = 170, py = 150;  // the kick, off the region's centre
  double x = -1, y = -1;
  for (int i = 0; i < kWindow; ++i) {
    Paint(&f, i, &rng, 1.5, px, py, 110, 90);
    loc.Push(f.source());
    if (i < kWindow - 1) {
      EXPECT_FALSE(loc.Locate({60, 40, 200, 160}, 1.5, kRate, &x, &y)) << "window not full";
    }
  }
  ASSERT_TRUE(loc.Locate({60, 40, 200, 160}, 1.5, kRate, &x, &y));
  EXPECT_NEAR(x, px, 12.0);
  EXPECT_NEAR(y, py, 12.0);
}

TEST(KickLocalizer, OnlyTilesInsideTheRegionCount) {
  KickLocalizer loc(kWidth, kHeight, 20, 20, kWindow, 1.0);
  Frames f;
  std::mt19937 rng(4);
  for (int i = 0; i < kWindow; ++i) {
    Paint(&f, i, &rng, 1.2, 290, 210, -100, -100);  // the kick lies outside the region
    loc.Push(f.source());
  }
  double x = -1, y = -1;
  ASSERT_TRUE(loc.Locate({0, 0, 160, 120}, 1.2, kRate, &x, &y));  // noise still oscillates a bit
  EXPECT_LT(x, 160.0);
  EXPECT_LT(y, 120.0);
}

// Caustic-like light: every 20x20 patch of the region flickers in the band with its own phase
// (and, for `compact`, one 20x20 patch alone oscillates on a still surround).
void PaintField(Frames *f, int frame, std::mt19937 *rng, const std::vector<double> &phases,
                bool compact) {
  std::normal_distribution<double> noise(0.0, 1.0);
  const double t = frame / kRate;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      double v = 100.0 + noise(*rng);
      const int patch = (y / 20) * (kWidth / 20) + x / 20;
      if (!compact)
        v += 20.0 * std::sin(2.0 * M_PI * 1.2 * t + phases[patch]);
      else if (x / 20 == 8 && y / 20 == 6)
        v += 20.0 * std::sin(2.0 * M_PI * 1.2 * t);
      f->pixels[y * kWidth + x] = static_cast<uint8_t>(std::clamp(v, 0.0, 255.0));
    }
}

double Concentration(bool compact) {
  KickLocalizer loc(kWidth, kHeight, 20, 20, kWindow, 1.0);
  Frames f;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * M_PI);
  std::vector<double> phases((kWidth / 20) * (kHeight / 20));
  for (double &p : phases)
    p = phase(rng);
  for (int i = 0; i < kWindow; ++i) {
    PaintField(&f, i, &rng, phases, compact);
    loc.Push(f.source());
  }
  double x, y, concentration = -1.0;
  EXPECT_TRUE(loc.Locate({0, 0, kWidth, kHeight}, 1.2, kRate, &x, &y, &concentration));
  return concentration;
}

TEST(KickLocalizer, AnIncoherentFlickerFieldIsNotConcentrated) {
  // 192 tiles of equal amplitude: their powers at 1.2 Hz differ only by how each phase meets
  // the window's weights, so the strongest is a small multiple of the median.
  const double field = Concentration(false);
  EXPECT_GT(field, 1.0);
  EXPECT_LT(field, 5.0);
}

TEST(KickLocalizer, ACompactOscillationIsConcentrated) {
  EXPECT_GT(Concentration(true), 1000.0);
}

TEST(KickLocalizer, ResetEmptiesTheWindow) {
  KickLocalizer loc(kWidth, kHeight, 20, 20, kWindow, 1.0);
  Frames f;
  std::mt19937 rng(5);
  for (int i = 0; i < kWindow; ++i) {
    Paint(&f, i, &rng, 1.5, 100, 100, -100, -100);
    loc.Push(f.source());
  }
  double x, y;
  ASSERT_TRUE(loc.Locate({0, 0, kWidth, kHeight}, 1.5, kRate, &x, &y));
  loc.Reset();
  EXPECT_FALSE(loc.Locate({0, 0, kWidth, kHeight}, 1.5, kRate, &x, &y));
}

TEST(KickLocalizer, WrongSizedFramesAndTinyFramesAreIgnored) {
  KickLocalizer loc(kWidth, kHeight, 20, 20, kWindow, 1.0);
  std::vector<uint8_t> small(16 * 16, 7);
  LumaSource s;
  s.data = small.data();
  s.width = s.height = 16;
  s.stride = 16;
  for (int i = 0; i < kWindow; ++i)
    loc.Push(s);  // ignored: not the configured size
  double x, y;
  EXPECT_FALSE(loc.Locate({0, 0, kWidth, kHeight}, 1.5, kRate, &x, &y));

  KickLocalizer tiny(3, 2, 40, 40, kWindow, 1.0);  // tiles larger than the frame: one tile
  std::vector<uint8_t> px(6, 0);
  LumaSource t;
  t.data = px.data();
  t.width = 3;
  t.height = 2;
  t.stride = 3;
  for (int i = 0; i < kWindow; ++i) {
    std::fill(px.begin(), px.end(), static_cast<uint8_t>(100 + 50 * std::sin(i * 0.3)));
    tiny.Push(t);
  }
  EXPECT_TRUE(tiny.Locate({0, 0, 3, 2}, 1.4, kRate, &x, &y));
  EXPECT_NEAR(x, 1.5, 1e-9);
  EXPECT_NEAR(y, 1.0, 1e-9);
}

}  // namespace
