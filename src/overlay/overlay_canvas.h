// Drawing on a video frame in place, whatever its layout: 4:2:0 YUV (planar or semi-planar)
// or packed RGB. Shapes are drawn with OpenCV on views built from each plane's stride; for
// YUV the colour is converted once and drawn into every plane at its own resolution.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

#include "common/box.h"

namespace divertrack {

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
};

enum class CanvasLayout {
  kYuv420Planar,      // I420, YV12: Y, U and V planes
  kYuv420SemiPlanar,  // NV12, NV21: Y plane and one interleaved chroma plane
  kPackedRgb,         // RGB, BGR, RGBx, BGRx, xRGB, ...: one plane, pixel_step bytes a pixel
};

struct CanvasTarget {
  CanvasLayout layout = CanvasLayout::kPackedRgb;
  int width = 0, height = 0;
  uint8_t *planes[3] = {nullptr, nullptr, nullptr};
  std::ptrdiff_t strides[3] = {0, 0, 0};
  int pixel_step = 4;                            // kPackedRgb
  int r_offset = 0, g_offset = 1, b_offset = 2;  // kPackedRgb
  bool chroma_swapped = false;                   // YV12 / NV21: V before U
};

class Canvas {
 public:
  explicit Canvas(const CanvasTarget &target);

  int width() const { return target_.width; }
  int height() const { return target_.height; }

  void Rectangle(const Box &box, Rgb color, int thickness);
  void Line(double x0, double y0, double x1, double y1, Rgb color, int thickness);
  // thickness < 0 fills the circle.
  void Circle(double cx, double cy, double radius, Rgb color, int thickness);
  // Text with its baseline's left end at (x, y); scale 1 is about 22 px tall.
  void Text(double x, double y, const std::string &text, Rgb color, double scale, int thickness);
  // Width and height above the baseline of Text(text, scale, thickness), pixels.
  static Box TextExtent(const std::string &text, double scale, int thickness);
  // Blends `color` over the box with opacity alpha (0..1).
  void Fill(const Box &box, Rgb color, double alpha);
  // Blends `color` where mask != 0; the mask covers the whole frame at its own resolution.
  void FillMask(const uint8_t *mask, int mask_width, int mask_height, std::ptrdiff_t mask_stride,
                Rgb color, double alpha);

 private:
  struct Yuv {
    uint8_t y, u, v;
  };
  static Yuv ToYuv(Rgb c);
  cv::Scalar PackedScalar(Rgb c) const;
  template <typename Draw>
  void DrawEverywhere(Rgb color, Draw draw);

  CanvasTarget target_;
  cv::Mat packed_, luma_, u_, v_, uv_;
};

}  // namespace divertrack
