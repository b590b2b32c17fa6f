// A read-only view of one frame's luminance, whatever the pixel layout.
#pragma once

#include <cstddef>
#include <cstdint>

namespace divertrack {

// How luma is stored in the bytes a LumaSource points at.
enum class LumaLayout {
  kPlanar,  // one byte of luma per pixel, pixel_step apart (GRAY8, Y planes, packed YUV)
  kRgb,     // computed from R, G and B bytes, pixel_step apart (RGB, BGRx, ...)
};

struct LumaSource {
  const uint8_t *data = nullptr;  // first byte of the top-left pixel's luma (or pixel)
  int width = 0;
  int height = 0;
  std::ptrdiff_t stride = 0;  // bytes between rows: never assume width
  int pixel_step = 1;         // bytes between horizontally adjacent pixels
  LumaLayout layout = LumaLayout::kPlanar;
  int r_offset = 0, g_offset = 1, b_offset = 2;  // kRgb only: byte offsets within a pixel

  const uint8_t *row(int y) const { return data + static_cast<std::ptrdiff_t>(y) * stride; }
  bool contiguous() const { return layout == LumaLayout::kPlanar && pixel_step == 1; }
  bool valid() const {
    // A row must hold every pixel it is read at; a single row may have any stride.
    const std::ptrdiff_t row_bytes = static_cast<std::ptrdiff_t>(width - 1) * pixel_step + 1;
    return data != nullptr && width > 0 && height > 0 && pixel_step > 0 &&
           (height == 1 || stride >= row_bytes);
  }
};

// Writes row y's luma, one byte per pixel, into out[0..width). BT.601 weights for RGB.
void ExtractLumaRow(const LumaSource &src, int y, uint8_t *out);

}  // namespace divertrack
