// The side-by-side measurement on one frame set: the floor, our cores and elements,
// OpenCV's trackers and motioncells, interleaved in the same passes.
#pragma once

#include <vector>

#include "core_chain.h"
#include "frame_set.h"
#include "gstdivermeta.h"
#include "interleaved.h"
#include "results.h"

namespace compare {

// The fused chain as a pipeline runs it, and the meta sections each of its frames leaves with
// from the first one on (the gait section only once the window is full).
inline constexpr const char *kFusedChain = "fouriergait ! colorblob ! diverfuse";
inline constexpr unsigned kFusedChainSections =
    GST_DIVER_META_SECTION_BLOBS | GST_DIVER_META_SECTION_TRACK;

// Frames pushed through a pipeline before its clock starts: a second and a half, so the
// gait window (one second by default) is full and the track has started.
long PipelineWarmup(const FrameSet &set);

// The cost per frame of `elements` in a pipeline: the pipeline with them minus the same
// pipeline with `baseline` (empty: appsrc ! fakesink) in their place, each run on `frames`
// frames after the warm-up. *with / *without get the two pipelines' own costs.
Cost ElementCost(const FrameSeries &series, const FrameSet &set, const std::string &elements,
                 unsigned sections, const std::string &baseline, unsigned baseline_sections,
                 long frames, Cost *with, Cost *without);

// One cycle of the stored frames as fouriergait ! colorblob leaves them (pixels shared, the
// gait and blobs meta attached), in steady state: what diverfuse gets.
void RecordAnalysedFrames(const FrameSet &set, FrameSeries *out);

ChainSettings SettingsFor(const FrameSet &set);

// Every method on `set`, interleaved; rows in table order.
std::vector<Row> MeasureSet(const FrameSet &set, const PassPlan &plan, bool opencv_trackers,
                            bool motioncells);

}  // namespace compare
