// What diveroverlay draws: the track (a circle at the centre, like the paper's Fig. 3
// marker, the box, state and confidence), gait candidates, blobs, the colour mask, the gait
// score grid as a heat map, the best cell's spectrum as an inset (Fig. 4), and the truth.
#pragma once

#include <cstdint>
#include <vector>

#include "common/box.h"
#include "common/diver_frame.h"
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

// line_width 0 = scaled with the frame (2 px at 720x480).
void PaintOverlay(Canvas &canvas, const DiverFrame &frame, const OverlayLayers &layers,
                  int line_width);

}  // namespace divertrack
