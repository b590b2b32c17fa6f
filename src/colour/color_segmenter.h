// Colour segmentation: which 2x2 blocks of a frame fall in an HSV box after white balance.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

#include "colour/fin_colour_model.h"
#include "colour/gray_world.h"
#include "colour/hsv_box.h"
#include "colour/veiling_light.h"
#include "colour/water_model.h"
#include "common/color_source.h"

namespace divertrack {

// The classification is one table look-up per 2x2 block: Y (mean of the block's four luma
// samples) and the block's Cb, Cr, quantised to 5, 6 and 6 bits, index a 128 KiB table that
// holds the HSV test with the white-balance gains folded in. No per-pixel RGB or HSV
// conversion is done; 4:2:0 chroma is used at its own resolution. RGB frames are reduced to
// the same blocks and mapped to full-range BT.601 Y'CbCr to use the same kind of table.
// The table is rebuilt when the box, the encoding or the gains change (gains by more than
// kGainTolerance, so noise in the gray-world estimate does not rebuild it every frame).
// The scene's water colours (WaterModel's cells) are taken out of the table as they change:
// a cell that turns water-coloured clears its 16 entries, one that stops restores them.
// With a veiling light, an entry passes when its colour is a box colour seen through some
// depth of that water (colour/veiling_light.h); the table is rebuilt when the light changes.
class ColorSegmenter {
 public:
  static constexpr int kYBits = 5, kCBits = 6;
  static constexpr double kGainTolerance = 0.02;
  static constexpr int kGrayWorldStep = 4;

  // Sizes the mask for a frame; allocates only when the size changes.
  void Configure(int width, int height);
  // Forget the gains in use (new stream): the next frame's estimate is taken as is.
  void Reset();

  // Estimates this frame's white balance (or none) and keeps the gains in use unless they
  // moved by more than kGainTolerance.
  void UpdateWhiteBalance(const ColorSource &src, WhiteBalance mode,
                          double strength = kDefaultGrayWorldStrength);
  // Classifies every block into mask(): 255 inside the box (and, with a learnt model, of a
  // colour it accepts), as seen or through the veil down to min_transmission, unless
  // water-coloured; 0 otherwise.
  void Classify(const ColorSource &src, const HsvBox &box, const FinColourModel *fins = nullptr,
                const VeilingLight &veil = VeilingLight(), double min_transmission = 1.0);
  // The water-coloured cells (WaterModel::water()) from the next Classify on.
  void SetWaterColours(const std::vector<uint8_t> &water);
  // The last Classify's WaterModel cell of every grid point (blocks kWaterGridStep apart,
  // starting at water_grid_offset() in both directions), as WaterModel::Update takes them:
  // the row loops' own table indices, so sampling costs next to nothing.
  static constexpr int kWaterGridStep = 8;
  static constexpr int water_grid_offset() { return kWaterGridStep / 2; }
  const std::vector<uint16_t> &water_grid() const { return water_grid_; }
  // The same grid points' table indices (the colour at the table's resolution).
  const std::vector<uint32_t> &water_grid_indices() const { return grid_indices_; }
  // The raw R'G'B' at the centre of a table index's quantum, in the last frame's encoding.
  void TableIndexRgb(uint32_t index, double rgb[3]) const;
  int water_grid_cols() const { return grid_cols_; }
  int water_grid_rows() const { return grid_rows_; }

  const cv::Mat &mask() const { return mask_; }
  const ChannelGains &gains() const { return gains_; }
  int table_builds() const { return table_builds_; }

  // White-balanced HSV of block (bx, by), as the table sees it (for calibration).
  Hsv BalancedHsv(const ColorSource &src, int bx, int by) const;
  // Balanced HSV of every block whose top-left pixel is in the rectangle (frame pixels,
  // clipped to the frame). Appends to out.
  void SampleRegion(const ColorSource &src, int x, int y, int w, int h,
                    std::vector<Hsv> *out) const;
  // Balanced HSV of every `step`-th block (in both directions) outside the region: the
  // fins' surroundings, for calibration. Appends to out.
  void SampleOutside(const ColorSource &src, int x, int y, int w, int h, int step,
                     std::vector<Hsv> *out) const;

 private:
  void BuildTable(const YuvEncoding &enc, const HsvBox &box, const FinColourModel *fins,
                  const VeilingLight &veil, double min_transmission);
  void ApplyWaterCell(int cell);
  void SampleWaterRow(const ColorSource &src, int by, bool have_indices);

  int width_ = 0, height_ = 0;
  cv::Mat mask_;
  std::vector<uint32_t> row_indices_;  // one row of blocks' table indices
  ChannelGains gains_;
  bool have_gains_ = false;
  std::vector<uint8_t> base_table_;  // the colour test alone
  std::vector<uint8_t> table_;       // base_table_ without the water colours
  std::vector<uint8_t> water_ = std::vector<uint8_t>(WaterModel::kCells, 0);
  std::vector<uint16_t> water_grid_;
  std::vector<uint32_t> grid_indices_;
  int grid_cols_ = 0, grid_rows_ = 0;
  bool table_valid_ = false;
  HsvBox table_box_;
  const FinColourModel *table_fins_ = nullptr;
  uint32_t table_fins_generation_ = 0;
  YuvEncoding table_encoding_;
  VeilingLight table_veil_;
  double table_min_transmission_ = 1.0;
  ChannelGains table_gains_;
  int table_builds_ = 0;
};

}  // namespace divertrack
