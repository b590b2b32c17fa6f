// Several fused-chain pipelines in one process, each fed by its own thread: the aggregate
// frame rate on this machine's cores.
#pragma once

#include <vector>

#include "frame_set.h"
#include "interleaved.h"
#include "results.h"

namespace compare {

std::vector<MultiStream> MeasureMultiStream(const FrameSet &set, const std::vector<int> &streams,
                                            long frames_per_stream, int passes);

}  // namespace compare
