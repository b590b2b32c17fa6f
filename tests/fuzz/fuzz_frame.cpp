#include "fuzz_frame.h"

#include <algorithm>

namespace fuzz {

namespace {

struct PackedRgbOffsets {
  int r, g, b;
};

PackedRgbOffsets RgbOffsets(FrameFormat f) {
  switch (f) {
    case FrameFormat::kBgr:
    case FrameFormat::kBgrx:
      return {2, 1, 0};
    case FrameFormat::kXrgb:
      return {1, 2, 3};
    case FrameFormat::kAbgr:
      return {3, 2, 1};
    default:
      return {0, 1, 2};
  }
}

bool IsPackedRgb(FrameFormat f) {
  return f >= FrameFormat::kRgb;
}

bool IsYuv420(FrameFormat f) {
  return f == FrameFormat::kI420 || f == FrameFormat::kYv12 || f == FrameFormat::kNv12 ||
         f == FrameFormat::kNv21;
}

}  // namespace

FuzzFrame::FuzzFrame(FuzzInput &in, int max_width, int max_height) {
  format_ = FrameFormat(in.Byte() % int(FrameFormat::kCount));
  width_ = in.IntIn(1, max_width);
  height_ = in.IntIn(1, max_height);
  const int cw = (width_ + 1) / 2, ch = (height_ + 1) / 2;
  switch (format_) {
    case FrameFormat::kGray8:
      AddPlane(in, height_, width_);
      break;
    case FrameFormat::kYuy2:
    case FrameFormat::kUyvy:
      AddPlane(in, height_, 4 * cw);  // a macropixel holds two pixels
      break;
    case FrameFormat::kY444:
      for (int p = 0; p < 3; ++p)
        AddPlane(in, height_, width_);
      break;
    case FrameFormat::kI420:
    case FrameFormat::kYv12:
      AddPlane(in, height_, width_);
      AddPlane(in, ch, cw);
      AddPlane(in, ch, cw);
      break;
    case FrameFormat::kNv12:
    case FrameFormat::kNv21:
      AddPlane(in, height_, width_);
      AddPlane(in, ch, 2 * cw);
      break;
    default:
      AddPlane(in, height_, width_ * pixel_step());
      break;
  }
  // Pixels after the whole geometry, so a truncated input still decodes the same frame shape.
  for (Plane &p : planes_)
    in.Fill(p.bytes.data(), p.bytes.size());
}

void FuzzFrame::AddPlane(FuzzInput &in, int rows, int row_bytes) {
  Plane p;
  p.rows = rows;
  p.row_bytes = row_bytes;
  p.stride = row_bytes + in.Byte() % 64;
  p.bytes.resize(size_t(p.stride) * (rows - 1) + row_bytes);
  planes_.push_back(std::move(p));
}

int FuzzFrame::pixel_step() const {
  switch (format_) {
    case FrameFormat::kYuy2:
    case FrameFormat::kUyvy:
      return 2;
    case FrameFormat::kRgb:
    case FrameFormat::kBgr:
      return 3;
    case FrameFormat::kRgbx:
    case FrameFormat::kBgrx:
    case FrameFormat::kXrgb:
    case FrameFormat::kAbgr:
      return 4;
    default:
      return 1;
  }
}

divertrack::LumaSource FuzzFrame::Luma() const {
  divertrack::LumaSource src;
  src.width = width_;
  src.height = height_;
  src.stride = planes_[0].stride;
  src.pixel_step = pixel_step();
  src.data = planes_[0].bytes.data();
  if (IsPackedRgb(format_)) {
    const PackedRgbOffsets o = RgbOffsets(format_);
    src.layout = divertrack::LumaLayout::kRgb;
    src.r_offset = o.r;
    src.g_offset = o.g;
    src.b_offset = o.b;
  } else if (format_ == FrameFormat::kUyvy) {
    src.data += 1;
  }
  return src;
}

bool FuzzFrame::has_color() const {
  return IsYuv420(format_) || IsPackedRgb(format_);
}

divertrack::ColorSource FuzzFrame::Color() const {
  divertrack::ColorSource src;
  src.width = width_;
  src.height = height_;
  if (IsPackedRgb(format_)) {
    const PackedRgbOffsets o = RgbOffsets(format_);
    src.layout = divertrack::ColorLayout::kPackedRgb;
    src.rgb = planes_[0].bytes.data();
    src.rgb_stride = planes_[0].stride;
    src.pixel_step = pixel_step();
    src.r_offset = o.r;
    src.g_offset = o.g;
    src.b_offset = o.b;
    return src;
  }
  src.layout = divertrack::ColorLayout::kYuv420;
  src.y = planes_[0].bytes.data();
  src.y_stride = planes_[0].stride;
  if (format_ == FrameFormat::kNv12 || format_ == FrameFormat::kNv21) {
    const uint8_t *uv = planes_[1].bytes.data();
    const bool swapped = format_ == FrameFormat::kNv21;
    src.u = uv + (swapped ? 1 : 0);
    src.v = uv + (swapped ? 0 : 1);
    src.u_stride = src.v_stride = planes_[1].stride;
    src.uv_step = 2;
  } else {
    const bool swapped = format_ == FrameFormat::kYv12;
    const Plane &u = planes_[swapped ? 2 : 1], &v = planes_[swapped ? 1 : 2];
    src.u = u.bytes.data();
    src.v = v.bytes.data();
    src.u_stride = u.stride;
    src.v_stride = v.stride;
    src.uv_step = 1;
  }
  return src;
}

divertrack::CanvasTarget FuzzFrame::Canvas() {
  divertrack::CanvasTarget t;
  t.width = width_;
  t.height = height_;
  for (size_t p = 0; p < planes_.size() && p < 3; ++p) {
    t.planes[p] = planes_[p].bytes.data();
    t.strides[p] = planes_[p].stride;
  }
  if (IsPackedRgb(format_)) {
    const PackedRgbOffsets o = RgbOffsets(format_);
    t.layout = divertrack::CanvasLayout::kPackedRgb;
    t.pixel_step = pixel_step();
    t.r_offset = o.r;
    t.g_offset = o.g;
    t.b_offset = o.b;
  } else if (format_ == FrameFormat::kNv12 || format_ == FrameFormat::kNv21) {
    t.layout = divertrack::CanvasLayout::kYuv420SemiPlanar;
    t.chroma_swapped = format_ == FrameFormat::kNv21;
  } else {
    t.layout = divertrack::CanvasLayout::kYuv420Planar;
    t.chroma_swapped = format_ == FrameFormat::kYv12;
  }
  return t;
}

void FuzzFrame::Modulate(int x, int y, int w, int h, int delta) {
  Plane &p = planes_[0];
  const int bytes_per_pixel = std::max(1, p.row_bytes / width_);
  const int x0 = std::clamp(x, 0, width_), x1 = std::clamp(x + w, 0, width_);
  const int y0 = std::clamp(y, 0, height_), y1 = std::clamp(y + h, 0, height_);
  for (int row = y0; row < y1; ++row) {
    uint8_t *line = p.bytes.data() + row * p.stride;
    for (int i = x0 * bytes_per_pixel; i < x1 * bytes_per_pixel && i < p.row_bytes; ++i)
      line[i] = uint8_t(std::clamp(line[i] + delta, 0, 255));
  }
}

}  // namespace fuzz
