#include "colour/hsv_box.h"

#include <algorithm>
#include <cmath>

namespace divertrack {

namespace {

// std::lround for x >= 0, inline (GCC calls libm's, most of a table build's cost): the
// truncation is the floor, and x minus it is exact.
long RoundNonNegative(double x) {
  const long t = static_cast<long>(x);
  return t + (x - static_cast<double>(t) >= 0.5);
}

// RgbToHsv in steps, so that a box can reject a colour at the first channel outside it.
struct HsvSteps {
  double r, g, b, v, d;
  HsvSteps(double r_, double g_, double b_)
      : r(r_), g(g_), b(b_), v(std::max({r_, g_, b_})), d(v - std::min({r_, g_, b_})) {}
  // OpenCV's 8-bit formula: V = max, S = 255 (max - min) / max, H = 30 * sector offset / 60°.
  uint8_t Value() const { return v > 0 ? uint8_t(std::min(RoundNonNegative(v), 255L)) : 0; }
  uint8_t Saturation() const {
    return v > 0 ? uint8_t(std::min(RoundNonNegative(255.0 * d / v), 255L)) : 0;
  }
  uint8_t Hue() const {
    if (d <= 0)
      return 0;
    double h;
    if (v == r)
      h = 60.0 * (g - b) / d;
    else if (v == g)
      h = 120.0 + 60.0 * (b - r) / d;
    else
      h = 240.0 + 60.0 * (r - g) / d;
    if (h < 0)
      h += 360.0;
    long hh = RoundNonNegative(h / 2.0);
    if (hh >= kHueLimit)
      hh -= kHueLimit;
    return uint8_t(hh);
  }
};

}  // namespace

Hsv RgbToHsv(double r, double g, double b) {
  const HsvSteps steps(r, g, b);
  Hsv out;
  out.v = steps.Value();
  out.s = steps.Saturation();
  out.h = steps.Hue();
  return out;
}

bool HsvBox::ContainsRgb(double r, double g, double b, Hsv *hsv) const {
  const HsvSteps steps(r, g, b);
  hsv->v = steps.Value();
  if (hsv->v < val_min || hsv->v > val_max)
    return false;
  hsv->s = steps.Saturation();
  if (hsv->s < sat_min || hsv->s > sat_max)
    return false;
  hsv->h = steps.Hue();
  return ContainsHue(hsv->h);
}

std::string HsvBox::Problem() const {
  auto out = [](int v, int hi) { return v < 0 || v > hi; };
  if (out(hue_min, kHueLimit - 1) || out(hue_max, kHueLimit - 1))
    return "hue outside 0-179";
  if (out(sat_min, 255) || out(sat_max, 255) || out(val_min, 255) || out(val_max, 255))
    return "saturation or value outside 0-255";
  if (sat_min > sat_max)
    return "saturation-min " + std::to_string(sat_min) + " is above saturation-max " +
           std::to_string(sat_max);
  if (val_min > val_max)
    return "value-min " + std::to_string(val_min) + " is above value-max " +
           std::to_string(val_max);
  return {};
}

HsvBox PresetBox(ColorPreset preset) {
  // {hue_min, hue_max, sat_min, sat_max, val_min, val_max}; tuned on gray-world balanced
  // renders of fins in a blue-green cast (tests/common/water_scene.h).
  switch (preset) {
    case ColorPreset::kOrange:
      return {5, 13, 140, 255, 120, 255};
    case ColorPreset::kRed:
      return {168, 4, 140, 255, 90, 255};
    case ColorPreset::kBlue:
      return {110, 130, 90, 255, 90, 255};
    case ColorPreset::kBlack:
      return {0, 179, 0, 255, 0, 60};
    case ColorPreset::kWhite:
      return {0, 179, 0, 110, 200, 255};
    case ColorPreset::kYellow:
    case ColorPreset::kCustom:
    default:
      return {14, 34, 120, 255, 120, 255};
  }
}

double PresetMinTransmission(ColorPreset preset) {
  // Measured (docs/accuracy-notes.md). Black keeps its fins' colour through the veil: 0.5 is
  // a fin at ~5 m in clear water. Orange drifts to ochre with distance as the green-blue
  // veil adds to it; taking the veil out pulls the hue back (the red the water absorbed
  // stays lost, so the farthest fins stay ochre): the footage's surge_flicker recall
  // 47% -> 63% at 0.75 with no error; at 0.65 and below beige sand passes for orange (8-16%
  // error), at 0.8 the far fins are lost again (55%). Yellow, red and blue stay as seen:
  // through the veil olive kelp, lime sponges and fish read yellow (false outputs on both
  // renderers' empty reefs), pink coral reads red, and blue lies next to the water's hue.
  switch (preset) {
    case ColorPreset::kBlack:
      return 0.5;
    case ColorPreset::kOrange:
      return 0.75;
    default:
      return 1.0;
  }
}

}  // namespace divertrack
