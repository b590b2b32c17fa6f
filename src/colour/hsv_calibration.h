// Learning an HSV box from samples of the target (a region the user points at).
#pragma once

#include <vector>

#include "colour/hsv_box.h"
#include "common/box.h"

namespace divertrack {

struct CalibrationParams {
  // Each range spans the percentile..(1 - percentile) quantiles of the samples, so a few
  // pixels of background or glare inside the region do not stretch the box.
  double percentile = 0.05;
  // Then each range is widened on both sides by this fraction of its width, and at least by
  // the floors below, so the box tolerates the noise and shading the region missed.
  double widen = 0.25;
  int hue_floor = 3;
  int sat_floor = 15;
  int val_floor = 15;
  // Below this median saturation the hue is noise: the box takes every hue.
  int achromatic_saturation = 30;
};

// Fewer samples than this cannot give meaningful percentiles.
constexpr int kMinCalibrationSamples = 16;

// The part of the region (x, y, w, h) inside a frame_width x frame_height frame; empty when
// none of it is. Any int region: x + w may overflow an int.
Box ClipRegion(int x, int y, int w, int h, int frame_width, int frame_height);

// Hue is circular: the quantiles are taken around the samples' circular mean, so a red patch
// straddling 0 gives a wrapping box (hue_min > hue_max) rather than 0-179.
// Returns false, leaving *box untouched, when there are too few samples.
bool LearnHsvBox(const std::vector<Hsv> &samples, const CalibrationParams &params, HsvBox *box);

}  // namespace divertrack
