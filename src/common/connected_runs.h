// The 8-connected components of a binary image, found by runs: each row's runs of set pixels
// are joined to the runs of the row above that touch them (union-find over runs). The cost
// follows the runs, not the pixels, so a mostly empty mask (a few silhouettes on open water)
// costs little more than one scan for set bytes, and nothing is run on other threads (OpenCV's
// labelling hands a small mask to its thread pool).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace divertrack {

struct PixelRun {
  int row = 0, begin = 0, end = 0;  // pixels [begin, end) of the row
  int component = 0;                // index into ConnectedRuns::components()
};

struct RunComponent {
  int area = 0;  // pixels
  int left = 0, top = 0, width = 0, height = 0;
  double column_sum = 0.0;                 // of the pixels' columns
  double row_sum = 0.0, row_square = 0.0;  // of the pixels' rows, and of their squares
};

class ConnectedRuns {
 public:
  // Labels the non-zero bytes of a rows x columns image, `stride` bytes apart row to row.
  // Components come in the order OpenCV 4.6's default 8-way labelling (block-based, 2x2
  // blocks) numbers them: by the first band of two rows they appear in, then by the first
  // 2x2 block of that band; so code that breaks ties by label sees the same order.
  // Allocates only when an image holds more runs than any before.
  void Label(const uint8_t *data, int rows, int columns, std::ptrdiff_t stride);

  const std::vector<RunComponent> &components() const { return components_; }
  // Every run, row by row, left to right.
  const std::vector<PixelRun> &runs() const { return runs_; }

 private:
  int Find(int run);

  std::vector<PixelRun> runs_;
  std::vector<int> parent_;           // per run: union-find over runs
  std::vector<int64_t> first_block_;  // per root: the (band, block column) it starts at
  std::vector<int> roots_;            // the roots, sorted into component order
  std::vector<int> component_of_;     // per root: its component
  std::vector<RunComponent> components_;
};

}  // namespace divertrack
