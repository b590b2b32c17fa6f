// One path through the core (a floor read, an analyser, or the whole chain) bound to its
// frames and its own state, ready to be timed pass after pass.
#pragma once

#include <vector>

#include "core_chain.h"
#include "frame_loop.h"
#include "frame_set.h"

namespace compare {

// kGaitNoCrossing: fouriergait's core with its crossing stage off, so the stage's own cost
// is the difference from kGait.
enum class CorePath { kLumaFloor, kYuvFloor, kGait, kGaitNoCrossing, kColor, kFuse, kChain };

const char *CorePathName(CorePath path);
// What the path reads of each frame: Y, YUV or meta (diverfuse reads the analysers' findings).
const char *CorePathReads(CorePath path);

class CoreRunner {
 public:
  // replay: what the analysers found on each stored frame, needed by kFuse only.
  CoreRunner(CorePath path, const FrameSet &set, const ChainSettings &settings,
             const std::vector<FrameFindings> *replay = nullptr);

  // Runs `frames` frames; the cost per frame.
  Cost Run(long frames);
  const CoreChain &chain() const { return chain_; }

 private:
  CorePath path_;
  CoreViews views_;
  CoreChain chain_;
  FrameLoop loop_;
  const std::vector<FrameFindings> *replay_;
};

// What the analysers find on each stored frame in steady state (the second cycle through).
std::vector<FrameFindings> RecordFindings(const FrameSet &set, const ChainSettings &settings);

}  // namespace compare
