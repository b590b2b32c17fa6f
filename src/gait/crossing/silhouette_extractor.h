// The things that stand out of the water: a coarse luma image compared with each row's water
// level, cut into connected silhouettes (a side-on diver, a fish, a rock, a snow flake).
// Underwater the background is mostly water whose brightness changes with depth, i.e. with
// the row; a per-row median follows that gradient where one global level would not.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "common/box.h"
#include "common/connected_runs.h"
#include "common/luma_source.h"

namespace divertrack {

struct Silhouette {
  Box box;              // frame pixels
  double area = 0.0;    // fraction of the frame
  double spread = 0.0;  // standard deviation of its rows, frame pixels: the outline's height
};

class SilhouetteExtractor {
 public:
  // About this many coarse columns whatever the frame size (4x4-pixel blocks at 720x480).
  static constexpr int kColumns = 180;
  // Smaller silhouettes are ignored (snow, noise): a fraction of the frame.
  static constexpr double kMinArea = 0.0009;

  SilhouetteExtractor() = default;
  SilhouetteExtractor(int frame_width, int frame_height);

  bool empty() const { return columns_ == 0; }
  int block() const { return block_; }
  // The silhouettes of one frame, largest first. Allocates only when a frame holds more
  // silhouettes, or more runs of standing-out blocks, than any before.
  const std::vector<Silhouette> &Extract(const LumaSource &frame);

 private:
  void Downsample(const LumaSource &frame);
  void Threshold();
  void Describe();

  int frame_width_ = 0, frame_height_ = 0;
  int block_ = 0, columns_ = 0, rows_ = 0;
  std::vector<uint32_t> sums_;       // per block: the sum of its pixels, row-major
  std::vector<uint32_t> contrasts_;  // per block: |sum - its row's median sum|
  std::vector<uint32_t> levels_;     // per row: its median sum, the water's level
  uint32_t median_contrast_ = 0;     // the frame's median contrast (the last one measured)
  double block_pixels_ = 0.0;        // pixels in a block
  uint32_t floor_contrast_ = 0;      // the largest median contrast whose limit is the floor
  cv::Mat mask_;                     // CV_8U: 1 where a block stands out of its row's water
  ConnectedRuns components_;
  std::vector<uint16_t> column_sums_;  // per pixel column: the sum over the block's rows
  std::vector<uint8_t> luma_row_;
  std::vector<Silhouette> silhouettes_;
};

}  // namespace divertrack
