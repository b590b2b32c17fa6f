#include "measure_set.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "core_runner.h"
#include "pipeline_run.h"
#ifdef WITH_OPENCV_TRACKERS
#include "opencv_trackers.h"
#endif

namespace compare {

namespace {

constexpr unsigned kGait = GST_DIVER_META_SECTION_GAIT;
constexpr unsigned kBlobs = GST_DIVER_META_SECTION_BLOBS;
constexpr unsigned kTrack = GST_DIVER_META_SECTION_TRACK;

// An element measured in a pipeline against a baseline pipeline (empty: appsrc ! fakesink).
struct ElementMethod {
  const char *name, *reads, *elements;
  unsigned sections;  // the meta sections every frame must leave with
  const char *baseline;
  unsigned baseline_sections;
  enum Frames { kPlain, kAnalysed, kRgb } frames;
};

// motioncells analyses one frame in k and passes the others on untouched, k growing with
// the rate (MotionCells::performDetectionMotionCells: 1 up to 5 fps, 2 up to 10, ... 6 up
// to 30, every frame above); its cost is per frame pushed, like everyone else's.
std::string MotionCellsNote(double fps) {
  const int k = fps < 1 ? 0 : fps <= 30 ? int(std::ceil(fps / 5)) : 0;
  return k > 1 ? "analyses 1 frame in " + std::to_string(k) + " at this rate (its design)" : "";
}

struct PendingRow {
  Row row;
  std::vector<Cost> with, without;  // pipeline rows, per pass (the first: the warm-up)
};

double MedianCpu(const std::vector<Cost> &costs) {
  std::vector<double> v;
  for (size_t i = 1; i < costs.size(); ++i)  // not the warm-up
    v.push_back(costs[i].cpu_ns);
  return Median(v);
}

}  // namespace

long PipelineWarmup(const FrameSet &set) {
  return long(std::ceil(1.5 * set.fps));
}

Cost ElementCost(const FrameSeries &series, const FrameSet &set, const std::string &elements,
                 unsigned sections, const std::string &baseline, unsigned baseline_sections,
                 long frames, Cost *with, Cost *without) {
  const long warm = PipelineWarmup(set);
  auto run = [&](const std::string &e, unsigned s) {
    PipelineRun r(series, set.fps, e, s);
    r.ExpectFrom(warm);
    r.Push(warm);
    r.Drain();
    const Cost c = r.Timed(frames);
    r.Finish();
    return c;
  };
  *without = run(baseline, baseline_sections);
  *with = run(elements, sections);
  return *with - *without;
}

ChainSettings SettingsFor(const FrameSet &set) {
  ChainSettings s;
  s.gait.sample_rate = set.fps;  // fouriergait takes it from the caps
  return s;
}

void RecordAnalysedFrames(const FrameSet &set, FrameSeries *out) {
  out->SetInfo(set.i420.info());
  PipelineRun run(set.i420, set.fps, "fouriergait ! colorblob", kBlobs);
  const long warm = PipelineWarmup(set);
  run.KeepFrom(warm, out);
  run.Push(warm + set.size());
  run.Finish();
}

std::vector<Row> MeasureSet(const FrameSet &set, const PassPlan &plan, bool opencv_trackers,
                            bool motioncells) {
  const ChainSettings settings = SettingsFor(set);
  const std::vector<FrameFindings> findings = RecordFindings(set, settings);
  FrameSeries analysed;
  RecordAnalysedFrames(set, &analysed);
  std::vector<std::unique_ptr<CoreRunner>> runners;
  std::vector<Method> methods;
  std::vector<PendingRow> pending;
  auto add = [&](const std::string &name, Kind kind, const char *reads,
                 std::function<Cost(long)> run, long frames = 0) {
    methods.push_back({name, std::move(run), frames});
    PendingRow p;
    p.row.set = set.label();
    p.row.method = name;
    p.row.kind = kind;
    p.row.reads = reads;
    pending.push_back(std::move(p));
  };

  for (CorePath path :
       {CorePath::kLumaFloor, CorePath::kYuvFloor, CorePath::kGait, CorePath::kGaitNoCrossing,
        CorePath::kColor, CorePath::kFuse, CorePath::kChain}) {
    runners.push_back(std::make_unique<CoreRunner>(path, set, settings, &findings));
    CoreRunner *r = runners.back().get();
    const bool floor = path == CorePath::kLumaFloor || path == CorePath::kYuvFloor;
    add(CorePathName(path), floor ? Kind::kFloor : Kind::kCore, CorePathReads(path),
        [r](long frames) { return r->Run(frames); });
  }

  const ElementMethod elements[] = {
      {"fouriergait element", "Y", "fouriergait", kGait, "", 0, ElementMethod::kPlain},
      {"colorblob element", "YUV", "colorblob", kBlobs, "", 0, ElementMethod::kPlain},
      // On frames that already carry fouriergait's and colorblob's meta, as diverfuse gets
      // them: its own cost is a few microseconds, lost in the noise of a difference of two
      // whole chains.
      {"diverfuse element", "meta", "diverfuse", kGait | kBlobs | kTrack, "", kGait | kBlobs,
       ElementMethod::kAnalysed},
      {"fused chain element", "YUV", kFusedChain, kGait | kBlobs | kTrack, "", 0,
       ElementMethod::kPlain},
      // motioncells does not negotiate straight after appsrc (its sink event handler
      // bypasses GstBaseTransform's); a videoconvert in passthrough in front makes it.
      {"motioncells element", "RGB", "videoconvert ! motioncells display=false", 0, "videoconvert",
       0, ElementMethod::kRgb},
  };
  for (const ElementMethod &e : elements) {
    const bool ours = e.frames != ElementMethod::kRgb;
    if (!ours && !motioncells)
      continue;
    const size_t index = pending.size();
    const FrameSeries &series = e.frames == ElementMethod::kPlain
                                    ? set.i420
                                    : (e.frames == ElementMethod::kAnalysed ? analysed : set.rgb);
    add(e.name, ours ? Kind::kElement : Kind::kGstOpenCv, e.reads,
        [&set, &series, &pending, e, index](long frames) {
          PendingRow &p = pending[index];
          p.with.emplace_back();
          p.without.emplace_back();
          return ElementCost(series, set, e.elements, e.sections, e.baseline, e.baseline_sections,
                             frames, &p.with.back(), &p.without.back());
        });
    if (!ours)
      pending[index].row.note = MotionCellsNote(set.fps);
  }

#ifdef WITH_OPENCV_TRACKERS
  std::vector<std::unique_ptr<OpenCvTrackerRun>> trackers;
  if (opencv_trackers) {
    // The passes (and the warm-up) together update on every stored frame once.
    const long updates = std::max<long>(1, (set.size() - 1) / (plan.passes + 1));
    for (OpenCvTracker t : kOpenCvTrackers) {
      trackers.push_back(std::make_unique<OpenCvTrackerRun>(t, set.bgr, set.init_box));
      OpenCvTrackerRun *run = trackers.back().get();
      add(
          OpenCvTrackerName(t), Kind::kOpenCv, "BGR", [run](long n) { return run->Run(n); },
          updates);
    }
  }
#else
  (void)opencv_trackers;
#endif

  const std::vector<Stats> stats = RunInterleaved(methods, plan);
  std::vector<Row> rows;
  for (size_t i = 0; i < pending.size(); ++i) {
    Row r = pending[i].row;
    r.stats = stats[i];
    if (pending[i].with.size() > 1) {
      r.with_ns = MedianCpu(pending[i].with);
      r.without_ns = MedianCpu(pending[i].without);
    }
    rows.push_back(r);
  }
#ifdef WITH_OPENCV_TRACKERS
  for (size_t t = 0; t < trackers.size(); ++t) {
    Row &r = rows[rows.size() - trackers.size() + t];
    r.note = "target reported found in " + std::to_string(trackers[t]->found()) + "/" +
             std::to_string(trackers[t]->updates()) + " updates";
  }
#endif
  return rows;
}

}  // namespace compare
