// A raw packed-RGB frame of flat water with noise and fin ellipses, for the colour tests that
// need the water's colour under control (a hue near the fins', a colour change mid-stream).
#pragma once

#include <opencv2/core.hpp>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "common/box.h"
#include "common/color_source.h"

namespace divertrack_test {

struct RawEllipse {
  double cx, cy, rx, ry;
  int r, g, b;
  divertrack::Box box() const { return {int(cx - rx), int(cy - ry), int(2 * rx), int(2 * ry)}; }
};

class RawPool {
 public:
  // water: R, G, B; every pixel gets Gaussian noise of sigma `noise` per channel.
  RawPool(int width, int height, const int water[3], const std::vector<RawEllipse> &fins,
          double noise = 3.0, uint32_t seed = 1)
      : width_(width), height_(height), rgb_(size_t(width) * height * 3) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> n(0.0, noise);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        int c[3] = {water[0], water[1], water[2]};
        for (const RawEllipse &e : fins) {
          const double dx = (x + 0.5 - e.cx) / e.rx, dy = (y + 0.5 - e.cy) / e.ry;
          if (dx * dx + dy * dy <= 1.0) {
            c[0] = e.r;
            c[1] = e.g;
            c[2] = e.b;
          }
        }
        uint8_t *p = &rgb_[(size_t(y) * width + x) * 3];
        for (int k = 0; k < 3; ++k)
          p[k] = uint8_t(std::clamp(c[k] + n(rng) + 0.5, 0.0, 255.0));
      }
  }

  divertrack::ColorSource source() const {
    divertrack::ColorSource s;
    s.layout = divertrack::ColorLayout::kPackedRgb;
    s.width = width_;
    s.height = height_;
    s.rgb = rgb_.data();
    s.rgb_stride = width_ * 3;
    s.pixel_step = 3;
    s.r_offset = 0;
    s.g_offset = 1;
    s.b_offset = 2;
    return s;
  }

 private:
  int width_, height_;
  std::vector<uint8_t> rgb_;
};

// Fraction of the mask's blocks whose top-left pixel is inside (or outside) the box.
inline void MaskCoverage(const cv::Mat &mask, const divertrack::Box &b, double *inside,
                         double *outside) {
  long in = 0, in_set = 0, out = 0, out_set = 0;
  for (int by = 0; by < mask.rows; ++by)
    for (int bx = 0; bx < mask.cols; ++bx) {
      const bool within = b.Contains(2 * bx, 2 * by);
      const bool set = mask.at<uint8_t>(by, bx) != 0;
      (within ? in : out)++;
      (within ? in_set : out_set) += set;
    }
  *inside = in ? double(in_set) / in : 0.0;
  *outside = out ? double(out_set) / out : 0.0;
}

}  // namespace divertrack_test
