// How water changes colour: daylight loses red first with depth (diffuse attenuation Kd), every
// path through the water loses contrast towards the veiling light (beam attenuation c, growing
// with turbidity), and the camera's partial white balance leaves a blue-green cast.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>

#include "scene/scene_config.h"

namespace divertrack {

class WaterOptics {
 public:
  void Configure(const SceneConfig &config);

  // Displayed 8-bit RGB (in a cv::Scalar, R first) of a surface of `albedo` seen through
  // `distance` metres of water, lit by `light` (1 = a top surface in daylight at this depth).
  cv::Scalar Shade(Albedo albedo, double distance, double light = 1.0) const;
  // The same, in linear units before gamma (for per-pixel loops that blend further).
  void ShadeLinear(Albedo albedo, double distance, double light, float out[3]) const;
  // Linear veiling light looking in a direction whose upward component is `up` (-1..1).
  void VeilLinear(double up, float out[3]) const;
  // Fraction of the surface's contrast left after `distance` metres (green channel).
  double Transmission(double distance) const;

  // Linear 0..1 to displayed 8-bit (gamma 1/2.2 through a table).
  uint8_t Encode(float linear) const {
    int i = int(linear * float(kLutSize - 1) + 0.5f);
    i = i < 0 ? 0 : (i >= kLutSize ? kLutSize - 1 : i);
    return lut_[i];
  }

 private:
  static constexpr int kLutSize = 4096;
  float beam_[3] = {};   // beam attenuation, 1/m
  float light_[3] = {};  // daylight at depth x white balance x exposure
  float veil_[3] = {};   // veiling light looking horizontally, after gain
  uint8_t lut_[kLutSize] = {};
};

}  // namespace divertrack
