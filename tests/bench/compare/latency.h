// Per-frame latency of the fused chain: frames pushed one at a time (the next only once the
// previous has left), timed at the chain's entry and exit pads and at the sink, against the
// same pipeline without the chain.
#pragma once

#include "frame_set.h"
#include "results.h"

namespace compare {

Latency MeasureLatency(const FrameSet &set, int frames);

}  // namespace compare
