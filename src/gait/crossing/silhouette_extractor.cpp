#include "gait/crossing/silhouette_extractor.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "common/pixel_loops.h"

namespace divertrack {

namespace {

// A block stands out when it is this many robust standard deviations of the frame's block
// contrast from its row's water level, and never for less than kMinContrast grey levels
// (flat synthetic water has almost no noise to scale by).
constexpr double kContrastSigmas = 4.0;
constexpr double kMinContrast = 3.0;
constexpr double kMadToSigma = 1.4826;

}  // namespace

SilhouetteExtractor::SilhouetteExtractor(int frame_width, int frame_height) {
  if (frame_width <= 0 || frame_height <= 0)
    return;
  block_ = std::max(1, frame_width / kColumns);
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
  mask_.create(rows_, columns_, CV_8U);
  column_sums_.resize(static_cast<size_t>(columns_) * block_);
  luma_row_.resize(frame_width);
  median_ = IntegerMedian(255u * static_cast<uint32_t>(block_) * block_);
}

DIVERTRACK_PIXEL_LOOP void SilhouetteExtractor::Downsample(const LumaSource &frame) {
  const int span = columns_ * block_;
  for (int r = 0; r < rows_; ++r) {
    std::fill(column_sums_.begin(), column_sums_.end(), 0u);
    for (int y = r * block_; y < (r + 1) * block_; ++y) {
      const uint8_t *line;
      if (frame.contiguous()) {
        line = frame.row(y);
      } else {
        ExtractLumaRow(frame, y, luma_row_.data());
        line = luma_row_.data();
      }
      // Restrict: a byte pointer may alias anything, which would keep the loop scalar.
      uint32_t *__restrict acc = column_sums_.data();
      const uint8_t *__restrict in = line;
      for (int i = 0; i < span; ++i)
        acc[i] += in[i];
    }
    uint32_t *out = &sums_[static_cast<size_t>(r) * columns_];
    for (int c = 0; c < columns_; ++c) {
      const uint32_t *acc = &column_sums_[static_cast<size_t>(c) * block_];
      uint32_t sum = 0;
      for (int i = 0; i < block_; ++i)
        sum += acc[i];
      out[c] = sum;
    }
  }
}

void SilhouetteExtractor::Threshold() {
  // Each block's contrast against its row's median (the water at that depth), in block sums
  // (grey levels times the block's pixels): exact, so the medians need no selection.
  for (int r = 0; r < rows_; ++r) {
    const uint32_t *row = &sums_[static_cast<size_t>(r) * columns_];
    uint32_t *contrast = &contrasts_[static_cast<size_t>(r) * columns_];
    const uint32_t level = median_(row, columns_);
    for (int c = 0; c < columns_; ++c)
      contrast[c] = row[c] > level ? row[c] - level : level - row[c];
  }
  const int n = columns_ * rows_;
  const double pixels = static_cast<double>(block_) * block_;
  const double sigma = kMadToSigma * median_(contrasts_.data(), n);
  const double limit = std::max(kMinContrast * pixels, kContrastSigmas * sigma);
  for (int r = 0; r < rows_; ++r) {
    const uint32_t *contrast = &contrasts_[static_cast<size_t>(r) * columns_];
    uint8_t *m = mask_.ptr<uint8_t>(r);
    for (int c = 0; c < columns_; ++c)
      m[c] = contrast[c] > limit ? 1 : 0;
  }
}

void SilhouetteExtractor::Describe() {
  const int labels =
      cv::connectedComponentsWithStats(mask_, labels_, stats_, centroids_, 8, CV_32S);
  const int min_blocks =
      std::max(2, static_cast<int>(std::ceil(kMinArea * static_cast<double>(columns_) * rows_)));
  row_sum_.assign(labels, 0.0);
  row_square_.assign(labels, 0.0);
  for (int r = 0; r < rows_; ++r) {
    const int *l = labels_.ptr<int>(r);
    for (int c = 0; c < columns_; ++c)
      if (l[c] > 0) {
        row_sum_[l[c]] += r;
        row_square_[l[c]] += static_cast<double>(r) * r;
      }
  }
  silhouettes_.clear();
  const double frame_blocks = static_cast<double>(columns_) * rows_;
  for (int i = 1; i < labels; ++i) {
    const int *s = stats_.ptr<int>(i);
    const int area = s[cv::CC_STAT_AREA];
    if (area < min_blocks)
      continue;
    Silhouette sil;
    sil.box = {s[cv::CC_STAT_LEFT] * block_, s[cv::CC_STAT_TOP] * block_,
               s[cv::CC_STAT_WIDTH] * block_, s[cv::CC_STAT_HEIGHT] * block_};
    sil.area = area / frame_blocks;
    const double mean = row_sum_[i] / area;
    sil.spread = std::sqrt(std::max(0.0, row_square_[i] / area - mean * mean)) * block_;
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
