// From a colour mask to blobs: morphological clean-up, connected components with stats,
// filtering by size and fill, ranking, mean colour.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

#include "common/box.h"
#include "common/color_source.h"
#include "common/connected_runs.h"
#include "common/rect_morphology.h"

namespace divertrack {

struct BlobParams {
  int open_size = 3;         // square structuring element side in mask pixels; 0 or 1: off
  int close_size = 3;        // applied after the opening
  double min_area = 0.0005;  // fraction of the frame area
  double max_area = 0.5;
  double min_fill = 0.25;  // blob area / box area: ellipses fill pi/4, thin streaks little
  // The longest side of a blob's box, as a fraction of the frame's width: more than a
  // diver's fins span at the closest plausible distance (kMaxFinExtent); 0: no limit.
  double max_extent = 0.0;
  int max_blobs = 8;
};

// The largest a diver's fins appear, as a fraction of the frame's width: a fin is ~0.6 m long
// and ~0.2 m wide, the pair side by side ~0.5 m across, so no blob of fin pixels spans more
// than ~0.6 m. The closest plausible distance is 1 m (a diver filling the view is not
// followed, and no closer did any footage put the fins), and the narrowest plausible
// horizontal field of view in water is 50 degrees (a camera in a flat port: ~67 degrees in
// air, divided down by water's refraction), where 1 m away the frame spans
// 2 tan(25 deg) = 0.93 m: 0.6 / 0.93 = 0.64 of the frame's width. Wider lenses make fins
// smaller, so the bound holds for them.
constexpr double kFinLength = 0.6, kMinFinDistance = 1.0, kMinFieldOfViewDeg = 50.0;
double MaxFinExtent();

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
  cv::Mat cleaned_, region_, scratch_;
  RectMorphologyFilter morphology_;
  ConnectedRuns components_;
  std::vector<int> order_;
};

}  // namespace divertrack
