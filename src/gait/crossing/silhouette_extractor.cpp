#include "gait/crossing/silhouette_extractor.h"

#include <algorithm>
#include <cmath>

#include "common/integer_median.h"
#include "common/pixel_loops.h"

namespace divertrack {

namespace {

// A block stands out when it is this many robust standard deviations of the frame's block
// contrast from its row's water level, and never for less than kMinContrast grey levels
// (flat synthetic water has almost no noise to scale by).
constexpr double kContrastSigmas = 4.0;
constexpr double kMinContrast = 3.0;
constexpr double kMadToSigma = 1.4826;
constexpr int kMaxBlock = 65535 / 255;

// out[c] = the sum of in[c * size .. (c + 1) * size), size = kBlock or, for kBlock 0, block.
// With the size known the compiler vectorises it (a runtime size leaves a short scalar loop
// per block, once most of the downsampling's cost).
template <int kBlock>
inline void SumGroups(const uint16_t *__restrict in, int groups, uint32_t *__restrict out,
                      int block = kBlock) {
  const int size = kBlock > 0 ? kBlock : block;
  for (int c = 0; c < groups; ++c) {
    uint32_t sum = 0;
    for (int i = 0; i < size; ++i)
      sum += in[c * size + i];
    out[c] = sum;
  }
}

// SumGroups with the size known for blocks of up to kBlock pixels (frame widths up to
// 180 (kBlock + 1) - 1), and at run time beyond.
template <int kBlock>
inline void SumGroupsOf(int block, const uint16_t *in, int groups, uint32_t *out) {
  if constexpr (kBlock == 0)
    SumGroups<0>(in, groups, out, block);
  else if (block == kBlock)
    SumGroups<kBlock>(in, groups, out);
  else
    SumGroupsOf<kBlock - 1>(block, in, groups, out);
}
constexpr int kUnrolledBlocks = 10;  // to 1,979 pixels wide: up to 1080p

DIVERTRACK_PIXEL_LOOP void MarkAbove(const uint32_t *values, int n, uint32_t bound, uint8_t *mask) {
  for (int i = 0; i < n; ++i)
    mask[i] = values[i] > bound ? 1 : 0;
}

}  // namespace

SilhouetteExtractor::SilhouetteExtractor(int frame_width, int frame_height) {
  if (frame_width <= 0 || frame_height <= 0)
    return;
  // A block's column sums are 16-bit: at most kMaxBlock rows of 255 (a frame 46,440
  // pixels wide or more gets more columns instead).
  block_ = std::clamp(frame_width / kColumns, 1, kMaxBlock);
  columns_ = frame_width / block_;
  rows_ = frame_height / block_;
  if (columns_ < 8 || rows_ < 8) {
    columns_ = rows_ = 0;
    return;
  }
  frame_width_ = frame_width;
  frame_height_ = frame_height;
  sums_.resize(static_cast<size_t>(columns_) * rows_);
  contrasts_.resize(sums_.size());
  levels_.assign(rows_, 0);
  mask_.create(rows_, columns_, CV_8U);
  column_sums_.resize(static_cast<size_t>(columns_) * block_);
  luma_row_.resize(frame_width);
  block_pixels_ = static_cast<double>(block_) * block_;
  // The largest median contrast whose limit is still the floor, computed as Threshold does.
  floor_contrast_ = 0;
  while (kContrastSigmas * (kMadToSigma * (floor_contrast_ + 1)) <= kMinContrast * block_pixels_)
    ++floor_contrast_;
}

DIVERTRACK_PIXEL_LOOP void SilhouetteExtractor::Downsample(const LumaSource &frame) {
  const int span = columns_ * block_;
  for (int r = 0; r < rows_; ++r) {
    std::fill(column_sums_.begin(), column_sums_.end(), uint16_t{0});
    for (int y = r * block_; y < (r + 1) * block_; ++y) {
      const uint8_t *line;
      if (frame.contiguous()) {
        line = frame.row(y);
      } else {
        ExtractLumaRow(frame, y, luma_row_.data());
        line = luma_row_.data();
      }
      // Restrict: a byte pointer may alias anything, which would keep the loop scalar.
      uint16_t *__restrict acc = column_sums_.data();
      const uint8_t *__restrict in = line;
      for (int i = 0; i < span; ++i)
        acc[i] += in[i];
    }
    uint32_t *out = &sums_[static_cast<size_t>(r) * columns_];
    const uint16_t *acc = column_sums_.data();
    SumGroupsOf<kUnrolledBlocks>(block_, acc, columns_, out);
  }
}

void SilhouetteExtractor::Threshold() {
  // Each block's contrast against its row's median (the water at that depth), in block sums
  // (grey levels times the block's pixels): exact, so the medians need no selection.
  for (int r = 0; r < rows_; ++r) {
    const uint32_t *row = &sums_[static_cast<size_t>(r) * columns_];
    uint32_t *contrast = &contrasts_[static_cast<size_t>(r) * columns_];
    // The row's level a frame ago is a close guess: the water changes slowly.
    const uint32_t level = levels_[r] = IntegerMedian(row, columns_, levels_[r]);
    for (int c = 0; c < columns_; ++c)
      contrast[c] = row[c] > level ? row[c] - level : level - row[c];
  }
  const int n = columns_ * rows_;
  // The noise scale matters only above the floor: when more than half the contrasts are at
  // most floor_contrast_, so is their median, and the limit is the floor (flat, quiet
  // water). Counting is far cheaper than the median.
  const double floor_limit = kMinContrast * block_pixels_;
  double limit = floor_limit;
  if (CountAtMost(contrasts_.data(), n, floor_contrast_) <= n / 2) {
    median_contrast_ = IntegerMedian(contrasts_.data(), n, median_contrast_);
    limit = std::max(floor_limit, kContrastSigmas * (kMadToSigma * median_contrast_));
  }
  // An integer contrast exceeds the limit when it exceeds the limit's integer part.
  const uint32_t bound = static_cast<uint32_t>(std::min(limit, 4294967295.0));
  MarkAbove(contrasts_.data(), n, bound, mask_.ptr<uint8_t>(0));
}

void SilhouetteExtractor::Describe() {
  components_.Label(mask_.ptr<uint8_t>(0), rows_, columns_, mask_.step);
  const int min_blocks =
      std::max(2, static_cast<int>(std::ceil(kMinArea * static_cast<double>(columns_) * rows_)));
  silhouettes_.clear();
  const double frame_blocks = static_cast<double>(columns_) * rows_;
  for (const RunComponent &c : components_.components()) {
    if (c.area < min_blocks)
      continue;
    Silhouette sil;
    sil.box = {c.left * block_, c.top * block_, c.width * block_, c.height * block_};
    sil.area = c.area / frame_blocks;
    const double mean = c.row_sum / c.area;
    sil.spread = std::sqrt(std::max(0.0, c.row_square / c.area - mean * mean)) * block_;
    silhouettes_.push_back(sil);
  }
  std::sort(silhouettes_.begin(), silhouettes_.end(),
            [](const Silhouette &a, const Silhouette &b) { return a.area > b.area; });
}

const std::vector<Silhouette> &SilhouetteExtractor::Extract(const LumaSource &frame) {
  silhouettes_.clear();
  if (empty() || !frame.valid() || frame.width != frame_width_ || frame.height != frame_height_)
    return silhouettes_;
  Downsample(frame);
  Threshold();
  Describe();
  return silhouettes_;
}

}  // namespace divertrack
