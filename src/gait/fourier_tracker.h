// The Fourier gait tracker: frames in, kick-band scores and candidates out.
#pragma once

#include <memory>
#include <vector>

#include "common/luma_source.h"
#include "gait/cell_grid.h"
#include "gait/cell_sampler.h"
#include "gait/crossing/crossing_detector.h"
#include "gait/gait_detector.h"
#include "gait/kick_localizer.h"

namespace divertrack {

// Cell geometry: pixels when cell_width/height > 0, else cell_fraction of the frame.
struct CellLayout {
  int cell_width = 0;
  int cell_height = 0;
  double cell_fraction = 0.25;  // the paper: a quarter of the frame in each dimension
  double overlap = 0.5;         // the paper: half a cell

  bool operator==(const CellLayout &o) const {
    return cell_width == o.cell_width && cell_height == o.cell_height &&
           cell_fraction == o.cell_fraction && overlap == o.overlap;
  }
  bool operator!=(const CellLayout &o) const { return !(*this == o); }
};

// Smallest cell that still averages enough pixels to mean something.
constexpr int kMinCellSize = 4;

// Cell size in pixels for a frame, per the layout; 0 when it cannot be at least kMinCellSize.
int CellExtent(int frame_extent, int pixels, double fraction);

class FourierTracker {
 public:
  // Rebuilds what the frame size, layout or params change; keeps the history otherwise.
  // Returns false when no cell fits in the frame (the tracker then produces nothing).
  bool Configure(int frame_width, int frame_height, const CellLayout &layout,
                 const GaitParams &params, const CrossingParams &crossing = CrossingParams());

  void Reset();
  // Samples one frame and advances the analysis; true when result() is new for this frame.
  bool Process(const LumaSource &frame, double time_seconds, const GaitSelection &selection);

  const CellGrid &grid() const { return grid_; }
  const GaitResult &result() const { return detector_->result(); }
  const GaitDetector *detector() const { return detector_.get(); }

 private:
  // Fine tiles per cell side for locating the kick inside a candidate.
  static constexpr int kTilesPerCell = 6;
  void Localize();
  // Rebuilds the crossing stage (its history restarts; the cells' does not).
  void ConfigureCrossing(const GaitParams &params, const CrossingParams &crossing);
  // Adds the crossing swimmers to the cells' candidates, best first.
  void AddCrossings(const GaitSelection &selection);

  int frame_width_ = 0, frame_height_ = 0;
  CellLayout layout_;
  CellGrid grid_;
  std::unique_ptr<CellSampler> sampler_;
  std::unique_ptr<GaitDetector> detector_;
  std::vector<float> means_;
  KickLocalizer localizer_;
  CrossingParams crossing_params_;
  CrossingDetector crossing_;
};

}  // namespace divertrack
