#include "colour/gray_world.h"

#include <algorithm>
#include <cmath>

namespace divertrack {

void SampleMeanRgb(const ColorSource &src, int step, double mean[3]) {
  step = std::max(step, 1);
  const int cols = BlockColumns(src.width), rows = BlockRows(src.height);
  // A centred grid, so a thin border of the frame does not dominate.
  const int bx0 = (cols - 1) % step / 2, by0 = (rows - 1) % step / 2;
  uint64_t sum[3] = {0, 0, 0};
  uint64_t n = 0;
  for (int by = by0; by < rows; by += step) {
    const int y = 2 * by;
    if (src.layout == ColorLayout::kYuv420) {
      const uint8_t *yr = src.y + y * src.y_stride;
      const uint8_t *ur = src.u + by * src.u_stride, *vr = src.v + by * src.v_stride;
      for (int bx = bx0; bx < cols; bx += step) {
        sum[0] += yr[2 * bx];
        sum[1] += ur[bx * src.uv_step];
        sum[2] += vr[bx * src.uv_step];
        ++n;
      }
    } else {
      const uint8_t *row = src.rgb + y * src.rgb_stride;
      for (int bx = bx0; bx < cols; bx += step) {
        const uint8_t *p = row + 2 * bx * src.pixel_step;
        sum[0] += p[src.r_offset];
        sum[1] += p[src.g_offset];
        sum[2] += p[src.b_offset];
        ++n;
      }
    }
  }
  if (n == 0) {
    mean[0] = mean[1] = mean[2] = 128.0;
    return;
  }
  const double m[3] = {double(sum[0]) / n, double(sum[1]) / n, double(sum[2]) / n};
  if (src.layout == ColorLayout::kYuv420) {
    // YUV to RGB is affine, so the RGB mean is the conversion of the YUV mean (up to clipping).
    YuvToRgb(src.encoding, m[0], m[1], m[2], mean);
    for (int c = 0; c < 3; ++c)
      mean[c] = std::clamp(mean[c], 0.0, 255.0);
  } else {
    for (int c = 0; c < 3; ++c)
      mean[c] = m[c];
  }
}

ChannelGains GrayWorldGains(const double mean_rgb[3], double strength) {
  const double gray = (mean_rgb[0] + mean_rgb[1] + mean_rgb[2]) / 3.0;
  if (gray < 1.0)
    return {};  // a black frame says nothing about the illuminant
  strength = std::clamp(strength, 0.0, 1.0);
  auto gain = [gray, strength](double m) {
    const double full =
        std::clamp(gray / std::max(m, 1e-3), 1.0 / kMaxGrayWorldGain, kMaxGrayWorldGain);
    return std::pow(full, strength);
  };
  return {gain(mean_rgb[0]), gain(mean_rgb[1]), gain(mean_rgb[2])};
}

}  // namespace divertrack
