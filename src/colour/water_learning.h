// One step of the water model from a classified frame: the background the segmenter sampled,
// away from the blobs taken as fins.
#pragma once

#include <vector>

#include "colour/blob_extractor.h"
#include "colour/color_segmenter.h"
#include "colour/water_model.h"
#include "common/box.h"

namespace divertrack {

// `fin_boxes` is scratch (kept by the caller so that a warm stream allocates nothing).
void LearnWater(const ColorSegmenter &segmenter, const std::vector<Blob> &fins,
                std::vector<Box> *fin_boxes, WaterModel *water);

}  // namespace divertrack
