// Opening and closing of an 8-bit image by a size x size square, without OpenCV: a square's
// minimum (maximum) is a row's minimum over the window followed by a column's, each a few
// passes of vectorised byte minima. The same bytes as cv::morphologyEx with a rectangle,
// the centred anchor, BORDER_CONSTANT | BORDER_ISOLATED and the default border value (past
// the edge nothing erodes and nothing dilates), on one thread: OpenCV hands even a small
// mask to its thread pool, whose idle workers then spin for a while on every frame.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace divertrack {

enum class RectMorphology { kOpen, kClose };

class RectMorphologyFilter {
 public:
  // Filters rows x columns bytes of src (src_stride apart) into dst (dst_stride apart; may
  // not overlap src). size <= 1 copies. Allocates only when an image is larger than any
  // before.
  void Apply(RectMorphology op, int size, const uint8_t *src, std::ptrdiff_t src_stride,
             uint8_t *dst, std::ptrdiff_t dst_stride, int rows, int columns);

 private:
  // One erosion (minimum) or dilation (maximum) from `in` to `out`, both `columns` wide
  // and packed.
  void Pass(bool erode, int size, const uint8_t *in, uint8_t *out, int rows, int columns);

  std::vector<uint8_t> a_, b_, line_;
};

}  // namespace divertrack
