// divertestsrc's renderer (src/scene/dive_scene): ns per RGB frame from the fixed camera and
// from a camera on the moving vehicle (vehicle=true), which renders the floor afresh each
// frame. Arguments: width, height, posed (0 or 1). The reef scenario (rocks, sponges, plant).
#include <benchmark/benchmark.h>

#include "scene/dive_scene.h"

namespace {

void BM_DiveSceneRgb(benchmark::State &state) {
  const int w = int(state.range(0)), h = int(state.range(1));
  divertrack::SceneConfig config = divertrack::ScenarioConfig(divertrack::Scenario::kReef);
  config.seed = 3;
  divertrack::DiveScene scene;
  scene.Configure(config, w, h, 30, 1);
  if (state.range(2) != 0)
    scene.SetCameraPose(divertrack::Vec3{0.1, 0.0, 0.2}, 0.05);
  int64_t frame = 0;
  for (auto _ : state) {
    const cv::Mat &rgb = scene.RenderRgb(frame++, nullptr);
    benchmark::DoNotOptimize(rgb.data);
  }
}
BENCHMARK(BM_DiveSceneRgb)
    ->Args({320, 240, 0})
    ->Args({320, 240, 1})
    ->Args({720, 480, 0})
    ->Args({720, 480, 1})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
