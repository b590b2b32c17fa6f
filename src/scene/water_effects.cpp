#include "scene/water_effects.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace divertrack {

void WaterEffects::Configure(const SceneConfig &c, int width, int height) {
  config_ = c;
  SceneRng rng(c.seed, 606);
  // Caustics fade with depth (the surface's focusing is blurred out) and with turbidity.
  caustic_gain_ = c.caustics ? 1.1 * std::exp(-c.depth / 5.0) * (1.0 - 0.6 * c.turbidity) : 0.0;
  flicker_gain_ = c.flicker ? 0.05 + 0.10 * std::exp(-c.depth / 6.0) : 0.0;
  // Caustic network: ridges where a sum of travelling waves crosses zero. Wavelengths of a
  // tenth to a fifth of the frame width, drifting at 0.3-1.2 cycles per second.
  for (Wave &w : caustic_waves_) {
    const double ang = rng.Uniform(0, 2 * M_PI);
    const double k = 2 * M_PI / (width * rng.Uniform(0.10, 0.22));
    w = {k * std::cos(ang), k * std::sin(ang), 2 * M_PI * rng.Uniform(0.3, 1.2),
         rng.Uniform(0, 2 * M_PI)};
  }
  // Flicker: broad light bands sweeping across, and a global wobble, 0.5-3 Hz.
  for (Wave &w : flicker_waves_) {
    const double ang = rng.Uniform(0, 2 * M_PI);
    const double k = 2 * M_PI / (width * rng.Uniform(0.6, 1.5));
    w = {k * std::cos(ang), k * std::sin(ang), 2 * M_PI * rng.Uniform(0.5, 2.5),
         rng.Uniform(0, 2 * M_PI)};
  }
  flicker_global_ = SmoothSignal(rng, 0.5, 3.0, 4);

  const int lw = width / kLowScale + 2, lh = height / kLowScale + 2;
  caustic_low_.create(lh, lw, CV_8UC1);
  flicker_low_.create(lh, lw, CV_8UC1);

  if (c.noise) {
    // Sensor noise: sigma ~2.5 levels per channel, plus a little shared (luma) part.
    noise_pos_.create(height + kNoiseMargin, width + kNoiseMargin, CV_8UC3);
    noise_neg_.create(height + kNoiseMargin, width + kNoiseMargin, CV_8UC3);
    SceneRng nr(c.seed, 707);
    for (int y = 0; y < noise_pos_.rows; ++y) {
      uint8_t *p = noise_pos_.ptr<uint8_t>(y), *n = noise_neg_.ptr<uint8_t>(y);
      for (int x = 0; x < noise_pos_.cols; ++x) {
        const double shared = 1.8 * nr.Normal();
        for (int ch = 0; ch < 3; ++ch) {
          const int v = int(std::lround(shared + 1.6 * nr.Normal()));
          p[3 * x + ch] = uint8_t(std::max(0, v));
          n[3 * x + ch] = uint8_t(std::max(0, -v));
        }
      }
    }
  } else {
    noise_pos_.release();
    noise_neg_.release();
  }
}

