// A video frame decoded from fuzz input: one of the raw formats the elements accept, any size,
// any row padding, pixel bytes from the input. Each plane is its own allocation that ends
// right after the last pixel of its last row (no padding after it), so a sanitizer catches
// a read past any row the frame does not hold.
#pragma once

#include <cstdint>
#include <vector>

#include "common/color_source.h"
#include "common/luma_source.h"
#include "fuzz_input.h"
#include "overlay/overlay_canvas.h"

namespace fuzz {

enum class FrameFormat {
  kGray8,
  kYuy2,
  kUyvy,
  kY444,
  kI420,
  kYv12,
  kNv12,
  kNv21,
  kRgb,
  kBgr,
  kRgbx,
  kBgrx,
  kXrgb,
  kAbgr,
  kCount
};

class FuzzFrame {
 public:
  // Reads the format, size (1..max_width x 1..max_height), paddings and then the pixels.
  FuzzFrame(FuzzInput &in, int max_width, int max_height);

  FrameFormat format() const { return format_; }
  int width() const { return width_; }
  int height() const { return height_; }

  divertrack::LumaSource Luma() const;
  // False for formats colorblob and diveroverlay do not take (GRAY8, 4:2:2, 4:4:4).
  bool has_color() const;
  divertrack::ColorSource Color() const;
  divertrack::CanvasTarget Canvas();

  // Adds `delta` to every byte of plane 0 in the pixel rectangle (clipped), saturating.
  void Modulate(int x, int y, int w, int h, int delta);

 private:
  struct Plane {
    std::vector<uint8_t> bytes;
    std::ptrdiff_t stride = 0;
    int rows = 0;
    int row_bytes = 0;
  };
  void AddPlane(FuzzInput &in, int rows, int row_bytes);
  int pixel_step() const;

  FrameFormat format_ = FrameFormat::kGray8;
  int width_ = 0, height_ = 0;
  std::vector<Plane> planes_;
};

}  // namespace fuzz
