// Running the core over the stored frames: plane views of every frame, made once, and a
// loop that cycles through them with a stream time that continues from pass to pass.
#pragma once

#include <vector>

#include "common/color_source.h"
#include "common/luma_source.h"
#include "frame_set.h"
#include "interleaved.h"

namespace compare {

struct CoreViews {
  std::vector<divertrack::LumaSource> luma;
  std::vector<divertrack::ColorSource> color;
};

// The views the elements build from a mapped frame (plugins/frameaccess.cpp).
CoreViews ViewsOf(const FrameSet &set);

class FrameLoop {
 public:
  explicit FrameLoop(const FrameSet &set) : set_(set) {}
  // Calls fn(stored frame index, stream time) `frames` times; the cost per call.
  template <typename Fn>
  Cost Run(long frames, Fn &&fn) {
    const int n = set_.size();
    const Stopwatch watch;
    for (long k = 0; k < frames; ++k, ++count_)
      fn(int(count_ % n), double(count_) / set_.fps);
    return watch.PerFrame(frames);
  }

 private:
  const FrameSet &set_;
  long count_ = 0;
};

}  // namespace compare
