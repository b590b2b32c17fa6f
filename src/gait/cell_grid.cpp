#include "gait/cell_grid.h"

#include <algorithm>
#include <cmath>

namespace divertrack {

namespace {

struct Axis {
  int count = 0, step = 1, origin = 0;
};

Axis LayOut(int frame, int cell, double overlap) {
  Axis a;
  if (cell <= 0 || cell > frame)
    return a;
  a.step = std::max(1, static_cast<int>(std::lround(cell * (1.0 - overlap))));
  a.count = (frame - cell) / a.step + 1;
  const int span = (a.count - 1) * a.step + cell;
  a.origin = (frame - span) / 2;  // centre the lattice: leftover pixels split evenly
  return a;
}

}  // namespace

CellGrid::CellGrid(int frame_width, int frame_height, int cell_width, int cell_height,
                   double overlap)
    : frame_width_(frame_width),
      frame_height_(frame_height),
      cell_width_(cell_width),
      cell_height_(cell_height) {
  overlap = std::clamp(overlap, 0.0, 0.95);
  const Axis h = LayOut(frame_width, cell_width, overlap);
  const Axis v = LayOut(frame_height, cell_height, overlap);
  if (h.count == 0 || v.count == 0)
    return;
  columns_ = h.count;
  rows_ = v.count;
  step_x_ = h.step;
  step_y_ = v.step;
  origin_x_ = h.origin;
  origin_y_ = v.origin;
}

bool CellGrid::operator==(const CellGrid &o) const {
  return frame_width_ == o.frame_width_ && frame_height_ == o.frame_height_ &&
         cell_width_ == o.cell_width_ && cell_height_ == o.cell_height_ && step_x_ == o.step_x_ &&
         step_y_ == o.step_y_ && columns_ == o.columns_ && rows_ == o.rows_;
}

}  // namespace divertrack
