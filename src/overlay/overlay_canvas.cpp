#include "overlay/overlay_canvas.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace divertrack {

namespace {

// OpenCV takes integer coordinates with a fixed-point shift for sub-pixel precision.
constexpr int kShift = 4;
cv::Point Fixed(double x, double y, double scale = 1.0) {
  return {int(std::lround(x * scale * (1 << kShift))), int(std::lround(y * scale * (1 << kShift)))};
}

Box Clip(const Box &b, int w, int h) {
  const int x0 = std::clamp(b.x, 0, w), y0 = std::clamp(b.y, 0, h);
  const int x1 = std::clamp(b.x + b.width, 0, w), y1 = std::clamp(b.y + b.height, 0, h);
  return {x0, y0, x1 - x0, y1 - y0};
}

void BlendPlane(cv::Mat &plane, const cv::Rect &r, int channel, int channels, uint8_t value,
                double alpha) {
  const int a = int(std::lround(alpha * 256));
  for (int y = r.y; y < r.y + r.height; ++y) {
    uint8_t *p = plane.ptr<uint8_t>(y) + r.x * channels + channel;
    for (int x = 0; x < r.width; ++x, p += channels)
      *p = uint8_t((*p * (256 - a) + value * a) >> 8);
  }
}

}  // namespace

Canvas::Canvas(const CanvasTarget &t) : target_(t) {
  const int cw = (t.width + 1) / 2, ch = (t.height + 1) / 2;
  switch (t.layout) {
    case CanvasLayout::kPackedRgb:
      packed_ = cv::Mat(t.height, t.width, CV_8UC(t.pixel_step), t.planes[0], size_t(t.strides[0]));
      break;
    case CanvasLayout::kYuv420Planar:
      luma_ = cv::Mat(t.height, t.width, CV_8UC1, t.planes[0], size_t(t.strides[0]));
      u_ = cv::Mat(ch, cw, CV_8UC1, t.planes[1], size_t(t.strides[1]));
      v_ = cv::Mat(ch, cw, CV_8UC1, t.planes[2], size_t(t.strides[2]));
      if (t.chroma_swapped)
        std::swap(u_, v_);
      break;
    case CanvasLayout::kYuv420SemiPlanar:
      luma_ = cv::Mat(t.height, t.width, CV_8UC1, t.planes[0], size_t(t.strides[0]));
      uv_ = cv::Mat(ch, cw, CV_8UC2, t.planes[1], size_t(t.strides[1]));
      break;
  }
}

Canvas::Yuv Canvas::ToYuv(Rgb c) {
  // BT.601 limited range, what raw SD and most camera video uses.
  const double y = 16 + 65.481 * c.r / 255 + 128.553 * c.g / 255 + 24.966 * c.b / 255;
  const double u = 128 - 37.797 * c.r / 255 - 74.203 * c.g / 255 + 112.0 * c.b / 255;
  const double v = 128 + 112.0 * c.r / 255 - 93.786 * c.g / 255 - 18.214 * c.b / 255;
  auto b = [](double x) { return uint8_t(std::clamp(std::lround(x), 0L, 255L)); };
  return {b(y), b(u), b(v)};
}

cv::Scalar Canvas::PackedScalar(Rgb c) const {
  cv::Scalar s(255, 255, 255, 255);  // padding and alpha bytes opaque
  s[target_.r_offset] = c.r;
  s[target_.g_offset] = c.g;
  s[target_.b_offset] = c.b;
  return s;
}

// Calls draw(mat, colour, scale) for each plane: scale maps frame to plane coordinates.
template <typename Draw>
void Canvas::DrawEverywhere(Rgb color, Draw draw) {
  if (target_.layout == CanvasLayout::kPackedRgb) {
    draw(packed_, PackedScalar(color), 1.0);
    return;
  }
  const Yuv c = ToYuv(color);
  draw(luma_, cv::Scalar(c.y), 1.0);
  if (target_.layout == CanvasLayout::kYuv420Planar) {
    draw(u_, cv::Scalar(c.u), 0.5);
    draw(v_, cv::Scalar(c.v), 0.5);
  } else {
    draw(uv_, target_.chroma_swapped ? cv::Scalar(c.v, c.u) : cv::Scalar(c.u, c.v), 0.5);
  }
}

