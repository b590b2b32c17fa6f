#include "colour/water_model.h"

#include <algorithm>

namespace divertrack {

namespace {

int FloorDiv(int a, int b) {
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}
int CeilDiv(int a, int b) {
  return -FloorDiv(-a, b);
}

}  // namespace

WaterModel::WaterModel() : hist_(kCells, 0.0f), water_(kCells, 0) {}

void WaterModel::Reset() {
  std::fill(hist_.begin(), hist_.end(), 0.0f);
  std::fill(water_.begin(), water_.end(), uint8_t{0});
}

int WaterModel::LargestCell() const {
  const auto top = std::max_element(hist_.begin(), hist_.end());
  return *top > 0.0f ? int(top - hist_.begin()) : -1;
}

void WaterModel::Update(const std::vector<uint16_t> &cells, int cols, int rows, int step,
                        int offset, const std::vector<Box> &fins, const WaterModelParams &params) {
  const size_t points = size_t(cols) * rows;
  if (points == 0 || cells.size() < points)
    return;
  near_fin_.assign(points, 0);  // capacity kept: no allocation once the size is known
  for (const Box &fin : fins) {
    const Box near = fin.Grown(params.exclusion_margin);
    // Grid point i is block b = i * step + offset, whose top-left pixel 2b must lie in
    // [from, to): b >= ceil(from / 2) and b <= floor((to - 1) / 2).
    auto first = [&](int from) { return std::max(0, CeilDiv(CeilDiv(from, 2) - offset, step)); };
    auto last = [&](int to, int n) {
      return std::min(n - 1, FloorDiv(FloorDiv(to - 1, 2) - offset, step));
    };
    const int i0 = first(near.x), i1 = last(near.x + near.width, cols);
    const int j0 = first(near.y), j1 = last(near.y + near.height, rows);
    if (i1 < i0)
      continue;
    for (int j = j0; j <= j1; ++j)
      std::fill(near_fin_.begin() + j * cols + i0, near_fin_.begin() + j * cols + i1 + 1, 1);
  }
  // Near a blob taken as a fin a sample weighs near_fin_weight: the fins stay far below the
  // water's share, yet water that the mask split into fin-sized blobs is still learnt (a blob
  // does not protect its colour for being accepted, only for being rare).
  const float near = float(std::clamp(params.near_fin_weight, 0.0, 1.0));
  size_t near_points = 0;
  for (size_t p = 0; p < points; ++p)
    near_points += near_fin_[p];
  const float total = float(points - near_points) + near * float(near_points);
  if (total <= 0.0f)
    return;
  // Every frame weighs `forgetting`, the first ones too: the histogram grows towards a sum of
  // 1, so a colour needs several frames of a large share to become water. The water, most of
  // the background, gets there first; once it is out of the mask the fins are blobs of
  // their own.
  const float add = float(std::clamp(params.forgetting, 0.0, 1.0));
  const float keep = 1.0f - add;
  if (keep <= 0.0f)
    std::fill(hist_.begin(), hist_.end(), 0.0f);
  // This frame's samples are added divided by `keep`, so one pass both decays and thresholds.
  const float far_weight = add / total / (keep > 0.0f ? keep : 1.0f);
  const float near_weight = far_weight * near;
  for (size_t p = 0; p < points; ++p)
    hist_[cells[p]] += near_fin_[p] ? near_weight : far_weight;
  const float scale = keep > 0.0f ? keep : 1.0f;
  const float threshold = float(params.min_share);
  for (int c = 0; c < kCells; ++c) {
    hist_[c] *= scale;
    water_[c] = hist_[c] >= threshold;
  }
}

}  // namespace divertrack
