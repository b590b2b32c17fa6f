#include "common/connected_runs.h"

#include <algorithm>
#include <cstring>

namespace divertrack {

namespace {

// The first non-zero byte of [p, end), or end.
const uint8_t *NextSet(const uint8_t *p, const uint8_t *end) {
  // Eight bytes at a time over the empty stretches that fill most masks.
  while (end - p >= 8) {
    uint64_t word;
    std::memcpy(&word, p, 8);
    if (word != 0)
      break;
    p += 8;
  }
  while (p < end && *p == 0)
    ++p;
  return p;
}

const uint8_t *NextClear(const uint8_t *p, const uint8_t *end) {
  while (p < end && *p != 0)
    ++p;
  return p;
}

}  // namespace

int ConnectedRuns::Find(int run) {
  while (parent_[run] != run) {
    parent_[run] = parent_[parent_[run]];  // path halving
    run = parent_[run];
  }
  return run;
}

void ConnectedRuns::Label(const uint8_t *data, int rows, int columns, std::ptrdiff_t stride) {
  runs_.clear();
  parent_.clear();
  components_.clear();
  size_t above_begin = 0, above_end = 0;  // the previous row's runs
  for (int r = 0; r < rows; ++r) {
    const uint8_t *row = data + static_cast<std::ptrdiff_t>(r) * stride;
    const uint8_t *end = row + columns;
    const size_t row_begin = runs_.size();
    size_t above = above_begin;
    for (const uint8_t *p = NextSet(row, end); p < end; p = NextSet(p, end)) {
      const uint8_t *q = NextClear(p, end);
      const int begin = static_cast<int>(p - row), stop = static_cast<int>(q - row);
      const int self = static_cast<int>(runs_.size());
      runs_.push_back({r, begin, stop, 0});
      parent_.push_back(self);
      // 8-connected: a run above touches this one when it reaches [begin - 1, stop].
      while (above < above_end && runs_[above].end < begin)
        ++above;
      // The root is always the set's first run (the lowest index): a run's parent comes
      // before it.
      int root = self;
      for (size_t a = above; a < above_end && runs_[a].begin <= stop; ++a) {
        const int other = Find(static_cast<int>(a));
        if (other < root) {
          parent_[root] = other;
          root = other;
        } else if (other > root) {
          parent_[other] = root;
        }
      }
      // The last run above that touched may touch the next run of this row too.
      while (above < above_end && runs_[above].end <= stop)
        ++above;
      p = q;
    }
    above_begin = row_begin;
    above_end = runs_.size();
  }

  // Number the components as OpenCV does: by the first 2x2 block (two-row band first) that
  // holds one of their pixels. A run's parent precedes it, so in index order each run's
  // parent is already its root after one step.
  const int n = static_cast<int>(runs_.size());
  first_block_.resize(n);
  roots_.clear();
  for (int i = 0; i < n; ++i) {
    const int root = parent_[i] = parent_[parent_[i]];
    const PixelRun &run = runs_[i];
    const int64_t block = static_cast<int64_t>(run.row / 2) * (columns / 2 + 1) + run.begin / 2;
    if (root == i) {
      first_block_[i] = block;
      roots_.push_back(i);
    } else if (block < first_block_[root]) {
      first_block_[root] = block;
    }
  }
  // The roots are in raster order, which the block order changes only where two
  // components start in one band: usually already sorted.
  const auto by_block = [this](int a, int b) { return first_block_[a] < first_block_[b]; };
  if (!std::is_sorted(roots_.begin(), roots_.end(), by_block))
    std::sort(roots_.begin(), roots_.end(), by_block);
  component_of_.resize(n);
  for (size_t k = 0; k < roots_.size(); ++k)
    component_of_[roots_[k]] = static_cast<int>(k);
  components_.assign(roots_.size(), RunComponent());
  for (int i = 0; i < n; ++i) {
    PixelRun &run = runs_[i];
    run.component = component_of_[parent_[i]];
    RunComponent &c = components_[run.component];
    const int length = run.end - run.begin;
    if (c.area == 0) {
      c.left = run.begin;
      c.top = run.row;
      c.width = length;
      c.height = 1;
    } else {
      const int right = std::max(c.left + c.width, run.end);
      c.left = std::min(c.left, run.begin);
      c.width = right - c.left;
      c.height = run.row - c.top + 1;
    }
    c.area += length;
    c.column_sum += 0.5 * length * (run.begin + run.end - 1);
    c.row_sum += static_cast<double>(length) * run.row;
    c.row_square += static_cast<double>(length) * run.row * run.row;
  }
}

}  // namespace divertrack
