// Synthetic underwater frames for the colour tests and benchmarks: a blue-green water
// gradient (red absorbed, darker with depth), fins as ellipses seen through the water (their
// colour attenuated per channel and mixed with backscatter), Gaussian noise. Header-only,
// no dependency on the library, so element tests and benchmarks can share it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace divertrack_test {

struct SceneEllipse {
  double cx, cy, rx, ry;  // pixels
  double r, g, b;         // the object's colour in air, 0-255
};

struct SceneBox {
  int x = 0, y = 0, w = 0, h = 0;  // w = 0: nothing drawn
};

struct WaterScene {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;     // R, G, B per pixel, width * 3 bytes per row
  std::vector<SceneBox> boxes;  // per ellipse, the pixels it covers (later ones on top)
  const uint8_t *pixel(int x, int y) const { return &rgb[(size_t(y) * width + x) * 3]; }
};

// Fin colours in air.
constexpr SceneEllipse kYellowFin{0, 0, 0, 0, 235, 205, 25};
constexpr SceneEllipse kBlueFin{0, 0, 0, 0, 25, 70, 200};
constexpr SceneEllipse kRedFin{0, 0, 0, 0, 205, 25, 40};
constexpr SceneEllipse kOrangeFin{0, 0, 0, 0, 240, 110, 20};

inline SceneEllipse Fin(const SceneEllipse &colour, double cx, double cy, double rx, double ry) {
  return {cx, cy, rx, ry, colour.r, colour.g, colour.b};
}

struct WaterParams {
  double top[3] = {45, 150, 155};               // water near the surface
  double bottom[3] = {15, 75, 105};             // deeper: darker and bluer
  double transmittance[3] = {0.55, 0.85, 0.9};  // of the object's own colour; red goes first
  double noise_sigma = 4.0;
  uint32_t seed = 1;
};

inline WaterScene RenderWaterScene(int width, int height, const std::vector<SceneEllipse> &fins,
                                   const WaterParams &p = WaterParams()) {
  WaterScene s;
  s.width = width;
  s.height = height;
  s.rgb.resize(size_t(width) * height * 3);
  s.boxes.resize(fins.size());
  std::mt19937 rng(p.seed);
  std::normal_distribution<double> noise(0.0, p.noise_sigma);
  std::vector<int> x0(fins.size(), width), x1(fins.size(), -1), y0(fins.size(), height),
      y1(fins.size(), -1);
  for (int y = 0; y < height; ++y) {
    const double t = height > 1 ? double(y) / (height - 1) : 0.0;
    double water[3];
    for (int c = 0; c < 3; ++c)
      water[c] = p.top[c] + t * (p.bottom[c] - p.top[c]);
    for (int x = 0; x < width; ++x) {
      double col[3] = {water[0], water[1], water[2]};
      for (size_t i = 0; i < fins.size(); ++i) {
        const SceneEllipse &e = fins[i];
        const double dx = (x + 0.5 - e.cx) / e.rx, dy = (y + 0.5 - e.cy) / e.ry;
        if (dx * dx + dy * dy > 1.0)
          continue;
        const double obj[3] = {e.r, e.g, e.b};
        for (int c = 0; c < 3; ++c)
          col[c] = obj[c] * p.transmittance[c] + water[c] * (1.0 - p.transmittance[c]);
        x0[i] = std::min(x0[i], x);
        x1[i] = std::max(x1[i], x);
        y0[i] = std::min(y0[i], y);
        y1[i] = std::max(y1[i], y);
      }
      uint8_t *px = &s.rgb[(size_t(y) * width + x) * 3];
      for (int c = 0; c < 3; ++c)
        px[c] = uint8_t(std::clamp(std::lround(col[c] + noise(rng)), 0L, 255L));
    }
  }
  for (size_t i = 0; i < fins.size(); ++i)
    if (x1[i] >= 0)
      s.boxes[i] = {x0[i], y0[i], x1[i] - x0[i] + 1, y1[i] - y0[i] + 1};
  return s;
}

// BT.601 limited range, what GStreamer assumes for SD YUV without colorimetry.
inline void Bt601(double r, double g, double b, double *y, double *u, double *v) {
  *y = 16.0 + (65.481 * r + 128.553 * g + 24.966 * b) / 255.0;
  *u = 128.0 + (-37.797 * r - 74.203 * g + 112.0 * b) / 255.0;
  *v = 128.0 + (112.0 * r - 93.786 * g - 18.214 * b) / 255.0;
}

inline uint8_t Clamp8(double v) {
  return uint8_t(std::clamp(std::lround(v), 0L, 255L));
}

// 4:2:0 planes: Y at y/y_stride; U and V at u and v, uv_step bytes apart (1: I420, 2: NV12
// with v = u + 1), uv_stride bytes per row. Chroma is the mean over each 2x2 block.
inline void WriteYuv420(const WaterScene &s, uint8_t *y_plane, long y_stride, uint8_t *u,
                        uint8_t *v, long uv_stride, int uv_step) {
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const uint8_t *p = s.pixel(x, y);
      double yy, uu, vv;
      Bt601(p[0], p[1], p[2], &yy, &uu, &vv);
      y_plane[y * y_stride + x] = Clamp8(yy);
    }
  for (int by = 0; by < (s.height + 1) / 2; ++by)
    for (int bx = 0; bx < (s.width + 1) / 2; ++bx) {
      double sum[3] = {0, 0, 0};
      int n = 0;
      for (int y = 2 * by; y < std::min(2 * by + 2, s.height); ++y)
        for (int x = 2 * bx; x < std::min(2 * bx + 2, s.width); ++x, ++n)
          for (int c = 0; c < 3; ++c)
            sum[c] += s.pixel(x, y)[c];
      double yy, uu, vv;
      Bt601(sum[0] / n, sum[1] / n, sum[2] / n, &yy, &uu, &vv);
      u[by * uv_stride + bx * uv_step] = Clamp8(uu);
      v[by * uv_stride + bx * uv_step] = Clamp8(vv);
    }
}

// Packed RGB: pixel_step bytes per pixel, R/G/B at the offsets, alpha (if >= 0) set opaque.
inline void WritePacked(const WaterScene &s, uint8_t *data, long stride, int pixel_step, int ro,
                        int go, int bo, int alpha_offset = -1) {
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const uint8_t *p = s.pixel(x, y);
      uint8_t *q = data + y * stride + x * pixel_step;
      q[ro] = p[0];
      q[go] = p[1];
      q[bo] = p[2];
      if (alpha_offset >= 0)
        q[alpha_offset] = 255;
    }
}

}  // namespace divertrack_test
