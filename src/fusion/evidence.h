// What the analysers report about one frame, in the fusion's terms.
#pragma once

#include "common/box.h"

namespace divertrack {

struct GaitEvidence {
  Box box;
  double score = 0.0;      // 0..1
  bool crossing = false;   // a swimmer crossing the view (its silhouette), not a cell's kick
  double frequency = 0.0;  // the kick's dominant frequency, Hz (0: not known)
};

struct BlobEvidence {
  Box box;
  double cx = 0.0, cy = 0.0;
  double area = 0.0;  // pixels
};

// What the analysers said about one frame. A section that was not analysed this frame (the
// gait tracker running every Nth frame, or absent from the pipeline) is marked so.
struct FrameEvidence {
  double time = 0.0;  // seconds, monotonic within a stream
  int width = 0, height = 0;
  bool gait_analysed = false;
  const GaitEvidence *gait = nullptr;
  int gait_count = 0;
  bool blobs_analysed = false;
  const BlobEvidence *blobs = nullptr;
  int blob_count = 0;
};

}  // namespace divertrack
