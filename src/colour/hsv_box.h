// Colour thresholds as a box in OpenCV's 8-bit HSV (H 0-179, S and V 0-255), with presets.
#pragma once

#include <cstdint>
#include <string>

namespace divertrack {

struct Hsv {
  uint8_t h = 0, s = 0, v = 0;
};

// The same numbers as cv::cvtColor(COLOR_RGB2HSV) on 8-bit input (H in degrees / 2).
Hsv RgbToHsv(double r, double g, double b);

constexpr int kHueLimit = 180;  // hues are 0..179

// A hue interval plus saturation and value intervals, all inclusive. hue_min > hue_max wraps
// around 0 (reds: 170..8 holds 170-179 and 0-8).
struct HsvBox {
  int hue_min = 0, hue_max = 179;
  int sat_min = 0, sat_max = 255;
  int val_min = 0, val_max = 255;

  bool wraps() const { return hue_min > hue_max; }
  bool ContainsHue(int h) const {
    return wraps() ? (h >= hue_min || h <= hue_max) : (h >= hue_min && h <= hue_max);
  }
  bool Contains(const Hsv &c) const {
    return ContainsHue(c.h) && c.s >= sat_min && c.s <= sat_max && c.v >= val_min && c.v <= val_max;
  }
  // Contains(RgbToHsv(r, g, b)), but converting only as far as a channel inside the box needs
  // (the hue's division only for colours of the box's value and saturation): a colour table
  // tests 128 Ki colours. *hsv is the whole conversion when it returns true.
  bool ContainsRgb(double r, double g, double b, Hsv *hsv) const;
  // Empty when usable; otherwise why not (a min above its max, a value out of range).
  std::string Problem() const;
  bool valid() const { return Problem().empty(); }

  bool operator==(const HsvBox &o) const {
    return hue_min == o.hue_min && hue_max == o.hue_max && sat_min == o.sat_min &&
           sat_max == o.sat_max && val_min == o.val_min && val_max == o.val_max;
  }
  bool operator!=(const HsvBox &o) const { return !(*this == o); }
};

// Fin colours, in white-balanced (gray-world) HSV. See docs/elements/colorblob.md for the
// published starting ranges and why these differ.
enum class ColorPreset { kYellow, kOrange, kRed, kBlue, kBlack, kWhite, kCustom };

// The preset's box; kCustom has no box of its own and gives the yellow one.
HsvBox PresetBox(ColorPreset preset);

// How much water the preset's colour is recovered through (colour/veiling_light.h): the
// lowest transmission tested, 1 = the colour as seen. A black fin seen through water is
// darkened water whatever the transmission, so the veil explains it without widening the
// box; a coloured fin's hue trades off against the transmission, and the veil would widen
// its box towards the water's colour (beige sand reads orange, olive plants yellow).
double PresetMinTransmission(ColorPreset preset);

}  // namespace divertrack
