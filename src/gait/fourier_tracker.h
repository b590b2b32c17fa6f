// The Fourier gait tracker: frames in, kick-band scores and candidates out.
#pragma once

#include <cstddef>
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

// Bytes the tracker allocates for a grid's cells at params (the analysis, the kick
// localisation, the sampling), known before anything is allocated. The crossing stage's do
// not depend on the cells.
size_t CellMemoryBytes(const CellGrid &grid, const GaitParams &params);

// What the cells may take. The default cells need 0.26 MiB at 4K, and 31 MiB with the longest
// window (30 s) at 120 fps; a fine lattice (cell-fraction 0.05, overlap 0.75, 3 s) 66 MiB.
// 256 MiB leaves room for such choices and refuses the lattices of every-pixel cells (4x4 px,
// overlap 0.9: 5.8 GiB at 1080p), which analyse nothing finer but exhaust the machine.
constexpr size_t kCellMemoryBudget = size_t(256) << 20;

// The lattice of cell_width x cell_height cells when their memory fits the budget, else that
// of the smallest larger cells of the same aspect and overlap that fit (an empty grid when
// none does).
CellGrid BudgetedGrid(int frame_width, int frame_height, int cell_width, int cell_height,
                      double overlap, const GaitParams &params, size_t budget);

class FourierTracker {
 public:
  // Fine tiles per cell side for locating the kick inside a candidate.
  static constexpr int kTilesPerCell = 6;

  // Rebuilds what the frame size, layout or params change; keeps the history otherwise.
  // Returns false when no cell fits in the frame (the tracker then produces nothing). The
  // cells are those of BudgetedGrid under kCellMemoryBudget: grid() tells their size.
  bool Configure(int frame_width, int frame_height, const CellLayout &layout,
                 const GaitParams &params, const CrossingParams &crossing = CrossingParams());

  void Reset();
  // Samples one frame and advances the analysis; true when candidates() and cells() are new
  // for this frame.
  bool Process(const LumaSource &frame, double time_seconds, const GaitSelection &selection);

  const CellGrid &grid() const { return grid_; }
  // The cells' analysis: scores, spectra, rate. Its own candidates are the cells' before
  // localisation and without the crossing swimmers: the tracker's are candidates().
  const GaitResult &cells() const { return detector_->result(); }
  // The localised cell candidates and the crossing swimmers, best first.
  const std::vector<GaitCandidate> &candidates() const { return candidates_; }
  const GaitDetector *detector() const { return detector_.get(); }

 private:
  // Puts each cell candidate on the pixels that oscillate and weighs its score by how
  // compact the oscillation is there; drops those then below the threshold, best first.
  void Localize(const GaitSelection &selection);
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
  std::vector<GaitCandidate> candidates_;
};

}  // namespace divertrack
