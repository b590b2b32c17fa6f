#include "core_runner.h"

#include <cstdio>
#include <cstdlib>

#include "memory_floor.h"

namespace compare {

namespace {
// Keeps the floor's sums alive so the reads are not optimised away.
volatile uint64_t g_floor_sink;

ChainSettings SettingsFor(CorePath path, ChainSettings settings) {
  if (path == CorePath::kGaitNoCrossing)
    settings.crossing.enabled = false;
  return settings;
}
}  // namespace

const char *CorePathName(CorePath path) {
  switch (path) {
    case CorePath::kLumaFloor:
      return "floor: luma read";
    case CorePath::kYuvFloor:
      return "floor: luma+chroma read";
    case CorePath::kGait:
      return "fouriergait core";
    case CorePath::kGaitNoCrossing:
      return "fouriergait core, crossing off";
    case CorePath::kColor:
      return "colorblob core";
    case CorePath::kFuse:
      return "diverfuse core";
    case CorePath::kChain:
      return "fused chain core";
  }
  return "?";
}

const char *CorePathReads(CorePath path) {
  switch (path) {
    case CorePath::kLumaFloor:
    case CorePath::kGait:
    case CorePath::kGaitNoCrossing:
      return "Y";
    case CorePath::kFuse:
      return "meta";
    default:
      return "YUV";
  }
}

CoreRunner::CoreRunner(CorePath path, const FrameSet &set, const ChainSettings &settings,
                       const std::vector<FrameFindings> *replay)
    : path_(path),
      views_(ViewsOf(set)),
      chain_(set.width, set.height, SettingsFor(path, settings)),
      loop_(set),
      replay_(replay) {
  if (path == CorePath::kFuse && (!replay || int(replay->size()) != set.size())) {
    std::fprintf(stderr, "bench_compare: diverfuse alone needs the findings of every frame\n");
    std::exit(2);
  }
}

Cost CoreRunner::Run(long frames) {
  return loop_.Run(frames, [this](int i, double t) {
    const divertrack::LumaSource &luma = views_.luma[size_t(i)];
    const divertrack::ColorSource &color = views_.color[size_t(i)];
    switch (path_) {
      case CorePath::kLumaFloor:
        g_floor_sink = g_floor_sink + SumLuma(luma);
        break;
      case CorePath::kYuvFloor:
        g_floor_sink = g_floor_sink + SumYuv420(color);
        break;
      case CorePath::kGait:
      case CorePath::kGaitNoCrossing:
        chain_.Gait(luma, t);
        break;
      case CorePath::kColor:
        chain_.Color(color);
        break;
      case CorePath::kFuse:
        chain_.Fuse((*replay_)[size_t(i)], t);
        break;
      case CorePath::kChain:
        chain_.Frame(luma, color, t);
        break;
    }
  });
}

std::vector<FrameFindings> RecordFindings(const FrameSet &set, const ChainSettings &settings) {
  const CoreViews views = ViewsOf(set);
  CoreChain chain(set.width, set.height, settings);
  std::vector<FrameFindings> out(size_t(set.size()));
  const int n = set.size();
  for (long k = 0; k < 2L * n; ++k) {
    const int i = int(k % n);
    chain.Frame(views.luma[size_t(i)], views.color[size_t(i)], double(k) / set.fps);
    if (k >= n)
      out[size_t(i)] = chain.findings();
  }
  return out;
}

}  // namespace compare
