// From a colour mask to blobs: morphological clean-up, connected components with stats,
// filtering by size and fill, ranking, mean colour.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

#include "common/box.h"
#include "common/color_source.h"

namespace divertrack {

struct BlobParams {
  int open_size = 3;         // square structuring element side in mask pixels; 0 or 1: off
  int close_size = 3;        // applied after the opening
  double min_area = 0.0005;  // fraction of the frame area
  double max_area = 0.5;
  double min_fill = 0.25;  // blob area / box area: ellipses fill pi/4, thin streaks little
  int max_blobs = 8;
};

// In frame pixels (the mask's 2x2 blocks mapped back onto the frame).
struct Blob {
  Box box;
  double cx = 0.0, cy = 0.0;  // centroid
  int area = 0;               // pixels (4 per mask block)
  double fill = 0.0;
  uint8_t r = 0, g = 0, b = 0;  // mean colour of the frame's pixels (before white balance)
};

class BlobExtractor {
 public:
  // mask: 0/255, BlockRows(src.height) x BlockColumns(src.width), as ColorSegmenter makes
  // it. Blobs come out largest first, at most params.max_blobs of them.
  void Extract(const cv::Mat &mask, const ColorSource &src, const BlobParams &params,
               std::vector<Blob> *blobs);
  // The mask after opening and closing (what the components were found in).
  const cv::Mat &cleaned() const { return cleaned_; }

 private:
  const cv::Mat &Kernel(int size, cv::Mat *kernel, int *kernel_size);

  cv::Mat cleaned_, region_, scratch_, labels_, stats_, centroids_;
  cv::Mat open_kernel_, close_kernel_;
  int open_kernel_size_ = 0, close_kernel_size_ = 0;
  std::vector<int> order_;
};

}  // namespace divertrack
