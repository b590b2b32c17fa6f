#include "scene/pixel_output.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace divertrack {

namespace {

// Q16 fixed-point Y'CbCr coefficients per 8-bit R'G'B' value.
struct Coeffs {
  int yr, yg, yb, ur, ug, ub, vr, vg, vb;
};

Coeffs MakeCoeffs(YuvMatrix m) {
  const double kr = m == YuvMatrix::kBt709 ? 0.2126 : 0.299;
  const double kb = m == YuvMatrix::kBt709 ? 0.0722 : 0.114;
  const double kg = 1.0 - kr - kb;
  auto q = [](double v) { return int(std::lround(v * 65536.0 / 255.0)); };
  return {q(219 * kr),
          q(219 * kg),
          q(219 * kb),
          q(-112 * kr / (1 - kb)),
          q(-112 * kg / (1 - kb)),
          q(112),
          q(112),
          q(-112 * kg / (1 - kr)),
          q(-112 * kb / (1 - kr))};
}

inline uint8_t Clamp8(int v) {
  return uint8_t(v < 0 ? 0 : (v > 255 ? 255 : v));
}

void WritePacked(const cv::Mat &rgb, const ImageOut &o, int bpp, const int order[3], int pad) {
  for (int y = 0; y < o.height; ++y) {
    const uint8_t *s = rgb.ptr<uint8_t>(y);
    uint8_t *d = o.data[0] + ptrdiff_t(y) * o.stride[0];
    for (int x = 0; x < o.width; ++x) {
      for (int c = 0; c < 3; ++c)
        d[bpp * x + order[c]] = s[3 * x + c];
      if (pad >= 0)
        d[bpp * x + pad] = 0xff;
    }
  }
}

void WriteYuv420(const cv::Mat &rgb, const ImageOut &o) {
  const Coeffs k = MakeCoeffs(o.matrix);
  const bool nv12 = o.format == PixelFormat::kNV12;
  uint8_t *u_plane = o.data[1], *v_plane = nv12 ? o.data[1] + 1 : o.data[2];
  int u_stride = o.stride[1], v_stride = nv12 ? o.stride[1] : o.stride[2];
  if (o.format == PixelFormat::kYV12) {
    std::swap(u_plane, v_plane);
    std::swap(u_stride, v_stride);
  }
  const int step = nv12 ? 2 : 1;
  for (int y = 0; y < o.height; ++y) {
    const uint8_t *s = rgb.ptr<uint8_t>(y);
    uint8_t *d = o.data[0] + ptrdiff_t(y) * o.stride[0];
    for (int x = 0; x < o.width; ++x) {
      const int r = s[3 * x], g = s[3 * x + 1], b = s[3 * x + 2];
      d[x] = Clamp8((k.yr * r + k.yg * g + k.yb * b + (16 << 16) + 32768) >> 16);
    }
  }
  // Chroma from the mean of each 2x2 block (the last row/column repeats for odd sizes).
  const int cw = (o.width + 1) / 2, ch = (o.height + 1) / 2;
  for (int cy = 0; cy < ch; ++cy) {
    const uint8_t *s0 = rgb.ptr<uint8_t>(2 * cy);
    const uint8_t *s1 = rgb.ptr<uint8_t>(std::min(2 * cy + 1, o.height - 1));
    uint8_t *du = u_plane + ptrdiff_t(cy) * u_stride, *dv = v_plane + ptrdiff_t(cy) * v_stride;
    for (int cx = 0; cx < cw; ++cx) {
      const int x0 = 2 * cx, x1 = std::min(2 * cx + 1, o.width - 1);
      const int r = s0[3 * x0] + s0[3 * x1] + s1[3 * x0] + s1[3 * x1];
      const int g = s0[3 * x0 + 1] + s0[3 * x1 + 1] + s1[3 * x0 + 1] + s1[3 * x1 + 1];
      const int b = s0[3 * x0 + 2] + s0[3 * x1 + 2] + s1[3 * x0 + 2] + s1[3 * x1 + 2];
      // Sums of four: shift by 2 more.
      du[step * cx] = Clamp8((k.ur * r + k.ug * g + k.ub * b + (128 << 18) + (1 << 17)) >> 18);
      dv[step * cx] = Clamp8((k.vr * r + k.vg * g + k.vb * b + (128 << 18) + (1 << 17)) >> 18);
    }
  }
}

void WriteGray(const cv::Mat &rgb, const ImageOut &o) {
  const double kr = o.matrix == YuvMatrix::kBt709 ? 0.2126 : 0.299;
  const double kb = o.matrix == YuvMatrix::kBt709 ? 0.0722 : 0.114;
  const int yr = int(std::lround(kr * 65536)), yb = int(std::lround(kb * 65536));
  const int yg = 65536 - yr - yb;
  for (int y = 0; y < o.height; ++y) {
    const uint8_t *s = rgb.ptr<uint8_t>(y);
    uint8_t *d = o.data[0] + ptrdiff_t(y) * o.stride[0];
    for (int x = 0; x < o.width; ++x)
      d[x] = Clamp8((yr * s[3 * x] + yg * s[3 * x + 1] + yb * s[3 * x + 2] + 32768) >> 16);
  }
}

}  // namespace

void WriteImage(const cv::Mat &rgb, const ImageOut &o) {
  static const int kRgb[3] = {0, 1, 2}, kBgr[3] = {2, 1, 0};
  static const int kXrgb[3] = {1, 2, 3}, kXbgr[3] = {3, 2, 1};
  switch (o.format) {
    case PixelFormat::kRGB:
      WritePacked(rgb, o, 3, kRgb, -1);
      break;
    case PixelFormat::kBGR:
      WritePacked(rgb, o, 3, kBgr, -1);
      break;
    case PixelFormat::kRGBx:
      WritePacked(rgb, o, 4, kRgb, 3);
      break;
    case PixelFormat::kBGRx:
      WritePacked(rgb, o, 4, kBgr, 3);
      break;
    case PixelFormat::kxRGB:
      WritePacked(rgb, o, 4, kXrgb, 0);
      break;
    case PixelFormat::kxBGR:
      WritePacked(rgb, o, 4, kXbgr, 0);
      break;
    case PixelFormat::kGray8:
      WriteGray(rgb, o);
      break;
    case PixelFormat::kI420:
    case PixelFormat::kYV12:
    case PixelFormat::kNV12:
      WriteYuv420(rgb, o);
      break;
  }
}

}  // namespace divertrack
