// The HSV box: OpenCV-compatible conversion, wrap-around hues, validation, presets.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "colour/hsv_box.h"

using namespace divertrack;

TEST(HsvBox, ConversionMatchesOpenCv) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> d(0, 255);
  cv::Mat rgb(1, 4096, CV_8UC3), hsv;
  for (int i = 0; i < rgb.cols; ++i)
    rgb.at<cv::Vec3b>(0, i) = cv::Vec3b(d(rng), d(rng), d(rng));
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  int worst_hue = 0;
  for (int i = 0; i < rgb.cols; ++i) {
    const cv::Vec3b p = rgb.at<cv::Vec3b>(0, i), ref = hsv.at<cv::Vec3b>(0, i);
    const Hsv h = RgbToHsv(p[0], p[1], p[2]);
    int dh = std::abs(int(h.h) - ref[0]);
    dh = std::min(dh, kHueLimit - dh);
    worst_hue = std::max(worst_hue, dh);
    EXPECT_NEAR(h.s, ref[1], 1) << int(p[0]) << "," << int(p[1]) << "," << int(p[2]);
    EXPECT_EQ(h.v, ref[2]);
  }
  EXPECT_LE(worst_hue, 1);
}

// The conversion as first written, with libm's rounding: the inline rounding must give the
// same bytes for every input, halves included.
Hsv ReferenceHsv(double r, double g, double b) {
  const double v = std::max({r, g, b}), mn = std::min({r, g, b}), d = v - mn;
  Hsv out;
  out.v = uint8_t(std::clamp(std::lround(v), 0L, 255L));
  out.s = v > 0 ? uint8_t(std::clamp(std::lround(255.0 * d / v), 0L, 255L)) : 0;
  if (d <= 0)
    return out;
  double h = v == r ? 60.0 * (g - b) / d
                    : (v == g ? 120.0 + 60.0 * (b - r) / d : 240.0 + 60.0 * (r - g) / d);
  if (h < 0)
    h += 360.0;
  long hh = std::lround(h / 2.0);
  if (hh >= kHueLimit)
    hh -= kHueLimit;
  out.h = uint8_t(hh);
  return out;
}

TEST(HsvBox, ConversionRoundsAsLibmDoes) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> d(0.0, 255.0);
  std::uniform_int_distribution<int> half(0, 510);
  for (int i = 0; i < 200000; ++i) {
    // Real values (a table build's), and halves, where rounding ties.
    const bool ties = i % 2;
    const double r = ties ? half(rng) / 2.0 : d(rng), g = ties ? half(rng) / 2.0 : d(rng),
                 b = ties ? half(rng) / 2.0 : d(rng);
    const Hsv a = RgbToHsv(r, g, b), e = ReferenceHsv(r, g, b);
    ASSERT_EQ(a.h, e.h) << r << "," << g << "," << b;
    ASSERT_EQ(a.s, e.s) << r << "," << g << "," << b;
    ASSERT_EQ(a.v, e.v) << r << "," << g << "," << b;
  }
}

TEST(HsvBox, ContainsRgbIsContainsOfTheConversion) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> d(0.0, 255.0);
  const HsvBox boxes[] = {PresetBox(ColorPreset::kYellow), PresetBox(ColorPreset::kBlack),
                          HsvBox{170, 8, 40, 255, 30, 200}};
  for (const HsvBox &box : boxes)
    for (int i = 0; i < 100000; ++i) {
      const double r = d(rng), g = d(rng), b = d(rng);
      const Hsv whole = RgbToHsv(r, g, b);
      Hsv part;
      ASSERT_EQ(box.ContainsRgb(r, g, b, &part), box.Contains(whole));
      if (box.Contains(whole)) {
        EXPECT_EQ(part.h, whole.h);
        EXPECT_EQ(part.s, whole.s);
        EXPECT_EQ(part.v, whole.v);
      }
    }
}

TEST(HsvBox, HueWrapsAroundZero) {
  HsvBox red{170, 8, 0, 255, 0, 255};
  ASSERT_TRUE(red.wraps());
  EXPECT_TRUE(red.ContainsHue(175));
  EXPECT_TRUE(red.ContainsHue(179));
  EXPECT_TRUE(red.ContainsHue(0));
  EXPECT_TRUE(red.ContainsHue(8));
  EXPECT_FALSE(red.ContainsHue(9));
  EXPECT_FALSE(red.ContainsHue(90));
  EXPECT_FALSE(red.ContainsHue(169));
  HsvBox plain{20, 40, 0, 255, 0, 255};
  EXPECT_FALSE(plain.wraps());
  EXPECT_TRUE(plain.ContainsHue(30));
  EXPECT_FALSE(plain.ContainsHue(0));
  EXPECT_FALSE(plain.ContainsHue(175));
}

TEST(HsvBox, ContainsChecksEveryChannel) {
  HsvBox b{20, 40, 100, 200, 50, 150};
  EXPECT_TRUE(b.Contains({30, 150, 100}));
  EXPECT_FALSE(b.Contains({30, 99, 100}));
  EXPECT_FALSE(b.Contains({30, 201, 100}));
  EXPECT_FALSE(b.Contains({30, 150, 49}));
  EXPECT_FALSE(b.Contains({30, 150, 151}));
  EXPECT_FALSE(b.Contains({41, 150, 100}));
}

TEST(HsvBox, ValidationNamesTheProblem) {
  EXPECT_TRUE((HsvBox{170, 8, 0, 255, 0, 255}).valid());  // hue min > max is a wrap, not an error
  const HsvBox bad_s{20, 40, 200, 100, 0, 255};
  EXPECT_NE(bad_s.Problem().find("saturation-min"), std::string::npos);
  const HsvBox bad_v{20, 40, 0, 255, 90, 80};
  EXPECT_NE(bad_v.Problem().find("value-min"), std::string::npos);
  EXPECT_FALSE((HsvBox{20, 180, 0, 255, 0, 255}).valid());
  EXPECT_FALSE((HsvBox{20, 40, 0, 256, 0, 255}).valid());
}

TEST(HsvBox, PresetsAreValidAndDistinct) {
  const ColorPreset all[] = {ColorPreset::kYellow, ColorPreset::kOrange, ColorPreset::kRed,
                             ColorPreset::kBlue,   ColorPreset::kBlack,  ColorPreset::kWhite};
  for (ColorPreset p : all)
    EXPECT_TRUE(PresetBox(p).valid()) << int(p);
  for (ColorPreset a : all) {
    for (ColorPreset b : all) {
      if (a != b) {
        EXPECT_NE(PresetBox(a), PresetBox(b));
      }
    }
  }
  EXPECT_TRUE(PresetBox(ColorPreset::kRed).wraps());
  // The chromatic presets' hue ranges do not overlap one another.
  const ColorPreset chromatic[] = {ColorPreset::kYellow, ColorPreset::kOrange, ColorPreset::kRed,
                                   ColorPreset::kBlue};
  for (ColorPreset a : chromatic) {
    for (ColorPreset b : chromatic) {
      if (a == b)
        continue;
      for (int h = 0; h < kHueLimit; ++h) {
        EXPECT_FALSE(PresetBox(a).ContainsHue(h) && PresetBox(b).ContainsHue(h))
            << int(a) << " " << int(b) << " hue " << h;
      }
    }
  }
}
