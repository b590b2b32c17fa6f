// Where inside a gait candidate the kick is: the cells are coarse (the paper's quarter-frame
// subwindows, half a cell apart), so a candidate's cell centre can miss a close diver's fins
// by half a cell. Fine tiles of the same frames, each tested at the candidate's fitted
// frequency, put the candidate on the pixels that actually oscillate.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/box.h"
#include "common/luma_source.h"

namespace divertrack {

class KickLocalizer {
 public:
  KickLocalizer() = default;
  // Tiles of tile_width x tile_height pixels over the frame, a window of `window` frames
  // weighted as GaitDetector weights it (causal exponential of decay_seconds; 0 = flat).
  KickLocalizer(int frame_width, int frame_height, int tile_width, int tile_height, int window,
                double decay_seconds);
  // Bytes such a localizer allocates per tile, times its tiles: known before it is built.
  static size_t BytesNeeded(int frame_width, int frame_height, int tile_width, int tile_height,
                            int window);

  bool empty() const { return columns_ == 0; }
  void Reset();
  // Adds one frame's tile means (every second row is read: the tiles are many rows tall).
  void Push(const LumaSource &frame);
  // The centre of the oscillation at `frequency` (Hz, frames `sample_rate` apart) among the
  // tiles whose centres lie in `region`: the centroid of the tiles holding at least half of
  // the strongest tile's power there. *concentration, when given, is the strongest tile's
  // power over the region's median tile power: a kick is compact (a few tiles oscillate
  // against a quiet surround, tens to thousands), while caustics, shimmer and a flickering
  // floor spread incoherent in-band power over every tile (the strongest of n such tiles
  // holds about log2(n) times the median: 5 to 10). False when the window is not full or
  // nothing oscillates, and the outputs are left alone.
  bool Locate(const Box &region, double frequency, double sample_rate, double *x, double *y,
              double *concentration = nullptr);

 private:
  double TilePower(int tile) const;

  int frame_width_ = 0, frame_height_ = 0;
  int tile_width_ = 0, tile_height_ = 0;
  int columns_ = 0, rows_ = 0, window_ = 0;
  double decay_seconds_ = 0.0;
  // Mirrored ring per tile (as GaitDetector's): the window, oldest first, is contiguous.
  std::vector<float> rings_;
  int write_ = 0;
  int64_t count_ = 0;
  std::vector<uint32_t> column_sums_;  // per pixel column of the current tile row
  std::vector<uint8_t> luma_row_;
  std::vector<double> power_;
  std::vector<double> cosine_, sine_;  // the probe frequency over the window
  std::vector<double> weights_;
  std::vector<int> tiles_;
  std::vector<double> region_power_;  // the region's tile powers, for their median
};

}  // namespace divertrack
