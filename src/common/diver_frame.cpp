#include "common/diver_frame.h"

namespace divertrack {

const char *GaitKindName(GaitKind kind) {
  return kind == GaitKind::kCrossing ? "crossing" : "cell";
}

const char *TrackStateName(TrackState state) {
  switch (state) {
    case TrackState::kSearching:
      return "searching";
    case TrackState::kTracking:
      return "tracking";
    case TrackState::kCoasting:
      return "coasting";
    case TrackState::kLost:
      break;
  }
  return "lost";
}

const char *TrackSourceName(TrackSource source) {
  switch (source) {
    case TrackSource::kFused:
      break;
    case TrackSource::kGait:
      return "gait";
    case TrackSource::kColor:
      return "color";
  }
  return "fused";
}

void DiverFrame::Clear() {
  has_gait = has_blobs = has_track = has_truth = false;
  gait.clear();
  grid = GaitGrid();
  grid_scores = nullptr;
  spectrum = nullptr;
  spectrum_bins = 0;
  spectrum_bin_hz = 0.0;
  blobs.clear();
  mask = nullptr;
  mask_width = mask_height = 0;
  mask_stride = 0;
  track = TrackOutput();
  tracks.clear();
  truth = FrameTruth();
}

}  // namespace divertrack