void WaterEffects::ApplyLight(double t, double dx, double dy, const cv::Mat &surface,
                              cv::Mat &rgb) {
  if (!has_light())
    return;
  // Light maps at 1/8 resolution: caustic 0..255 and flicker as gain*128.
  for (int y = 0; y < caustic_low_.rows; ++y) {
    uint8_t *crow = caustic_low_.ptr<uint8_t>(y), *frow = flicker_low_.ptr<uint8_t>(y);
    const double py = (y - 0.5) * kLowScale + 0.5 * kLowScale - dy;
    for (int x = 0; x < caustic_low_.cols; ++x) {
      const double px = (x - 0.5) * kLowScale + 0.5 * kLowScale - dx;
      double c = 0.0;
      if (caustic_gain_ > 0.0) {
        double s1 = 0.0, s2 = 0.0;
        for (int i = 0; i < 3; ++i) {
          const Wave &w = caustic_waves_[i];
          s1 += std::sin(w.kx * px + w.ky * py + w.w * t + w.phase);
        }
        for (int i = 3; i < 6; ++i) {
          const Wave &w = caustic_waves_[i];
          s2 += std::sin(w.kx * px + w.ky * py + w.w * t + w.phase);
        }
        const double r1 = std::max(0.0, 1.0 - std::fabs(s1) * 0.9);
        const double r2 = std::max(0.0, 1.0 - std::fabs(s2) * 0.9);
        c = std::pow(r1, 4.0) + std::pow(r2, 4.0);  // 0..2
      }
      crow[x] = uint8_t(std::min(255.0, 127.5 * c));
      double f = 1.0;
      if (flicker_gain_ > 0.0) {
        double band = 0.0;
        for (const Wave &w : flicker_waves_)
          band += std::sin(w.kx * px + w.ky * py + w.w * t + w.phase);
        f = 1.0 + flicker_gain_ * (0.6 * flicker_global_(t) + 0.4 * band * 0.5);
      }
      frow[x] = uint8_t(std::clamp(f * 128.0, 0.0, 255.0));
    }
  }
  // The low-res grid has a half-cell border; crop it while upsampling.
  const cv::Size full(rgb.cols, rgb.rows);
  const cv::Rect inner(1, 1, caustic_low_.cols - 2, caustic_low_.rows - 2);
  cv::resize(caustic_low_(inner), caustic_full_, full, 0, 0, cv::INTER_LINEAR);
  cv::resize(flicker_low_(inner), flicker_full_, full, 0, 0, cv::INTER_LINEAR);
  // gain(Q8) = flicker * (1 + caustic_gain * caustic * surface)
  const int cg = int(std::lround(caustic_gain_ * 256.0));
  for (int y = 0; y < rgb.rows; ++y) {
    uint8_t *p = rgb.ptr<uint8_t>(y);
    const uint8_t *cs = caustic_full_.ptr<uint8_t>(y), *fl = flicker_full_.ptr<uint8_t>(y);
    const uint8_t *sf = surface.ptr<uint8_t>(y);
    for (int x = 0; x < rgb.cols; ++x) {
      const int caus = (int(cs[x]) * int(sf[x]) * cg) >> 16;  // 0..~280: Q8 extra light
      const int gain = (int(fl[x]) * (256 + caus)) >> 7;      // Q8
      for (int ch = 0; ch < 3; ++ch) {
        const int v = (int(p[3 * x + ch]) * gain + 128) >> 8;
        p[3 * x + ch] = uint8_t(v > 255 ? 255 : v);
      }
    }
  }
}

void WaterEffects::ApplyNoise(int64_t frame, cv::Mat &rgb) const {
  if (noise_pos_.empty())
    return;
  SceneRng r(HashKeys(config_.seed, 808, uint64_t(frame)));
  const int ox = int(r.Next() % kNoiseMargin), oy = int(r.Next() % kNoiseMargin);
  const cv::Rect roi(ox, oy, rgb.cols, rgb.rows);
  cv::add(rgb, noise_pos_(roi), rgb);
  cv::subtract(rgb, noise_neg_(roi), rgb);
}

void WaterEffects::ApplyBlocking(int64_t frame, cv::Mat &rgb) {
  if (!config_.blocking)
    return;
  // A starved encoder keeps mostly each 8x8 block's DC: blend the frame towards its block
  // means, harder on some frames (a periodic "GOP" of 12 frames, worst before the keyframe).
  const int bw = (rgb.cols + 7) / 8, bh = (rgb.rows + 7) / 8;
  cv::resize(rgb, block_means_, cv::Size(bw, bh), 0, 0, cv::INTER_AREA);
  cv::resize(block_means_, block_full_, cv::Size(bw * 8, bh * 8), 0, 0, cv::INTER_NEAREST);
  const double strength = 0.35 + 0.3 * double(frame % 12) / 11.0;
  cv::addWeighted(rgb, 1.0 - strength, block_full_(cv::Rect(0, 0, rgb.cols, rgb.rows)), strength,
                  0.0, rgb);
}

}  // namespace divertrack
