// The lattice of overlapping rectangular subwindows (cells) the gait tracker samples.
#pragma once

#include "common/box.h"

namespace divertrack {

using CellBox = Box;

// Cells of one size, `step` pixels apart, centred in the frame. The paper's default:
// cells of a quarter of the frame with 50% overlap, 7x7 cells on 720x480.
class CellGrid {
 public:
  CellGrid() = default;
  // An empty grid (columns() == 0) when a cell does not fit in the frame.
  CellGrid(int frame_width, int frame_height, int cell_width, int cell_height, double overlap);

  bool empty() const { return columns_ == 0 || rows_ == 0; }
  int columns() const { return columns_; }
  int rows() const { return rows_; }
  int size() const { return columns_ * rows_; }
  int frame_width() const { return frame_width_; }
  int frame_height() const { return frame_height_; }
  int cell_width() const { return cell_width_; }
  int cell_height() const { return cell_height_; }
  int step_x() const { return step_x_; }
  int step_y() const { return step_y_; }
  int origin_x() const { return origin_x_; }
  int origin_y() const { return origin_y_; }

  int index(int column, int row) const { return row * columns_ + column; }
  CellBox cell(int column, int row) const {
    return {origin_x_ + column * step_x_, origin_y_ + row * step_y_, cell_width_, cell_height_};
  }
  CellBox cell(int index) const { return cell(index % columns_, index / columns_); }

  bool operator==(const CellGrid &o) const;
  bool operator!=(const CellGrid &o) const { return !(*this == o); }

 private:
  int frame_width_ = 0, frame_height_ = 0;
  int cell_width_ = 0, cell_height_ = 0;
  int step_x_ = 1, step_y_ = 1;
  int columns_ = 0, rows_ = 0;
  int origin_x_ = 0, origin_y_ = 0;
};

}  // namespace divertrack
