// Follows the veiling light (colour/veiling_light.h) through a stream, from what the
// segmenter sampled and the water model learnt.
#pragma once

#include "colour/color_segmenter.h"
#include "colour/veiling_light.h"
#include "colour/water_model.h"

namespace divertrack {

class VeilingLightEstimate {
 public:
  // A change below this (codes, in every channel) keeps the published light: the segmenter
  // rebuilds its table when the light changes, and must not for noise.
  static constexpr double kPublishTolerance = 4.0;
  // The weight of the newest frame (about a second at 30 fps, like the water model).
  static constexpr double kSmoothing = 1.0 / 30.0;

  void Reset() { *this = VeilingLightEstimate(); }
  // One frame, after the water model learnt from it: the mean colour of the grid points in
  // the model's largest water-coloured cell (the open water, or whatever fills most of the
  // background), smoothed. Nothing changes while the model has no water yet.
  void Update(const ColorSegmenter &segmenter, const WaterModel &water);
  const VeilingLight &light() const { return light_; }

 private:
  bool have_ = false;
  double smooth_[3] = {0.0, 0.0, 0.0};
  VeilingLight light_;
};

}  // namespace divertrack
