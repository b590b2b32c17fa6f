#include "common/color_source.h"

#include <algorithm>
#include <cmath>

namespace divertrack {

bool ColorSource::valid() const {
  if (width <= 0 || height <= 0)
    return false;
  if (layout == ColorLayout::kYuv420) {
    const std::ptrdiff_t chroma_row = std::ptrdiff_t(BlockColumns(width) - 1) * uv_step + 1;
    return y && u && v && uv_step > 0 && (height == 1 || y_stride >= width) &&
           (BlockRows(height) == 1 || (u_stride >= chroma_row && v_stride >= chroma_row));
  }
  const std::ptrdiff_t row = std::ptrdiff_t(width - 1) * pixel_step + 3;
  return rgb && pixel_step >= 3 && (height == 1 || rgb_stride >= row);
}

void BlockMean(const ColorSource &src, int bx, int by, int out[3]) {
  const int x0 = 2 * bx, y0 = 2 * by;
  const int x1 = std::min(x0 + 1, src.width - 1), y1 = std::min(y0 + 1, src.height - 1);
  if (src.layout == ColorLayout::kYuv420) {
    const uint8_t *r0 = src.y + y0 * src.y_stride, *r1 = src.y + y1 * src.y_stride;
    out[0] = (r0[x0] + r0[x1] + r1[x0] + r1[x1] + 2) >> 2;
    const std::ptrdiff_t c = std::ptrdiff_t(bx) * src.uv_step;
    out[1] = src.u[by * src.u_stride + c];
    out[2] = src.v[by * src.v_stride + c];
    return;
  }
  const int offsets[3] = {src.r_offset, src.g_offset, src.b_offset};
  const uint8_t *r0 = src.rgb + y0 * src.rgb_stride, *r1 = src.rgb + y1 * src.rgb_stride;
  const int p0 = x0 * src.pixel_step, p1 = x1 * src.pixel_step;
  for (int c = 0; c < 3; ++c) {
    const int o = offsets[c];
    out[c] = (r0[p0 + o] + r0[p1 + o] + r1[p0 + o] + r1[p1 + o] + 2) >> 2;
  }
}

void YuvToRgb(const YuvEncoding &enc, double y, double cb, double cr, double rgb[3]) {
  const double kg = 1.0 - enc.kr - enc.kb;
  const double yn = enc.full_range ? y / 255.0 : (y - 16.0) / 219.0;
  const double pb = enc.full_range ? (cb - 128.0) / 255.0 : (cb - 128.0) / 224.0;
  const double pr = enc.full_range ? (cr - 128.0) / 255.0 : (cr - 128.0) / 224.0;
  const double r = yn + 2.0 * (1.0 - enc.kr) * pr;
  const double b = yn + 2.0 * (1.0 - enc.kb) * pb;
  const double g = (yn - enc.kr * r - enc.kb * b) / kg;
  rgb[0] = 255.0 * r;
  rgb[1] = 255.0 * g;
  rgb[2] = 255.0 * b;
}

void BlockRgb(const ColorSource &src, int bx, int by, double rgb[3]) {
  int m[3];
  BlockMean(src, bx, by, m);
  if (src.layout == ColorLayout::kYuv420) {
    YuvToRgb(src.encoding, m[0], m[1], m[2], rgb);
    for (int c = 0; c < 3; ++c)
      rgb[c] = std::clamp(rgb[c], 0.0, 255.0);
  } else {
    for (int c = 0; c < 3; ++c)
      rgb[c] = m[c];
  }
}

}  // namespace divertrack
