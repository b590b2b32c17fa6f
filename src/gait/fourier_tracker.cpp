#include "gait/fourier_tracker.h"

#include <algorithm>
#include <cmath>

namespace divertrack {

int CellExtent(int frame_extent, int pixels, double fraction) {
  const int extent = pixels > 0 ? pixels : static_cast<int>(std::lround(frame_extent * fraction));
  return (extent >= kMinCellSize && extent <= frame_extent) ? extent : 0;
}

bool FourierTracker::Configure(int frame_width, int frame_height, const CellLayout &layout,
                               const GaitParams &params, const CrossingParams &crossing) {
  const bool geometry_same =
      sampler_ && frame_width == frame_width_ && frame_height == frame_height_ && layout == layout_;
  if (geometry_same && detector_ && detector_->params() == params) {
    // Only the crossing stage's settings changed (or nothing): the cells keep their history.
    if (crossing != crossing_params_)
      ConfigureCrossing(params, crossing);
    return true;
  }

  if (!geometry_same) {
    frame_width_ = frame_width;
    frame_height_ = frame_height;
    layout_ = layout;
    const int cw = CellExtent(frame_width, layout.cell_width, layout.cell_fraction);
    const int ch = CellExtent(frame_height, layout.cell_height, layout.cell_fraction);
    grid_ = (cw > 0 && ch > 0) ? CellGrid(frame_width, frame_height, cw, ch, layout.overlap)
                               : CellGrid();
    sampler_ = grid_.empty() ? nullptr : std::make_unique<CellSampler>(grid_);
    localizer_ = KickLocalizer();
    means_.assign(grid_.size(), 0.0f);
  }
  detector_ = sampler_ ? std::make_unique<GaitDetector>(grid_, params) : nullptr;
  if (detector_)
    localizer_ = KickLocalizer(frame_width, frame_height, grid_.cell_width() / kTilesPerCell,
                               grid_.cell_height() / kTilesPerCell, detector_->window_frames(),
                               params.decay_seconds);
  ConfigureCrossing(params, crossing);
  return detector_ != nullptr;
}

void FourierTracker::ConfigureCrossing(const GaitParams &params, const CrossingParams &crossing) {
  crossing_params_ = crossing;
  crossing_ = detector_ ? CrossingDetector(frame_width_, frame_height_, params.sample_rate,
                                           params.min_frequency, params.max_frequency, crossing)
                        : CrossingDetector();
}

void FourierTracker::Reset() {
  if (detector_)
    detector_->Reset();
  localizer_.Reset();
  crossing_.Reset();
}

bool FourierTracker::Process(const LumaSource &frame, double time_seconds,
                             const GaitSelection &selection) {
  if (!detector_ || !frame.valid() || frame.width != frame_width_ || frame.height != frame_height_)
    return false;
  sampler_->Sample(frame, means_.data());
  localizer_.Push(frame);
  crossing_.Push(frame);
  if (!detector_->Push(means_.data(), time_seconds, selection))
    return false;
  Localize();
  AddCrossings(selection);
  return true;
}

void FourierTracker::AddCrossings(const GaitSelection &selection) {
  std::vector<GaitCandidate> &candidates = detector_->mutable_result().candidates;
  const size_t cells = candidates.size();
  crossing_.Detect(grid_, &candidates);
  if (candidates.size() == cells)
    return;
  candidates.erase(
      std::remove_if(candidates.begin() + cells, candidates.end(),
                     [&](const GaitCandidate &c) { return c.score < selection.threshold; }),
      candidates.end());
  std::stable_sort(
      candidates.begin(), candidates.end(),
      [](const GaitCandidate &a, const GaitCandidate &b) { return a.score > b.score; });
  if (candidates.size() > static_cast<size_t>(std::max(selection.max_candidates, 0)))
    candidates.resize(std::max(selection.max_candidates, 0));
}

void FourierTracker::Localize() {
  GaitResult &result = detector_->mutable_result();
  const int cw = grid_.cell_width(), ch = grid_.cell_height();
  for (GaitCandidate &cand : result.candidates) {
    // The candidate's box and half a cell around it: the cells its neighbours share.
    const Box region{cand.box.x - cw / 2, cand.box.y - ch / 2, 2 * cw, 2 * ch};
    double x, y;
    if (!localizer_.Locate(region, cand.frequency, result.sample_rate, &x, &y))
      continue;
    cand.box.x = std::clamp(static_cast<int>(std::lround(x - 0.5 * cw)), 0, frame_width_ - cw);
    cand.box.y = std::clamp(static_cast<int>(std::lround(y - 0.5 * ch)), 0, frame_height_ - ch);
  }
}

}  // namespace divertrack
