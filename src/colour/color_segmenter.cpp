#include "colour/color_segmenter.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "colour/hsv_calibration.h"
#include "common/pixel_loops.h"

namespace divertrack {

namespace {

constexpr int kYShift = 8 - ColorSegmenter::kYBits;
constexpr int kCShift = 8 - ColorSegmenter::kCBits;
constexpr int kCLevels = 1 << ColorSegmenter::kCBits;
constexpr int kYLevels = 1 << ColorSegmenter::kYBits;

inline int TableIndex(int y, int cb, int cr) {
  return ((y >> kYShift) << (2 * ColorSegmenter::kCBits)) |
         ((cb >> kCShift) << ColorSegmenter::kCBits) | (cr >> kCShift);
}

// One row of blocks of a 4:2:0 frame, in two passes: the table indices first (a loop without
// memory dependences, which vectorises), then the look-ups (a gather the compiler cannot
// vectorise, kept to one load and one store a block). UV_STEP as a template argument lets the
// compiler drop the multiply for I420 and NV12 alike.
template <int UV_STEP>
DIVERTRACK_PIXEL_LOOP void ClassifyYuvRow(const uint8_t *y0, const uint8_t *y1, const uint8_t *u,
                                          const uint8_t *v, int width, const uint8_t *table,
                                          uint32_t *indices, uint8_t *out) {
  const int full = width / 2;
  for (int bx = 0; bx < full; ++bx) {
    const int x = 2 * bx;
    const uint32_t sum = y0[x] + y0[x + 1] + y1[x] + y1[x + 1];
    // (sum + 2) >> 2 is the block's mean luma; the table wants its top kYBits.
    const uint32_t yq = (sum + 2) >> (2 + kYShift);
    indices[bx] = (yq << (2 * ColorSegmenter::kCBits)) |
                  ((uint32_t{u[bx * UV_STEP]} >> kCShift) << ColorSegmenter::kCBits) |
                  (uint32_t{v[bx * UV_STEP]} >> kCShift);
  }
  for (int bx = 0; bx < full; ++bx)
    out[bx] = table[indices[bx]];
  if (width & 1) {
    const int x = width - 1;
    const int yy = (y0[x] + y1[x] + 1) >> 1;
    out[full] = table[TableIndex(yy, u[full * UV_STEP], v[full * UV_STEP])];
  }
}

// Full-range BT.601 (JPEG) in 8.8 fixed point; offsets keep the sums non-negative.
inline void RgbToInternalYcc(int r, int g, int b, int *y, int *cb, int *cr) {
  *y = (77 * r + 150 * g + 29 * b + 128) >> 8;
  *cb = std::min((-43 * r - 85 * g + 128 * b + 32896) >> 8, 255);
  *cr = std::min((128 * r - 107 * g - 21 * b + 32896) >> 8, 255);
}

void ClassifyRgbRow(const uint8_t *r0, const uint8_t *r1, int width, int step, int ro, int go,
                    int bo, const uint8_t *table, uint8_t *out) {
  const int cols = BlockColumns(width);
  for (int bx = 0; bx < cols; ++bx) {
    const int xa = 2 * bx * step, xb = std::min(2 * bx + 1, width - 1) * step;
    const int r = (r0[xa + ro] + r0[xb + ro] + r1[xa + ro] + r1[xb + ro] + 2) >> 2;
    const int g = (r0[xa + go] + r0[xb + go] + r1[xa + go] + r1[xb + go] + 2) >> 2;
    const int b = (r0[xa + bo] + r0[xb + bo] + r1[xa + bo] + r1[xb + bo] + 2) >> 2;
    int y, cb, cr;
    RgbToInternalYcc(r, g, b, &y, &cb, &cr);
    out[bx] = table[TableIndex(y, cb, cr)];
  }
}

Hsv BalancedHsvOfRgb(const double rgb[3], const ChannelGains &gains) {
  return RgbToHsv(std::clamp(rgb[0] * gains.r, 0.0, 255.0),
                  std::clamp(rgb[1] * gains.g, 0.0, 255.0),
                  std::clamp(rgb[2] * gains.b, 0.0, 255.0));
}

bool SameGains(const ChannelGains &a, const ChannelGains &b, double tolerance) {
  for (int c = 0; c < 3; ++c)
    if (std::fabs(a[c] / b[c] - 1.0) > tolerance)
      return false;
  return true;
}

}  // namespace

void ColorSegmenter::Configure(int width, int height) {
  if (width == width_ && height == height_ && !mask_.empty())
    return;
  width_ = width;
  height_ = height;
  mask_.create(BlockRows(height), BlockColumns(width), CV_8UC1);
  mask_.setTo(0);
  row_indices_.resize(BlockColumns(width));
}

void ColorSegmenter::Reset() {
  have_gains_ = false;
  gains_ = ChannelGains();
}

void ColorSegmenter::UpdateWhiteBalance(const ColorSource &src, WhiteBalance mode,
                                        double strength) {
  ChannelGains estimate;
  if (mode == WhiteBalance::kGrayWorld) {
    double mean[3];
    SampleMeanRgb(src, kGrayWorldStep, mean);
    estimate = GrayWorldGains(mean, strength);
  }
  if (!have_gains_ || !SameGains(estimate, gains_, kGainTolerance))
    gains_ = estimate;
  have_gains_ = true;
}

void ColorSegmenter::BuildTable(const YuvEncoding &enc, const HsvBox &box,
                                const FinColourModel *fins, const VeilingLight &veil,
                                double min_transmission) {
  base_table_.resize(size_t(kYLevels) * kCLevels * kCLevels);
  // Each entry classifies the centre of its quantisation cell.
  const double y_half = (1 << kYShift) / 2.0 - 0.5, c_half = (1 << kCShift) / 2.0 - 0.5;
  // YUV to RGB is affine: split it into a luma part and a chroma part computed once each.
  std::vector<double> chroma(size_t(kCLevels) * kCLevels * 3);
  double base[3];
  YuvToRgb(enc, 0.0, 128.0, 128.0, base);
  for (int cb = 0; cb < kCLevels; ++cb) {
    for (int cr = 0; cr < kCLevels; ++cr) {
      double rgb[3];
      YuvToRgb(enc, 0.0, (cb << kCShift) + c_half, (cr << kCShift) + c_half, rgb);
      for (int c = 0; c < 3; ++c)
        chroma[(size_t(cb) * kCLevels + cr) * 3 + c] = rgb[c] - base[c];
    }
  }
  for (int yq = 0; yq < kYLevels; ++yq) {
    double luma[3];
    YuvToRgb(enc, (yq << kYShift) + y_half, 128.0, 128.0, luma);
    uint8_t *out = &base_table_[size_t(yq) * kCLevels * kCLevels];
    for (int i = 0; i < kCLevels * kCLevels; ++i) {
      const double *d = &chroma[size_t(i) * 3];
      const double rgb[3] = {luma[0] + d[0], luma[1] + d[1], luma[2] + d[2]};
      double clipped[3];
      for (int c = 0; c < 3; ++c)
        clipped[c] = std::clamp(rgb[c], 0.0, 255.0);
      const bool fin = SeenThroughVeil(clipped, veil, min_transmission, [&](const double *j) {
        Hsv hsv;
        return box.ContainsRgb(std::clamp(j[0] * gains_.r, 0.0, 255.0),
                               std::clamp(j[1] * gains_.g, 0.0, 255.0),
                               std::clamp(j[2] * gains_.b, 0.0, 255.0), &hsv) &&
               (!fins || fins->Accepts(hsv));
      });
      out[i] = fin ? 255 : 0;
    }
  }
  table_ = base_table_;
  for (int cell = 0; cell < WaterModel::kCells; ++cell)
    if (water_[cell])
      ApplyWaterCell(cell);
  table_valid_ = true;
  table_box_ = box;
  table_fins_ = fins;
  table_fins_generation_ = fins ? fins->generation() : 0;
  table_encoding_ = enc;
  table_veil_ = veil;
  table_min_transmission_ = min_transmission;
  table_gains_ = gains_;
  ++table_builds_;
}

// A table cell per (Y, Cb, Cr) quantum; a WaterModel cell holds kYPerCell x kCPerCell x
// kCPerCell of them.
constexpr int kYPerCell = 1 << (ColorSegmenter::kYBits - WaterModel::kYBits);
constexpr int kCPerCell = 1 << (ColorSegmenter::kCBits - WaterModel::kCBits);

void ColorSegmenter::ApplyWaterCell(int cell) {
  const int cr0 = (cell & ((1 << WaterModel::kCBits) - 1)) * kCPerCell;
  const int cb0 = ((cell >> WaterModel::kCBits) & ((1 << WaterModel::kCBits) - 1)) * kCPerCell;
  const int y0 = (cell >> (2 * WaterModel::kCBits)) * kYPerCell;
  const bool water = water_[cell];
  for (int y = y0; y < y0 + kYPerCell; ++y)
    for (int cb = cb0; cb < cb0 + kCPerCell; ++cb)
      for (int cr = cr0; cr < cr0 + kCPerCell; ++cr) {
        const size_t i = (size_t(y) * kCLevels + cb) * kCLevels + cr;
        table_[i] = water ? 0 : base_table_[i];
      }
}

void ColorSegmenter::SetWaterColours(const std::vector<uint8_t> &water) {
  // Usually nothing changed: one comparison of 8 KiB.
  if (water.size() != water_.size() || std::memcmp(water.data(), water_.data(), water.size()) == 0)
    return;
  for (int cell = 0; cell < WaterModel::kCells; ++cell) {
    if (water[cell] == water_[cell])
      continue;
    water_[cell] = water[cell];
    if (table_valid_)
      ApplyWaterCell(cell);
  }
}

// The WaterModel cell of a table index (the cell's top bits of each quantum).
inline uint16_t WaterCellOfIndex(uint32_t index) {
  constexpr int kCMask = (1 << ColorSegmenter::kCBits) - 1;
  constexpr int kCDrop = ColorSegmenter::kCBits - WaterModel::kCBits;
  constexpr int kYDrop = ColorSegmenter::kYBits - WaterModel::kYBits;
  const uint32_t y = (index >> (2 * ColorSegmenter::kCBits)) >> kYDrop;
  const uint32_t cb = ((index >> ColorSegmenter::kCBits) & kCMask) >> kCDrop;
  const uint32_t cr = (index & kCMask) >> kCDrop;
  return uint16_t((y << (2 * WaterModel::kCBits)) | (cb << WaterModel::kCBits) | cr);
}

// The table index of block (bx, by) the slow way, for the grid points the row loops do not
// keep an index for.
uint32_t BlockTableIndex(const ColorSource &src, int bx, int by) {
  int m[3];
  BlockMean(src, bx, by, m);
  if (src.layout != ColorLayout::kYuv420)
    RgbToInternalYcc(m[0], m[1], m[2], &m[0], &m[1], &m[2]);
  return uint32_t(TableIndex(m[0], m[1], m[2]));
}

void ColorSegmenter::SampleWaterRow(const ColorSource &src, int by, bool have_indices) {
  const int step = kWaterGridStep, offset = water_grid_offset();
  // A frame narrower than one grid step has no grid columns (and an empty grid).
  if (grid_cols_ == 0 || by < offset || (by - offset) % step != 0)
    return;
  const size_t row = size_t((by - offset) / step) * grid_cols_;
  uint16_t *cells = water_grid_.data() + row;
  uint32_t *indices = grid_indices_.data() + row;
  const int full = src.width / 2;  // blocks the fast rows keep an index for
  for (int i = 0; i < grid_cols_; ++i) {
    const int bx = i * step + offset;
    indices[i] = have_indices && bx < full ? row_indices_[bx] : BlockTableIndex(src, bx, by);
    cells[i] = WaterCellOfIndex(indices[i]);
  }
}

void ColorSegmenter::Classify(const ColorSource &src, const HsvBox &box, const FinColourModel *fins,
                              const VeilingLight &veil, double min_transmission) {
  Configure(src.width, src.height);
  const YuvEncoding enc = src.layout == ColorLayout::kYuv420 ? src.encoding : kInternalRgbEncoding;
  const bool gains_same =
      table_gains_.r == gains_.r && table_gains_.g == gains_.g && table_gains_.b == gains_.b;
  const bool fins_same =
      fins == table_fins_ && (!fins || fins->generation() == table_fins_generation_);
  // Without a veil only the colours as seen are tested, whatever the floor.
  const double floor = veil.known ? min_transmission : 1.0;
  if (!table_valid_ || box != table_box_ || enc != table_encoding_ || !gains_same || !fins_same ||
      veil != table_veil_ || floor != table_min_transmission_)
    BuildTable(enc, box, fins, veil, floor);
  const uint8_t *table = table_.data();
  uint32_t *indices = row_indices_.data();
  const int rows = mask_.rows;
  const int step = kWaterGridStep, offset = water_grid_offset();
  grid_cols_ = std::max(0, (mask_.cols - offset + step - 1) / step);
  grid_rows_ = std::max(0, (rows - offset + step - 1) / step);
  water_grid_.resize(size_t(grid_cols_) * grid_rows_);
  grid_indices_.resize(water_grid_.size());
  for (int by = 0; by < rows; ++by) {
    const int y0 = 2 * by, y1 = std::min(y0 + 1, src.height - 1);
    uint8_t *out = mask_.ptr<uint8_t>(by);
    if (src.layout == ColorLayout::kYuv420) {
      const uint8_t *l0 = src.y + y0 * src.y_stride, *l1 = src.y + y1 * src.y_stride;
      const uint8_t *u = src.u + by * src.u_stride, *v = src.v + by * src.v_stride;
      if (src.uv_step == 1 || src.uv_step == 2) {
        if (src.uv_step == 1)
          ClassifyYuvRow<1>(l0, l1, u, v, src.width, table, indices, out);
        else
          ClassifyYuvRow<2>(l0, l1, u, v, src.width, table, indices, out);
        SampleWaterRow(src, by, true);
        continue;
      }
      for (int bx = 0; bx < mask_.cols; ++bx) {
        int m[3];
        BlockMean(src, bx, by, m);
        out[bx] = table[TableIndex(m[0], m[1], m[2])];
      }
    } else {
      ClassifyRgbRow(src.rgb + y0 * src.rgb_stride, src.rgb + y1 * src.rgb_stride, src.width,
                     src.pixel_step, src.r_offset, src.g_offset, src.b_offset, table, out);
    }
    SampleWaterRow(src, by, false);
  }
}

void ColorSegmenter::TableIndexRgb(uint32_t index, double rgb[3]) const {
  constexpr int kCMask = kCLevels - 1;
  const double y_half = (1 << kYShift) / 2.0 - 0.5, c_half = (1 << kCShift) / 2.0 - 0.5;
  const int yq = int(index >> (2 * kCBits)), cb = int((index >> kCBits) & kCMask);
  const int cr = int(index & kCMask);
  YuvToRgb(table_encoding_, (yq << kYShift) + y_half, (cb << kCShift) + c_half,
           (cr << kCShift) + c_half, rgb);
  for (int c = 0; c < 3; ++c)
    rgb[c] = std::clamp(rgb[c], 0.0, 255.0);
}

Hsv ColorSegmenter::BalancedHsv(const ColorSource &src, int bx, int by) const {
  double rgb[3];
  BlockRgb(src, bx, by, rgb);
  return BalancedHsvOfRgb(rgb, gains_);
}

void ColorSegmenter::SampleRegion(const ColorSource &src, int x, int y, int w, int h,
                                  std::vector<Hsv> *out) const {
  const Box region = ClipRegion(x, y, w, h, src.width, src.height);
  if (region.empty())
    return;
  const int x0 = region.x, y0 = region.y;
  const int x1 = region.x + region.width, y1 = region.y + region.height;
  // Blocks whose top-left pixel lies inside: a block straddling the edge is half outside.
  for (int by = (y0 + 1) / 2; 2 * by < y1; ++by)
    for (int bx = (x0 + 1) / 2; 2 * bx < x1; ++bx)
      out->push_back(BalancedHsv(src, bx, by));
}

void ColorSegmenter::SampleOutside(const ColorSource &src, int x, int y, int w, int h, int step,
                                   std::vector<Hsv> *out) const {
  const Box region = ClipRegion(x, y, w, h, src.width, src.height);
  step = std::max(step, 1);
  const int cols = BlockColumns(src.width), rows = BlockRows(src.height);
  for (int by = 0; by < rows; by += step)
    for (int bx = 0; bx < cols; bx += step)
      if (!region.Contains(2 * bx, 2 * by))
        out->push_back(BalancedHsv(src, bx, by));
}

}  // namespace divertrack
