// Per-frame image effects of the water and the camera: moving caustics and lighting flicker
// (one low-resolution light map, upsampled), sensor noise (pre-generated tiles sampled at a
// per-frame offset, so it costs two saturating adds) and codec-like 8x8 blocking.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>

#include "scene/scene_config.h"
#include "scene/scene_random.h"

namespace divertrack {

class WaterEffects {
 public:
  void Configure(const SceneConfig &config, int width, int height);
  // Multiplies `rgb` by the light of time t: flicker everywhere, caustics where `surface`
  // (CV_8UC1, same size) says a lit surface is. (dx, dy) shift the pattern with the view.
  void ApplyLight(double t, double dx, double dy, const cv::Mat &surface, cv::Mat &rgb);
  void ApplyNoise(int64_t frame, cv::Mat &rgb) const;
  void ApplyBlocking(int64_t frame, cv::Mat &rgb);
  bool has_light() const { return caustic_gain_ > 0.0 || flicker_gain_ > 0.0; }

 private:
  static constexpr int kLowScale = 8;      // light map resolution divisor
  static constexpr int kNoiseMargin = 61;  // noise tile is this much larger than the frame
  SceneConfig config_;
  double caustic_gain_ = 0.0, flicker_gain_ = 0.0;
  struct Wave {
    double kx, ky, w, phase;
  };
  Wave caustic_waves_[6] = {};
  Wave flicker_waves_[2] = {};
  SmoothSignal flicker_global_;
  cv::Mat caustic_low_, flicker_low_, caustic_full_, flicker_full_;
  cv::Mat noise_pos_, noise_neg_;
  cv::Mat block_means_, block_full_;
};

}  // namespace divertrack
