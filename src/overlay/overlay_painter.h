// What diveroverlay draws: the track (a circle at the centre, like the paper's Fig. 3
// marker, the box, state and confidence), gait candidates, blobs, the colour mask, the gait
// score grid as a heat map, the best cell's spectrum as an inset (Fig. 4), and the truth.
#pragma once

#include <cstdint>
#include <vector>

#include "common/box.h"
#include "overlay/overlay_canvas.h"

namespace divertrack {

struct OverlayLayers {
  bool track = true;
  bool gait = true;
  bool blobs = true;
  bool mask = false;
  bool heatmap = false;
  bool spectrum = false;
  bool truth = false;
  bool labels = true;
};

// Everything the meta said about this frame, in plain terms.
struct OverlayScene {
  struct Track {
    bool present = false;
    const char *state = "searching";  // searching | tracking | coasting | lost
    const char *source = "fused";
    Box box;
    double cx = 0, cy = 0, confidence = 0;
    unsigned id = 0;
  } track;
  struct Gait {
    Box box;
    double score = 0, frequency = 0;
  };
  std::vector<Gait> gait;
  std::vector<Box> blobs;
  std::vector<std::pair<double, double>> blob_centroids;
  // Heat map: the score grid and its geometry.
  int grid_columns = 0, grid_rows = 0;
  double grid_origin_x = 0, grid_origin_y = 0, grid_step_x = 0, grid_step_y = 0;
  double grid_cell_width = 0, grid_cell_height = 0;
  const float *grid_scores = nullptr;
  // Spectrum inset: amplitude per bin from DC, bin_hz apart.
  const float *spectrum = nullptr;
  int spectrum_bins = 0;
  double spectrum_bin_hz = 0;
  // Colour mask: whole frame at its own resolution.
  const uint8_t *mask = nullptr;
  int mask_width = 0, mask_height = 0;
  long mask_stride = 0;
  // Ground truth.
  bool truth_present = false, truth_visible = false, truth_kicking = false;
  Box truth_diver, truth_fins;

  void Clear();
};

// line_width 0 = scaled with the frame (2 px at 720x480).
void PaintOverlay(Canvas &canvas, const OverlayScene &scene, const OverlayLayers &layers,
                  int line_width);

}  // namespace divertrack
