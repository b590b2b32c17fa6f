// The memory-bandwidth floor: one read of every byte a tracker must look at, with no work
// on it beyond a sum (so the reads cannot be optimised away).
#pragma once

#include <cstdint>

#include "common/color_source.h"
#include "common/luma_source.h"

namespace compare {

// Sum of the luma plane's bytes.
uint64_t SumLuma(const divertrack::LumaSource &luma);
// Sum of the Y plane's and both 4:2:0 chroma planes' bytes.
uint64_t SumYuv420(const divertrack::ColorSource &color);

}  // namespace compare
