#include "scene/water_effects.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace divertrack {

namespace {
constexpr double kRefraction = 1.0 - 1.0 / 1.333;  // focusing path per metre of water
constexpr double kSunDisc = 0.0093;                // rad, the sun's angular diameter
// Where a map cell spans more than this (m) of floor or surface, the thin lines alias: the
// pattern fades to its mean there.
constexpr double kResolvedCell = 0.04;
// The mean of the glint term below over normally distributed slopes.
constexpr double kMeanGlint = 0.06;
// Light in the sharp map: 32 per unit of a flat surface's light (up to ~8 at the lines).
constexpr int kSharpUnit = 32;
}  // namespace

void WaterEffects::Configure(const SceneConfig &c, const SceneLayout &layout, int width,
                             int height) {
  config_ = c;
  layout_ = layout;
  SceneRng rng(c.seed, 606);
  const bool sharp = c.caustic_style == CausticStyle::kSharp;
  // Caustics fade with depth (the surface's focusing is blurred out) and with turbidity.
  caustic_gain_ = c.caustics ? 1.1 * std::exp(-c.depth / 5.0) * (1.0 - 0.6 * c.turbidity) : 0.0;
  if (sharp && c.caustics) {
    // The sharp network is the light itself (dark between the lines), so its gain is at most
    // one; it fades more slowly with depth, its lines widen instead (the sun's disc).
    caustic_gain_ = std::min(1.0, std::exp(-c.depth / 10.0) * (1.0 - 0.6 * c.turbidity));
  }
  waves_.Configure(c.seed);
  for (int i = 0; i < 256; ++i)
    decode_[i] = float(std::pow(i / 255.0, 2.2));
  focus_ = (std::max(0.0, c.depth) + layout.floor_depth) * kRefraction;
  // The sun's disc blurs a line by focus x disc: relative to the shortest wave, that bounds
  // 1/|det J| at the folds.
  sun_blur_ = 0.1 + focus_ * kSunDisc * 2 * M_PI / SurfaceWaves::kMinWavelength;
  if (sharp && c.caustics) {
    // Energy is conserved: the mean light on the floor is that of a flat surface.
    double sum = 0.0;
    int n = 0;
    SurfaceWaves::Line line;
    for (double t : {0.0, 0.37, 0.81}) {
      for (int j = 0; j < 48; ++j) {
        waves_.StartLine(t, 0.0, 0.061, 0.053 * j, &line);
        for (int i = 0; i < 48; ++i, line.Advance(), ++n)
          sum += waves_.FocusedLight(line, focus_, sun_blur_);
      }
    }
    caustic_norm_ = n / std::max(sum, 1e-9);
  }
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
  if (sharp)
    sharp_low_.create(height / kSharpScale + 2, width / kSharpScale + 2, CV_8UC1);
  else
    sharp_low_.release();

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

void WaterEffects::SharpCaustics(double t, const SceneCamera &cam) {
  // A pinhole camera without roll sees a line of constant z on the floor in each image row,
  // so the floor point moves linearly along the row and the waves' phasors just rotate.
  SurfaceWaves::Line line;
  for (int y = 0; y < sharp_low_.rows; ++y) {
    uint8_t *row = sharp_low_.ptr<uint8_t>(y);
    const double v = (y - 0.5) * kSharpScale;
    const double cy = (v - cam.cy) / cam.f;
    // Rows at or above the horizon (the diver seen against open water) take the floor at a
    // grazing 3 degrees: far and fine, so they fade to the mean.
    const double down = std::max(0.05, cy * cam.cos_pitch + cam.sin_pitch);
    const double range = layout_.floor_depth / down;
    const double z = range * (cam.cos_pitch - cy * cam.sin_pitch);
    const double dx = range * kSharpScale / cam.f;
    const double resolved = 1.0 / (1.0 + (dx / kResolvedCell) * (dx / kResolvedCell));
    waves_.StartLine(t, range * (-0.5 * kSharpScale - cam.cx) / cam.f, dx, z, &line);
    for (int x = 0; x < sharp_low_.cols; ++x, line.Advance()) {
      const double light = caustic_norm_ * waves_.FocusedLight(line, focus_, sun_blur_);
      const double seen = 1.0 + resolved * (light - 1.0);
      row[x] = uint8_t(std::min(255.0, kSharpUnit * seen + 0.5));
    }
  }
  // Point samples of lines a pixel wide break into dots: a pixel's worth of blur joins them.
  cv::GaussianBlur(sharp_low_, sharp_low_, cv::Size(3, 3), 0.6);
}

void WaterEffects::ApplyShimmer(double t, const SceneCamera &cam, const WaterOptics &optics,
                                cv::Mat &rgb, cv::Mat &surface) const {
  if (!config_.shimmer || config_.depth <= 0.0)
    return;
  // Looking up at a grazing angle, the underside of the surface is a mirror (total internal
  // reflection) of the lit water and floor below, as bright as the water looking up, with glints
  // where a ripple tilts a facet towards the camera (light from Snell's window and the lit floor).
  // Seen through `range` metres of water; hidden by the pool's far wall where the wall is nearer.
  float mirror[3], glint[3];
  optics.VeilLinear(1.0, mirror);
  optics.ShadeLinear(Albedo{1.0f, 1.0f, 1.0f}, 0.0, 1.4, glint);
  SurfaceWaves::Line line;
  for (int v = 0; v < rgb.rows; ++v) {
    const double cy = (v + 0.5 - cam.cy) / cam.f;
    const double up = -(cy * cam.cos_pitch + cam.sin_pitch);  // ray's rise per unit length
    if (up <= 1e-3)
      break;  // this row and those below look level or down
    const double forward = cam.cos_pitch - cy * cam.sin_pitch;
    const double reach = config_.depth / up;  // along the unnormalised ray
    if (layout_.wall_z > 0.0 && layout_.wall_z / forward < reach)
      continue;  // the wall is in front
    const double dx = reach / cam.f;
    const double z = reach * forward;
    // Where a row spans more than a ripple, the glints blur into their mean.
    const double dz =
        config_.depth * std::fabs(forward * cam.cos_pitch - cam.sin_pitch * up) / (up * up * cam.f);
    const double resolved = 1.0 / (1.0 + (dz / kResolvedCell) * (dz / kResolvedCell));
    waves_.StartLine(t, reach * (0.5 - cam.cx) / cam.f, dx, z, &line);
    uint8_t *p = rgb.ptr<uint8_t>(v);
    uint8_t *sf = surface.ptr<uint8_t>(v);
    for (int u = 0; u < rgb.cols; ++u, line.Advance()) {
      const double cx = (u + 0.5 - cam.cx) / cam.f;
      const double range = reach * std::sqrt(cx * cx + up * up + forward * forward);
      const float seen = float(optics.Transmission(range));
      if (seen < 0.01f)
        continue;
      double sx, sz;
      waves_.Slope(line, &sx, &sz);
      // The facet's tilt towards the camera, in RMS slopes: the steepest ~15% glint.
      const double tilt = -(sz + sx * cx) / SurfaceWaves::kSlopeRms;
      const double g = std::clamp((tilt - 1.0) / 1.2, 0.0, 1.0);
      const float lit = float(resolved * g * g * (3.0 - 2.0 * g) + (1.0 - resolved) * kMeanGlint);
      for (int ch = 0; ch < 3; ++ch) {
        const float under = decode_[p[3 * u + ch]];
        const float top = mirror[ch] + glint[ch] * lit;
        p[3 * u + ch] = optics.Encode(under + (top - under) * seen);
      }
      sf[u] = uint8_t(float(sf[u]) * (1.0f - seen));
    }
  }
}

void WaterEffects::ApplyLight(double t, double dx, double dy, const SceneCamera &cam,
                              const cv::Mat &surface, cv::Mat &rgb) {
  if (!has_light())
    return;
  const bool sharp = !sharp_low_.empty() && caustic_gain_ > 0.0;
  // Light maps at 1/8 resolution: caustic 0..255 and flicker as gain*128.
  for (int y = 0; y < caustic_low_.rows; ++y) {
    uint8_t *crow = caustic_low_.ptr<uint8_t>(y), *frow = flicker_low_.ptr<uint8_t>(y);
    const double py = (y - 0.5) * kLowScale + 0.5 * kLowScale - dy;
    for (int x = 0; x < caustic_low_.cols; ++x) {
      const double px = (x - 0.5) * kLowScale + 0.5 * kLowScale - dx;
      double c = 0.0;
      if (caustic_gain_ > 0.0 && !sharp) {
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
  // The low-res grids have a half-cell border; crop it while upsampling.
  const cv::Size full(rgb.cols, rgb.rows);
  const cv::Mat &caustic_low = sharp ? sharp_low_ : caustic_low_;
  if (sharp)
    SharpCaustics(t, cam);
  const cv::Rect inner(1, 1, caustic_low.cols - 2, caustic_low.rows - 2);
  const cv::Rect flicker_inner(1, 1, flicker_low_.cols - 2, flicker_low_.rows - 2);
  cv::resize(caustic_low(inner), caustic_full_, full, 0, 0, cv::INTER_LINEAR);
  cv::resize(flicker_low_(flicker_inner), flicker_full_, full, 0, 0, cv::INTER_LINEAR);
  // gain(Q8) = flicker * (1 + caustic_gain * caustic * surface). The soft map is extra light
  // 0..2 in 1/127.5; the sharp one is the light (1 for a flat surface) in 1/kSharpUnit, so it
  // darkens between its lines.
  const int cg = int(std::lround(caustic_gain_ * 256.0));
  const int offset = sharp ? kSharpUnit : 0;
  const int shift = sharp ? 13 : 16;  // 32 * 255 ~ 2^13
  for (int y = 0; y < rgb.rows; ++y) {
    uint8_t *p = rgb.ptr<uint8_t>(y);
    const uint8_t *cs = caustic_full_.ptr<uint8_t>(y), *fl = flicker_full_.ptr<uint8_t>(y);
    const uint8_t *sf = surface.ptr<uint8_t>(y);
    for (int x = 0; x < rgb.cols; ++x) {
      const int caus = ((int(cs[x]) - offset) * int(sf[x]) * cg) >> shift;  // Q8 extra light
      const int gain = (int(fl[x]) * (256 + caus)) >> 7;                    // Q8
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
