// Per-frame image effects of the water and the camera: moving caustics and lighting flicker
// (low-resolution light maps, upsampled), the glinting underside of the surface, sensor noise
// (pre-generated tiles sampled at a per-frame offset, so it costs two saturating adds) and
// codec-like 8x8 blocking.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>

#include "scene/scene_config.h"
#include "scene/scene_geometry.h"
#include "scene/scene_random.h"
#include "scene/seafloor.h"
#include "scene/surface_waves.h"
#include "scene/water_optics.h"

namespace divertrack {

class WaterEffects {
 public:
  void Configure(const SceneConfig &config, const SceneLayout &layout, int width, int height);
  // Where the view meets the underside of the surface (`shimmer`), paints it over the
  // background in `rgb` and clears `surface` there (no caustics on it). Call before the
  // solids are drawn: they hide it.
  void ApplyShimmer(double t, const SceneCamera &cam, const WaterOptics &optics, cv::Mat &rgb,
                    cv::Mat &surface) const;
  // Multiplies `rgb` by the light of time t: flicker everywhere, caustics where `surface`
  // (CV_8UC1, same size) says a lit surface is. (dx, dy) shift the soft pattern with the
  // view; the sharp one lies on the floor as `cam` (the frame's camera) sees it.
  void ApplyLight(double t, double dx, double dy, const SceneCamera &cam, const cv::Mat &surface,
                  cv::Mat &rgb);
  void ApplyNoise(int64_t frame, cv::Mat &rgb) const;
  void ApplyBlocking(int64_t frame, cv::Mat &rgb);
  // How much of the caustic pattern a solid above the floor (the diver) gets: the sharp
  // network is focused at the floor; nearer the surface it is less so.
  double solid_caustics() const { return sharp_low_.empty() ? 1.0 : 0.4; }
  bool has_light() const { return caustic_gain_ > 0.0 || flicker_gain_ > 0.0; }

 private:
  void SoftCaustics(double t, double dx, double dy);
  void SharpCaustics(double t, const SceneCamera &cam);

  static constexpr int kLowScale = 8;      // light map resolution divisor
  static constexpr int kSharpScale = 2;    // the sharp caustics' map: thin lines need it
  static constexpr int kNoiseMargin = 61;  // noise tile is this much larger than the frame
  SceneConfig config_;
  double caustic_gain_ = 0.0, flicker_gain_ = 0.0;
  struct Wave {
    double kx, ky, w, phase;
  };
  Wave caustic_waves_[6] = {};
  Wave flicker_waves_[2] = {};
  SmoothSignal flicker_global_;
  SurfaceWaves waves_;
  SceneLayout layout_;
  double focus_ = 1.0;         // m: the floor's depth times 1 - 1/n
  double sun_blur_ = 0.2;      // bound of the focusing at folds (the sun is not a point)
  double caustic_norm_ = 1.0;  // makes the mean light on the floor that of a flat surface
  float decode_[256] = {};     // displayed 8-bit to linear (WaterOptics::Encode's inverse)
  cv::Mat sharp_low_;
  cv::Mat caustic_low_, flicker_low_, caustic_full_, flicker_full_;
  cv::Mat noise_pos_, noise_neg_;
  cv::Mat block_means_, block_full_;
};

}  // namespace divertrack
