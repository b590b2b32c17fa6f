// colorblob's core per frame: white balance, classification, morphology, components, blobs.
// ns per frame at 720x480 and 1080p, I420 and BGRx, on rendered underwater frames.
#include <benchmark/benchmark.h>

#include <vector>

#include "colour/blob_extractor.h"
#include "colour/color_segmenter.h"
#include "colour/water_learning.h"
#include "colour/water_model.h"
#include "scene_source.h"

using namespace divertrack;
using namespace divertrack_test;

namespace {

WaterScene Scene(int w, int h) {
  // Two fins scaled with the frame, as in a dive clip.
  const double s = w / 720.0;
  return RenderWaterScene(w, h,
                          {Fin(kYellowFin, 200 * s, 160 * s, 50 * s, 30 * s),
                           Fin(kBlueFin, 480 * s, 320 * s, 45 * s, 28 * s)});
}

// The whole per-frame path the element runs, the water model included (steady state: the
// table is built once).
void BM_Frame(benchmark::State &state, SceneFormat fmt, int w, int h) {
  const WaterScene scene = Scene(w, h);
  SceneFrame frame(scene, fmt, 0);
  ColorSegmenter seg;
  BlobExtractor ex;
  std::vector<Blob> blobs;
  blobs.reserve(32);
  const HsvBox box = PresetBox(ColorPreset::kYellow);
  BlobParams params;
  params.max_extent = MaxFinExtent();
  WaterModel water;
  std::vector<Box> fins;
  fins.reserve(32);
  for (auto _ : state) {
    seg.UpdateWhiteBalance(frame.source(), WhiteBalance::kGrayWorld);
    seg.SetWaterColours(water.water());
    seg.Classify(frame.source(), box);
    ex.Extract(seg.mask(), frame.source(), params, &blobs);
    // The water model, as colorblob updates it.
    LearnWater(seg, blobs, &fins, &water);
    benchmark::DoNotOptimize(blobs.data());
  }
  if (blobs.size() != 1)
    state.SkipWithError("expected one yellow blob");
  state.counters["table_builds"] = seg.table_builds();
  state.SetLabel(std::string(SceneFormatName(fmt)) + " " + std::to_string(w) + "x" +
                 std::to_string(h));
}

// Classification alone (white balance + table look-ups), to see where the time goes.
void BM_Classify(benchmark::State &state, SceneFormat fmt, int w, int h) {
  const WaterScene scene = Scene(w, h);
  SceneFrame frame(scene, fmt, 0);
  ColorSegmenter seg;
  const HsvBox box = PresetBox(ColorPreset::kYellow);
  for (auto _ : state) {
    seg.UpdateWhiteBalance(frame.source(), WhiteBalance::kGrayWorld);
    seg.Classify(frame.source(), box);
    benchmark::DoNotOptimize(seg.mask().data);
  }
}

// The cost of a table rebuild (a new box, new gains, a calibration), paid once per change;
// with a veiling light (the black preset's floor of 0.5: up to six tests an entry), paid
// again each time the estimate of the water's colour is published.
void BM_TableRebuild(benchmark::State &state, double min_transmission) {
  const WaterScene scene = Scene(64, 64);
  SceneFrame frame(scene, SceneFormat::kI420, 0);
  ColorSegmenter seg;
  HsvBox a = PresetBox(ColorPreset::kBlack), b = PresetBox(ColorPreset::kBlue);
  VeilingLight veil;
  veil.known = min_transmission < 1.0;
  veil.rgb[0] = 56, veil.rgb[1] = 136, veil.rgb[2] = 168;
  bool flip = false;
  for (auto _ : state) {
    seg.Classify(frame.source(), flip ? a : b, nullptr, veil, min_transmission);
    flip = !flip;
  }
}

}  // namespace

BENCHMARK_CAPTURE(BM_Frame, I420_720x480, SceneFormat::kI420, 720, 480)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Frame, BGRx_720x480, SceneFormat::kBGRx, 720, 480)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Frame, I420_1920x1080, SceneFormat::kI420, 1920, 1080)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Frame, BGRx_1920x1080, SceneFormat::kBGRx, 1920, 1080)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Frame, NV12_1920x1080, SceneFormat::kNV12, 1920, 1080)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Classify, I420_1920x1080, SceneFormat::kI420, 1920, 1080)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Classify, BGRx_1920x1080, SceneFormat::kBGRx, 1920, 1080)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_TableRebuild, as_seen, 1.0)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_TableRebuild, veiled, 0.5)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
