// Memory against stream length: the resident set of the process while one fused-chain
// pipeline runs a long stream, read at checkpoints.
#pragma once

#include <vector>

#include "frame_set.h"
#include "results.h"

namespace compare {

// Resident set size of this process in KiB (/proc/self/statm).
long ResidentKiB();

MemoryCheck MeasureMemoryGrowth(const FrameSet &set, const std::vector<long> &checkpoints);

}  // namespace compare