void Canvas::Rectangle(const Box &box, Rgb color, int thickness) {
  DrawEverywhere(color, [&](cv::Mat &m, const cv::Scalar &s, double k) {
    const int t = std::max(1, int(std::lround(thickness * k)));
    cv::rectangle(m, Fixed(box.x, box.y, k),
                  Fixed(box.x + box.width - 1, box.y + box.height - 1, k), s, t, cv::LINE_8,
                  kShift);
  });
}

void Canvas::Line(double x0, double y0, double x1, double y1, Rgb color, int thickness) {
  DrawEverywhere(color, [&](cv::Mat &m, const cv::Scalar &s, double k) {
    const int t = std::max(1, int(std::lround(thickness * k)));
    cv::line(m, Fixed(x0, y0, k), Fixed(x1, y1, k), s, t, cv::LINE_AA, kShift);
  });
}

void Canvas::Circle(double cx, double cy, double radius, Rgb color, int thickness) {
  DrawEverywhere(color, [&](cv::Mat &m, const cv::Scalar &s, double k) {
    const int t = thickness < 0 ? -1 : std::max(1, int(std::lround(thickness * k)));
    cv::circle(m, Fixed(cx, cy, k), int(std::lround(radius * k * (1 << kShift))), s, t, cv::LINE_AA,
               kShift);
  });
}

void Canvas::Text(double x, double y, const std::string &text, Rgb color, double scale,
                  int thickness) {
  DrawEverywhere(color, [&](cv::Mat &m, const cv::Scalar &s, double k) {
    cv::putText(m, text, cv::Point(int(std::lround(x * k)), int(std::lround(y * k))),
                cv::FONT_HERSHEY_SIMPLEX, scale * k, s,
                std::max(1, int(std::lround(thickness * k))), cv::LINE_AA);
  });
}

Box Canvas::TextExtent(const std::string &text, double scale, int thickness) {
  int baseline = 0;
  const cv::Size size =
      cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, std::max(1, thickness), &baseline);
  return {0, 0, size.width, size.height + baseline};
}

void Canvas::Fill(const Box &box, Rgb color, double alpha) {
  const Box b = Clip(box, target_.width, target_.height);
  if (b.empty() || alpha <= 0.0)
    return;
  if (target_.layout == CanvasLayout::kPackedRgb) {
    const cv::Rect r(b.x, b.y, b.width, b.height);
    BlendPlane(packed_, r, target_.r_offset, target_.pixel_step, color.r, alpha);
    BlendPlane(packed_, r, target_.g_offset, target_.pixel_step, color.g, alpha);
    BlendPlane(packed_, r, target_.b_offset, target_.pixel_step, color.b, alpha);
    return;
  }
  const Yuv c = ToYuv(color);
  BlendPlane(luma_, cv::Rect(b.x, b.y, b.width, b.height), 0, 1, c.y, alpha);
  const int x0 = b.x / 2, y0 = b.y / 2;
  const int x1 = std::min((b.x + b.width + 1) / 2, (target_.width + 1) / 2);
  const int y1 = std::min((b.y + b.height + 1) / 2, (target_.height + 1) / 2);
  const cv::Rect rc(x0, y0, x1 - x0, y1 - y0);
  if (target_.layout == CanvasLayout::kYuv420Planar) {
    BlendPlane(u_, rc, 0, 1, c.u, alpha);
    BlendPlane(v_, rc, 0, 1, c.v, alpha);
  } else {
    const int ui = target_.chroma_swapped ? 1 : 0;
    BlendPlane(uv_, rc, ui, 2, c.u, alpha);
    BlendPlane(uv_, rc, 1 - ui, 2, c.v, alpha);
  }
}

void Canvas::FillMask(const uint8_t *mask, int mw, int mh, std::ptrdiff_t mstride, Rgb color,
                      double alpha) {
  if (!mask || mw <= 0 || mh <= 0)
    return;
  // Runs of set mask pixels, mapped to frame rectangles, so each is blended once.
  for (int my = 0; my < mh; ++my) {
    const uint8_t *row = mask + my * mstride;
    const int y0 = my * target_.height / mh, y1 = (my + 1) * target_.height / mh;
    for (int mx = 0; mx < mw;) {
      if (!row[mx]) {
        ++mx;
        continue;
      }
      int end = mx;
      while (end < mw && row[end])
        ++end;
      const int x0 = mx * target_.width / mw, x1 = end * target_.width / mw;
      Fill({x0, y0, x1 - x0, y1 - y0}, color, alpha);
      mx = end;
    }
  }
}

}  // namespace divertrack
