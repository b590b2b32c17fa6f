// A WaterScene converted to I420, NV12 or BGRx buffers with padded strides, viewed as a
// divertrack::ColorSource (for core tests and benchmarks).
#pragma once

#include <cstdint>
#include <vector>

#include "common/color_source.h"
#include "water_scene.h"

namespace divertrack_test {

enum class SceneFormat { kI420, kNV12, kBGRx };

inline const char *SceneFormatName(SceneFormat f) {
  return f == SceneFormat::kI420 ? "I420" : (f == SceneFormat::kNV12 ? "NV12" : "BGRx");
}

class SceneFrame {
 public:
  // pad: extra bytes at the end of every row, so code that assumes stride == width fails.
  SceneFrame(const WaterScene &s, SceneFormat format, int pad = 24) {
    const int w = s.width, h = s.height, cw = (w + 1) / 2, ch = (h + 1) / 2;
    src_.width = w;
    src_.height = h;
    if (format == SceneFormat::kBGRx) {
      const long stride = long(w) * 4 + pad;
      data_.assign(size_t(stride) * h, 0xAB);
      WritePacked(s, data_.data(), stride, 4, 2, 1, 0);
      src_.layout = divertrack::ColorLayout::kPackedRgb;
      src_.rgb = data_.data();
      src_.rgb_stride = stride;
      src_.pixel_step = 4;
      src_.r_offset = 2;
      src_.g_offset = 1;
      src_.b_offset = 0;
      return;
    }
    const long y_stride = w + pad;
    const int step = format == SceneFormat::kI420 ? 1 : 2;
    const long uv_stride = long(cw) * step + pad;
    const size_t y_size = size_t(y_stride) * h, uv_size = size_t(uv_stride) * ch;
    data_.assign(y_size + 2 * uv_size, 0xAB);
    uint8_t *y = data_.data(), *u = y + y_size;
    uint8_t *v = format == SceneFormat::kI420 ? u + uv_size : u + 1;
    WriteYuv420(s, y, y_stride, u, v, uv_stride, step);
    src_.layout = divertrack::ColorLayout::kYuv420;
    src_.y = y;
    src_.y_stride = y_stride;
    src_.u = u;
    src_.v = v;
    src_.u_stride = src_.v_stride = uv_stride;
    src_.uv_step = step;
  }
  const divertrack::ColorSource &source() const { return src_; }

 private:
  std::vector<uint8_t> data_;
  divertrack::ColorSource src_;
};

}  // namespace divertrack_test
