#include "multi_stream.h"

#include <memory>
#include <thread>

#include "measure_set.h"
#include "pipeline_run.h"

namespace compare {

namespace {

// The cost per frame (all streams' frames together) of n concurrent pipelines: wall clock
// from the first push to the last frame out, CPU time of the whole process over that span.
Cost RunConcurrent(const FrameSet &set, int n, long frames) {
  std::vector<std::unique_ptr<PipelineRun>> runs;
  const long warm = PipelineWarmup(set);
  for (int i = 0; i < n; ++i) {
    runs.push_back(
        std::make_unique<PipelineRun>(set.i420, set.fps, kFusedChain, kFusedChainSections));
    runs.back()->Push(warm);
  }
  for (auto &r : runs)
    r->Drain();
  const Stopwatch watch;
  std::vector<std::thread> threads;
  for (auto &r : runs)
    threads.emplace_back([&r, frames] { r->Timed(frames); });
  for (auto &t : threads)
    t.join();
  const Cost cost = watch.PerFrame(n * frames);
  for (auto &r : runs)
    r->Finish();
  return cost;
}

}  // namespace

std::vector<MultiStream> MeasureMultiStream(const FrameSet &set, const std::vector<int> &streams,
                                            long frames_per_stream, int passes) {
  std::vector<Method> methods;
  for (int n : streams)
    methods.push_back({std::to_string(n) + " streams",
                       [&set, n](long frames) { return RunConcurrent(set, n, frames); },
                       frames_per_stream});
  PassPlan plan;
  plan.passes = passes;
  const std::vector<Stats> stats = RunInterleaved(methods, plan);
  std::vector<MultiStream> out;
  for (size_t i = 0; i < streams.size(); ++i) {
    MultiStream m;
    m.streams = streams[i];
    m.frames_per_stream = frames_per_stream;
    m.total_fps = 1e9 / stats[i].wall_median_ns;
    m.per_stream_fps = m.total_fps / streams[i];
    m.cpu_ns_per_frame = stats[i].median_ns;
    out.push_back(m);
  }
  return out;
}

}  // namespace compare
