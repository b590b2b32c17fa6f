// Gray-world white balance: per-channel gains that make the frame's mean colour neutral.
// Water absorbs red first, so every underwater clip has a blue-green cast; the gains undo it
// before colours are thresholded.
#pragma once

#include "common/color_source.h"

namespace divertrack {

enum class WhiteBalance { kNone, kGrayWorld };

struct ChannelGains {
  double r = 1.0, g = 1.0, b = 1.0;
  double operator[](int c) const { return c == 0 ? r : (c == 1 ? g : b); }
};

// Gains are kept within this factor of 1 either way: a frame that is almost all one colour
// (a fin filling the view, a black frame) must not be pushed to absurd gains.
constexpr double kMaxGrayWorldGain = 4.0;

// Mean R'G'B' of the frame from one pixel of every `step`-th block in each direction (a 1/64
// subsample for step 4 is plenty for a mean and costs ~1% of classifying the frame).
void SampleMeanRgb(const ColorSource &src, int step, double mean[3]);

// Gains mapping each channel's mean to the mean of the three (brightness kept), raised to
// `strength` (0 = no correction, 1 = full gray world). Full gray world assumes the scene
// averages to grey; an open-water frame is mostly the water's own veiling light, so full
// correction overshoots: measured on divertestsrc, yellow fins read hue 10-12 (orange) at
// strength 1 and 15-22 (yellow, painted 26) at 0.75.
ChannelGains GrayWorldGains(const double mean_rgb[3], double strength = 1.0);

// The default strength of colorblob's white balance.
constexpr double kDefaultGrayWorldStrength = 0.75;

}  // namespace divertrack
