// The colours of this scene's water (and whatever else fills the background), learnt as the
// stream goes: a histogram of coarse Y'CbCr cells over a grid of the frame's blocks, those
// near the blobs taken as fins weighed down, with exponential forgetting. A cell that holds a
// large share of the background is water-coloured: no fin pixel has that colour.
#pragma once

#include <cstdint>
#include <vector>

#include "common/box.h"

namespace divertrack {

struct WaterModelParams {
  // Weight of the newest frame (1 / time constant in frames: 1/30 is a second at 30 fps):
  // lighting and depth change over seconds, a fin crossing a patch of water in less.
  double forgetting = 1.0 / 30.0;
  // A cell is water-coloured when it holds this share of the background samples. Fins that
  // are sampled (missed by the thresholds, or their blob rejected) stay below it: a fin pair
  // at 3 m covers ~2% of the frame, spread by shading over several cells, and even a flat
  // synthetic fin of 1.5% of the frame puts at most that in one cell. Water, most of the
  // frame, puts several times this in each of its main cells.
  double min_share = 0.02;
  // Blocks in an accepted blob's box grown by this fraction of its size on every side (the
  // fins' shading and blur) weigh near_fin_weight of the others.
  double exclusion_margin = 0.5;
  double near_fin_weight = 0.25;
};

class WaterModel {
 public:
  // Coarse cells: the top 3 bits of Y and 5 of Cb and Cr (the segmenter's table cells, 4 x 2
  // x 2 to a cell). Raw codes, before white balance: the model does not move with the gains.
  static constexpr int kYBits = 3, kCBits = 5;
  static constexpr int kCells = 1 << (kYBits + 2 * kCBits);
  static int Cell(int y, int cb, int cr) {
    return ((y >> (8 - kYBits)) << (2 * kCBits)) | ((cb >> (8 - kCBits)) << kCBits) |
           (cr >> (8 - kCBits));
  }

  WaterModel();
  // Forget everything (a new stream).
  void Reset();
  // One frame: `cells` holds the cell of grid point (i, j) at [j * cols + i], the grid point
  // being the block (i * step + offset, j * step + offset) of the frame; `fins` are the
  // accepted blobs, frame pixels.
  void Update(const std::vector<uint16_t> &cells, int cols, int rows, int step, int offset,
              const std::vector<Box> &fins, const WaterModelParams &params);
  // 1 for the water-coloured cells, 0 for the others.
  const std::vector<uint8_t> &water() const { return water_; }
  // The cell's share of the background (growing from 0 over the first frames).
  double Share(int cell) const { return hist_[cell]; }
  // The cell with the largest share, -1 before any frame.
  int LargestCell() const;

 private:
  std::vector<float> hist_;  // shares of the background, summing to 1 - (1 - forgetting)^frames
  std::vector<uint8_t> water_;
  std::vector<uint8_t> near_fin_;  // per grid point, this frame (scratch)
};

}  // namespace divertrack
