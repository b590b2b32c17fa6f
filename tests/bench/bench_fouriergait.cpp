// fouriergait's core (libdivertrack, no GStreamer) on raw GRAY8 frames: ns per frame with
// the sliding window full, i.e. sampling + detrending + FFTs + scoring on every frame; the
// third argument turns the crossing-swimmer stage on (1, the default) or off (0).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>
#include <vector>

#include "gait/cell_sampler.h"
#include "gait/fourier_tracker.h"

namespace {

constexpr int kFrames = 8;  // distinct frames cycled through, so the cache sees real traffic

void BM_FourierTrackerGray8(benchmark::State &state) {
  const int w = int(state.range(0)), h = int(state.range(1));
  const long stride = (w + 3) & ~3;
  std::mt19937 rng(1);
  std::vector<std::vector<uint8_t>> frames(kFrames, std::vector<uint8_t>(stride * h));
  for (auto &f : frames)
    for (auto &p : f)
      p = uint8_t(rng());

  divertrack::FourierTracker tracker;
  divertrack::CrossingParams crossing;
  crossing.enabled = state.range(2) != 0;
  tracker.Configure(w, h, divertrack::CellLayout(), divertrack::GaitParams(), crossing);
  divertrack::GaitSelection selection;
  divertrack::LumaSource src;
  src.width = w;
  src.height = h;
  src.stride = stride;
  double t = 0.0;
  for (int i = 0; i < 120; ++i, t += 1.0 / 30) {  // fill the windows first (crossing: 3 s)
    src.data = frames[i % kFrames].data();
    tracker.Process(src, t, selection);
  }
  int i = 0;
  for (auto _ : state) {
    src.data = frames[i++ % kFrames].data();
    benchmark::DoNotOptimize(tracker.Process(src, t, selection));
    t += 1.0 / 30;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["ns_per_frame"] = benchmark::Counter(
      double(state.iterations()) * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// The sampler alone: the part that reads every pixel.
void BM_CellSamplerGray8(benchmark::State &state) {
  const int w = int(state.range(0)), h = int(state.range(1));
  std::vector<uint8_t> frame(size_t(w) * h, 100);
  divertrack::CellSampler sampler(divertrack::CellGrid(w, h, w / 4, h / 4, 0.5));
  std::vector<float> means(sampler.grid().size());
  divertrack::LumaSource src;
  src.data = frame.data();
  src.width = w;
  src.height = h;
  src.stride = w;
  for (auto _ : state) {
    sampler.Sample(src, means.data());
    benchmark::DoNotOptimize(means.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["ns_per_frame"] = benchmark::Counter(
      double(state.iterations()) * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(BM_FourierTrackerGray8)
    ->Args({720, 480, 1})
    ->Args({720, 480, 0})
    ->Args({1920, 1080, 1})
    ->Args({1920, 1080, 0})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CellSamplerGray8)->Args({720, 480})->Args({1920, 1080})->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
