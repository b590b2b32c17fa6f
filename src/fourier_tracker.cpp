#include "fourier_tracker.h"

#include <cmath>

namespace divertrack {

int CellExtent(int frame_extent, int pixels, double fraction) {
  const int extent = pixels > 0 ? pixels : static_cast<int>(std::lround(frame_extent * fraction));
  return (extent >= kMinCellSize && extent <= frame_extent) ? extent : 0;
}

bool FourierTracker::Configure(int frame_width, int frame_height, const CellLayout &layout,
                               const GaitParams &params) {
  const bool geometry_same =
      sampler_ && frame_width == frame_width_ && frame_height == frame_height_ && layout == layout_;
  if (geometry_same && detector_ && detector_->params() == params)
    return true;

  if (!geometry_same) {
    frame_width_ = frame_width;
    frame_height_ = frame_height;
    layout_ = layout;
    const int cw = CellExtent(frame_width, layout.cell_width, layout.cell_fraction);
    const int ch = CellExtent(frame_height, layout.cell_height, layout.cell_fraction);
    grid_ = (cw > 0 && ch > 0) ? CellGrid(frame_width, frame_height, cw, ch, layout.overlap)
                               : CellGrid();
    sampler_ = grid_.empty() ? nullptr : std::make_unique<CellSampler>(grid_);
    means_.assign(grid_.size(), 0.0f);
  }
  detector_ = sampler_ ? std::make_unique<GaitDetector>(grid_, params) : nullptr;
  return detector_ != nullptr;
}

void FourierTracker::Reset() {
  if (detector_)
    detector_->Reset();
}

bool FourierTracker::Process(const LumaSource &frame, double time_seconds,
                             const GaitSelection &selection) {
  if (!detector_ || !frame.valid() || frame.width != frame_width_ || frame.height != frame_height_)
    return false;
  sampler_->Sample(frame, means_.data());
  return detector_->Push(means_.data(), time_seconds, selection);
}

}  // namespace divertrack
