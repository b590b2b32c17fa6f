#include "gait/fourier_tracker.h"

#include <algorithm>
#include <cmath>

namespace divertrack {

namespace {
// The concentration (KickLocalizer::Locate) at which a candidate keeps half its score, about
// that of an incoherent in-band field (the strongest of a region's 144 tiles, at the
// defaults, 5 to 10 times their median): caustics, a flickering floor and shimmer lose half
// their score or more, a compact kick little (the footage's divers: median 17 to 530 per
// clip; their floors' and fields': 3 to 12).
constexpr double kIncoherentConcentration = 5.0;

// Best first; the order of equal scores kept.
void SortBestFirst(std::vector<GaitCandidate> *candidates) {
  std::stable_sort(
      candidates->begin(), candidates->end(),
      [](const GaitCandidate &a, const GaitCandidate &b) { return a.score > b.score; });
}

// Drops the candidates from `first` on that score below the threshold.
void DropBelowThreshold(std::vector<GaitCandidate> *candidates, size_t first, double threshold) {
  candidates->erase(std::remove_if(candidates->begin() + first, candidates->end(),
                                   [&](const GaitCandidate &c) {
                                     return c.score < threshold || !(c.score > 0.0);
                                   }),
                    candidates->end());
}
}  // namespace

int CellExtent(int frame_extent, int pixels, double fraction) {
  const int extent = pixels > 0 ? pixels : static_cast<int>(std::lround(frame_extent * fraction));
  return (extent >= kMinCellSize && extent <= frame_extent) ? extent : 0;
}

size_t CellMemoryBytes(const CellGrid &grid, const GaitParams &params) {
  if (grid.empty())
    return 0;
  const int window = GaitDetector::WindowFrames(params);
  const int tile_width = grid.cell_width() / FourierTracker::kTilesPerCell;
  const int tile_height = grid.cell_height() / FourierTracker::kTilesPerCell;
  // Per cell besides the detector: its mean, the sampler's accumulator, a reserved candidate.
  const size_t per_cell = sizeof(float) + sizeof(double) + sizeof(GaitCandidate);
  return GaitDetector::BytesNeeded(grid.size(), params) +
         KickLocalizer::BytesNeeded(grid.frame_width(), grid.frame_height(), tile_width,
                                    tile_height, window) +
         static_cast<size_t>(grid.size()) * per_cell;
}

CellGrid BudgetedGrid(int frame_width, int frame_height, int cell_width, int cell_height,
                      double overlap, const GaitParams &params, size_t budget) {
  if (cell_width <= 0 || cell_height <= 0)
    return CellGrid();
  // Grow the longer side a pixel at a time, the shorter in proportion: the memory falls as
  // the cells (and so their steps) grow.
  const bool wide = cell_width >= cell_height;
  const int longer = wide ? cell_width : cell_height, shorter = wide ? cell_height : cell_width;
  for (int l = longer; l <= (wide ? frame_width : frame_height); ++l) {
    const int s = static_cast<int>(std::lround(static_cast<double>(shorter) * l / longer));
    const int w = wide ? l : s, h = wide ? s : l;
    if (h > frame_height || w > frame_width)
      break;
    const CellGrid grid(frame_width, frame_height, w, h, overlap);
    if (!grid.empty() && CellMemoryBytes(grid, params) <= budget)
      return grid;
  }
  return CellGrid();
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

  // The window sets the cells' memory too: new params may need other cells.
  const int cw = CellExtent(frame_width, layout.cell_width, layout.cell_fraction);
  const int ch = CellExtent(frame_height, layout.cell_height, layout.cell_fraction);
  const CellGrid grid =
      BudgetedGrid(frame_width, frame_height, cw, ch, layout.overlap, params, kCellMemoryBudget);
  if (!geometry_same || grid != grid_) {
    frame_width_ = frame_width;
    frame_height_ = frame_height;
    layout_ = layout;
    grid_ = grid;
    sampler_ = grid_.empty() ? nullptr : std::make_unique<CellSampler>(grid_);
    localizer_ = KickLocalizer();
    means_.assign(grid_.size(), 0.0f);
  }
  detector_ = sampler_ ? std::make_unique<GaitDetector>(grid_, params) : nullptr;
  candidates_.clear();
  candidates_.reserve(grid_.size() + SilhouetteTracks::kMaxTracks);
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
  candidates_.clear();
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
  const std::vector<GaitCandidate> &cells = detector_->result().candidates;
  candidates_.assign(cells.begin(), cells.end());
  Localize(selection);
  crossing_.Update();
  AddCrossings(selection);
  return true;
}

void FourierTracker::AddCrossings(const GaitSelection &selection) {
  std::vector<GaitCandidate> &candidates = candidates_;
  const size_t cells = candidates.size();
  crossing_.Detect(grid_, &candidates);
  if (candidates.size() == cells)
    return;
  DropBelowThreshold(&candidates, cells, selection.threshold);
  SortBestFirst(&candidates);
  if (candidates.size() > static_cast<size_t>(std::max(selection.max_candidates, 0)))
    candidates.resize(std::max(selection.max_candidates, 0));
}

void FourierTracker::Localize(const GaitSelection &selection) {
  const double sample_rate = detector_->result().sample_rate;
  const int cw = grid_.cell_width(), ch = grid_.cell_height();
  for (GaitCandidate &cand : candidates_) {
    // The candidate's box and half a cell around it: the cells its neighbours share.
    const Box region{cand.box.x - cw / 2, cand.box.y - ch / 2, 2 * cw, 2 * ch};
    double x, y, concentration;
    if (!localizer_.Locate(region, cand.frequency, sample_rate, &x, &y, &concentration))
      continue;
    cand.box.x = std::clamp(static_cast<int>(std::lround(x - 0.5 * cw)), 0, frame_width_ - cw);
    cand.box.y = std::clamp(static_cast<int>(std::lround(y - 0.5 * ch)), 0, frame_height_ - ch);
    cand.score *= concentration / (concentration + kIncoherentConcentration);
  }
  // The compact kicks first; what the spread-out fields no longer hold to the threshold goes.
  DropBelowThreshold(&candidates_, 0, selection.threshold);
  SortBestFirst(&candidates_);
}

}  // namespace divertrack
