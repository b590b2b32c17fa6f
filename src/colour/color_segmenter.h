// Colour segmentation: which 2x2 blocks of a frame fall in an HSV box after white balance.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

#include "colour/gray_world.h"
#include "colour/hsv_box.h"
#include "common/color_source.h"

namespace divertrack {

// The classification is one table look-up per 2x2 block: Y (mean of the block's four luma
// samples) and the block's Cb, Cr, quantised to 5, 6 and 6 bits, index a 128 KiB table that
// holds the HSV test with the white-balance gains folded in. No per-pixel RGB or HSV
// conversion is done; 4:2:0 chroma is used at its own resolution. RGB frames are reduced to
// the same blocks and mapped to full-range BT.601 Y'CbCr to use the same kind of table.
// The table is rebuilt when the box, the encoding or the gains change (gains by more than
// kGainTolerance, so noise in the gray-world estimate does not rebuild it every frame).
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
  // Classifies every block into mask(): 255 inside the box, 0 outside.
  void Classify(const ColorSource &src, const HsvBox &box);

  const cv::Mat &mask() const { return mask_; }
  const ChannelGains &gains() const { return gains_; }
  int table_builds() const { return table_builds_; }

  // White-balanced HSV of block (bx, by), as the table sees it (for calibration).
  Hsv BalancedHsv(const ColorSource &src, int bx, int by) const;
  // Balanced HSV of every block whose top-left pixel is in the rectangle (frame pixels,
  // clipped to the frame). Appends to out.
  void SampleRegion(const ColorSource &src, int x, int y, int w, int h,
                    std::vector<Hsv> *out) const;

 private:
  void BuildTable(const YuvEncoding &enc, const HsvBox &box);

  int width_ = 0, height_ = 0;
  cv::Mat mask_;
  std::vector<uint32_t> row_indices_;  // one row of blocks' table indices
  ChannelGains gains_;
  bool have_gains_ = false;
  std::vector<uint8_t> table_;
  bool table_valid_ = false;
  HsvBox table_box_;
  YuvEncoding table_encoding_;
  ChannelGains table_gains_;
  int table_builds_ = 0;
};

}  // namespace divertrack
