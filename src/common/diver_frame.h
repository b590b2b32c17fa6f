// What the elements know about one video frame, in plain C++: the content of a GstDiverMeta
// (gait candidates and grid, colour blobs, the fused track, the scene's truth), which the
// plugins convert to and from the meta in one place (plugins/diverframe.h).
#pragma once

#include <cstdint>
#include <vector>

#include "common/box.h"

namespace divertrack {

enum class GaitKind { kCell, kCrossing };
enum class TrackState { kSearching, kTracking, kCoasting, kLost };
enum class TrackSource { kFused, kGait, kColor };  // which evidence supports the track

// The names DESIGN.md gives them: "cell" | "crossing"; "searching" | "tracking" | "coasting"
// | "lost"; "fused" | "gait" | "color".
const char *GaitKindName(GaitKind kind);
const char *TrackStateName(TrackState state);
const char *TrackSourceName(TrackSource source);

struct GaitCandidate {
  int column = 0, row = 0;  // the grid cell at the peak (a crossing swimmer's: at its centre)
  Box box;                  // a cell-sized box centred on the energy-weighted peak position, or
                            // a crossing swimmer's silhouette
  double score = 0.0;       // 0..1
  double frequency = 0.0;   // dominant frequency in the band, Hz, from a least-squares fit
  double energy = 0.0;      // band power, grey levels squared (A^2/2 for a sinusoid of amplitude A)
  GaitKind kind = GaitKind::kCell;
};

// The cell lattice, in (fractional) pixels of the frame.
struct GaitGrid {
  int columns = 0, rows = 0;
  double origin_x = 0.0, origin_y = 0.0, step_x = 0.0, step_y = 0.0;
  double cell_width = 0.0, cell_height = 0.0;
};

struct FrameBlob {
  Box box;
  double cx = 0.0, cy = 0.0;  // centroid
  unsigned area = 0;          // pixels
  uint8_t r = 0, g = 0, b = 0;
};

struct TrackOutput {
  TrackState state = TrackState::kSearching;
  Box box;
  double cx = 0.0, cy = 0.0;  // pixels
  double vx = 0.0, vy = 0.0;  // pixels per second
  double confidence = 0.0;    // 0..1, see diverfuse's documentation
  TrackSource source = TrackSource::kFused;
  unsigned id = 0;  // new for every confirmed track, 0 before the first
  // A position worth acting on: tracking, or coasting on a recent one.
  bool valid() const { return state == TrackState::kTracking || state == TrackState::kCoasting; }
};

// Ground truth of a synthetic scene.
// Where something is in a synthetic dive's world: x east and y north of the first frame's
// camera (which looks north), depth below the surface (m), heading from north towards east.
struct WorldPose {
  double x = 0.0, y = 0.0, depth = 0.0, heading = 0.0;
};

struct FrameTruth {
  bool visible = false;    // some part of the diver is inside the frame (not behind a rock)
  bool kicking = false;    // the fins oscillate in this frame
  Box diver;               // the visible diver, fins included
  Box fins;                // both fins (empty when no fin is in the frame)
  bool has_poses = false;  // the poses and distance below are set
  bool vehicle = false;    // the camera rides a simulated vehicle
  WorldPose camera, diver_pose;
  double distance = 0.0;   // m, camera to the diver's hips along the camera's heading
  bool has_buddy = false;  // a second diver, the buddy, is in the scene
  bool buddy_visible = false;
  Box buddy;
  WorldPose buddy_pose;
};

// One frame's sections. The pointers borrow the meta's arrays: valid while the buffer is.
struct DiverFrame {
  bool has_gait = false, has_blobs = false, has_track = false, has_truth = false;

  std::vector<GaitCandidate> gait;     // best first
  GaitGrid grid;                       // columns == 0 when none was set
  const float *grid_scores = nullptr;  // columns x rows, row-major, or null
  const float *spectrum = nullptr;     // the best cell's amplitude per bin from DC, or null
  int spectrum_bins = 0;
  double spectrum_bin_hz = 0.0;

  std::vector<FrameBlob> blobs;   // best first
  const uint8_t *mask = nullptr;  // the colour mask, whole frame at its own resolution
  int mask_width = 0, mask_height = 0;
  long mask_stride = 0;

  TrackOutput track;                // the followed diver's (the first of `tracks`)
  std::vector<TrackOutput> tracks;  // every diver's, in the meta's order
  FrameTruth truth;

  // Empties every section, keeping the vectors' capacity.
  void Clear();
};

}  // namespace divertrack
