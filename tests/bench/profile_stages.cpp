// Instructions per frame of each stage of the fused chain's core (docs/performance.md, "Where
// the time goes"), counted by callgrind: scripts/profile-stages.sh runs
//   valgrind --tool=callgrind --instr-atstart=no profile_stages [WIDTH HEIGHT [FRAMES]]
// and tabulates the stages. divertestsrc's default dive scene is rendered first, the chain
// runs over enough frames to fill the gait window and the crossing stage's history
// (uncounted), then over FRAMES more with callgrind's instrumentation on.
#include <gst/gst.h>
#include <valgrind/callgrind.h>

#include <cstdio>
#include <cstdlib>

#include "compare/core_chain.h"
#include "compare/frame_loop.h"
#include "compare/frame_set.h"

int main(int argc, char **argv) {
  gst_init(&argc, &argv);
  const int width = argc > 2 ? std::atoi(argv[1]) : 720;
  const int height = argc > 2 ? std::atoi(argv[2]) : 480;
  const int frames = argc > 3 ? std::atoi(argv[3]) : 100;
  constexpr int kWarmUp = 120;  // the gait window (1 s) and the crossing stage's (3 s) at 30 fps
  if (argc == 2 || width <= 0 || height <= 0 || frames <= 0) {
    std::fprintf(stderr, "usage: profile_stages [WIDTH HEIGHT [FRAMES]]\n");
    return 2;
  }
  const auto set = compare::LoadTestSource(width, height, kWarmUp + frames, false);
  if (!set || set->size() < kWarmUp + frames) {
    std::fprintf(stderr, "profile_stages: divertestsrc gave no frames (GST_PLUGIN_PATH?)\n");
    return 1;
  }
  const compare::CoreViews views = compare::ViewsOf(*set);
  compare::CoreChain chain(width, height, compare::ChainSettings());
  for (int i = 0; i < kWarmUp; ++i)
    chain.Frame(views.luma[size_t(i)], views.color[size_t(i)], i / set->fps);
  CALLGRIND_START_INSTRUMENTATION;
  for (int i = kWarmUp; i < kWarmUp + frames; ++i)
    chain.Frame(views.luma[size_t(i)], views.color[size_t(i)], i / set->fps);
  CALLGRIND_STOP_INSTRUMENTATION;
  std::printf("profile_stages: %dx%d, %d frames counted\n", width, height, frames);
  return 0;
}
