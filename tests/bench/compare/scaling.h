// How the cost grows: with the frame size (the floor, each core and the chain), with the
// number of gait cells and with the window length (fouriergait's core and the chain).
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "core_chain.h"
#include "frame_set.h"
#include "interleaved.h"
#include "results.h"

namespace compare {

// divertestsrc frames at each size, `frames` of them (I420 only).
ScalingTable ScaleFrameSize(const std::vector<std::pair<int, int>> &sizes, int frames,
                            const PassPlan &plan);
// Cells of these fractions of the frame (50% overlap), on `set`.
ScalingTable ScaleCells(const FrameSet &set, const std::vector<double> &fractions,
                        const PassPlan &plan);
// Temporal windows of these lengths in seconds, on `set`.
ScalingTable ScaleWindow(const FrameSet &set, const std::vector<double> &seconds,
                         const PassPlan &plan);

}  // namespace compare
