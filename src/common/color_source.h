// A read-only view of one colour frame: 4:2:0 YUV planes or packed RGB, strides as given.
#pragma once

#include <cstddef>
#include <cstdint>

namespace divertrack {

// How Y'CbCr relates to R'G'B' (the frame's colour matrix and range).
struct YuvEncoding {
  double kr = 0.299;  // BT.601; BT.709 is 0.2126 / 0.0722
  double kb = 0.114;
  bool full_range = false;  // false: Y 16-235, Cb/Cr 16-240

  bool operator==(const YuvEncoding &o) const {
    return kr == o.kr && kb == o.kb && full_range == o.full_range;
  }
  bool operator!=(const YuvEncoding &o) const { return !(*this == o); }
};

// The encoding the RGB path uses internally to share the YUV classification table.
constexpr YuvEncoding kInternalRgbEncoding{0.299, 0.114, true};

enum class ColorLayout {
  kYuv420,    // full-size Y plane, half-size U and V (I420, YV12: uv_step 1; NV12, NV21: 2)
  kPackedRgb  // one plane of R, G, B bytes pixel_step apart (RGB, BGR, BGRx, ARGB, ...)
};

struct ColorSource {
  ColorLayout layout = ColorLayout::kYuv420;
  int width = 0;
  int height = 0;
  // kYuv420
  const uint8_t *y = nullptr;
  std::ptrdiff_t y_stride = 0;
  const uint8_t *u = nullptr;  // first Cb sample (NV12: the UV plane; NV21: that plane + 1)
  const uint8_t *v = nullptr;
  std::ptrdiff_t u_stride = 0;
  std::ptrdiff_t v_stride = 0;
  int uv_step = 1;  // bytes between horizontally adjacent chroma samples
  YuvEncoding encoding;
  // kPackedRgb
  const uint8_t *rgb = nullptr;
  std::ptrdiff_t rgb_stride = 0;
  int pixel_step = 4;
  int r_offset = 0, g_offset = 1, b_offset = 2;

  bool valid() const;
};

// The segmenter works on 2x2 blocks: chroma resolution for 4:2:0, and the same grid for RGB
// so that every format gives the same blobs. Odd sizes round up (the last block is partial).
inline int BlockColumns(int width) {
  return (width + 1) / 2;
}
inline int BlockRows(int height) {
  return (height + 1) / 2;
}

// Mean Y'CbCr (YUV layouts, in the source's encoding) or mean R'G'B' (RGB layouts) of the
// 2x2 block (bx, by). Slow path: for calibration and blob colours, not per frame.
void BlockMean(const ColorSource &src, int bx, int by, int out[3]);

// Converts Y'CbCr (0-255 codes) to R'G'B' in 0-255 (unclamped) for an encoding.
void YuvToRgb(const YuvEncoding &enc, double y, double cb, double cr, double rgb[3]);

// Mean R'G'B' (0-255, before any white balance) of the block (bx, by).
void BlockRgb(const ColorSource &src, int bx, int by, double rgb[3]);

}  // namespace divertrack
