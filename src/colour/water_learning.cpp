#include "colour/water_learning.h"

namespace divertrack {

void LearnWater(const ColorSegmenter &segmenter, const std::vector<Blob> &fins,
                std::vector<Box> *fin_boxes, WaterModel *water) {
  fin_boxes->clear();
  for (const Blob &b : fins)
    fin_boxes->push_back(b.box);
  water->Update(segmenter.water_grid(), segmenter.water_grid_cols(), segmenter.water_grid_rows(),
                ColorSegmenter::kWaterGridStep, ColorSegmenter::water_grid_offset(), *fin_boxes,
                WaterModelParams());
}

}  // namespace divertrack
