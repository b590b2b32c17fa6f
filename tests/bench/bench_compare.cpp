// Speed, side by side (`meson test --benchmark --suite compare`; docs/performance.md): our
// trackers' cores and elements against the memory-bandwidth floor, OpenCV's MOSSE, KCF and
// CSRT and gst-plugins-bad's motioncells, on the same decoded frames held in memory
// (divertestsrc and vtest.avi at 720x480 and 1920x1080), interleaved, median of repeated
// passes, all on one thread; then how the cost scales, several streams at once, the chain's
// latency per frame and its memory over a long stream.
//   bench_compare --out DIR [--fetch SCRIPT --data-dir DIR] [--passes N] [--quick]
//                 [--opencv-default-threads]
// Writes DIR/performance.md (the measured part of docs/performance.md), DIR/compare.json and
// DIR/figures/performance.png; scripts/bench-compare.sh publishes them into docs/.
#include <glib/gstdio.h>
#include <gst/gst.h>
#include <opencv2/core.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <thread>

#include "compare/frame_set.h"
#include "compare/latency.h"
#include "compare/measure_set.h"
#include "compare/memory_growth.h"
#include "compare/multi_stream.h"
#include "compare/pipeline_run.h"
#include "compare/report.h"
#include "compare/scaling.h"
#include "fetch_vtest.h"

using namespace compare;

namespace {

struct Options {
  std::string out, fetch, data_dir;
  int passes = 5;
  bool quick = false;  // fewer frames and passes: checks the program, not the machine
  // OpenCV keeps its own thread count (its trackers then use every core): our elements make
  // no per-frame call into its thread pool, so their figures should not move.
  bool opencv_default_threads = false;
};

// The first frame's walker in vtest.avi (768x576: x 638-686, y 238-324), drawn by hand, as
// fractions of the frame.
const cv::Rect2d kVtestWalker(638.0 / 768, 238.0 / 576, 48.0 / 768, 86.0 / 576);

// motioncells (1.22) forwards the segment event before the caps on its src pad, and GStreamer
// warns about it for every pipeline built; counted and said once instead.
int g_misordering_warnings = 0;
void FilterWarnings(const gchar *domain, GLogLevelFlags level, const gchar *message,
                    gpointer data) {
  if (message && std::strstr(message, "Sticky event misordering") &&
      std::strstr(message, "got 'segment' before 'caps'")) {
    ++g_misordering_warnings;
    return;
  }
  g_log_default_handler(domain, level, message, data);
}

// Seconds since the start, for the progress lines.
double Elapsed(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string LoadAverage() {
  std::ifstream f("/proc/loadavg");
  double a = 0, b = 0, c = 0;
  f >> a >> b >> c;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f %.2f %.2f", a, b, c);
  return buf;
}

std::string CpuModel() {
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("model name", 0) == 0)
      return line.substr(line.find(':') + 2);
  return "unknown CPU";
}

bool Parse(int argc, char **argv, Options *o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (a == "--out")
      o->out = next();
    else if (a == "--fetch")
      o->fetch = next();
    else if (a == "--data-dir")
      o->data_dir = next();
    else if (a == "--passes")
      o->passes = std::atoi(next().c_str());
    else if (a == "--quick")
      o->quick = true;
    else if (a == "--opencv-default-threads")
      o->opencv_default_threads = true;
    else
      return false;
  }
  return !o->out.empty() && o->passes > 0;
}

}  // namespace

int main(int argc, char **argv) {
  gst_init(&argc, &argv);
  Options o;
  if (!Parse(argc, argv, &o)) {
    std::fprintf(stderr,
                 "usage: bench_compare --out DIR [--fetch SCRIPT --data-dir DIR] [--passes N] "
                 "[--quick] [--opencv-default-threads]\n");
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  g_log_set_handler("GStreamer", G_LOG_LEVEL_WARNING, FilterWarnings, nullptr);
  // One thread everywhere: OpenCV's trackers would otherwise use its pool.
  if (!o.opencv_default_threads)
    cv::setNumThreads(1);
  Report report;
  report.machine.cpu = CpuModel();
  report.machine.cores = int(std::thread::hardware_concurrency());
  report.machine.load_before = LoadAverage();
  report.machine.opencv_threads = cv::getNumThreads();
#ifdef WITH_OPENCV_TRACKERS
  report.opencv_trackers = true;
#endif
  report.motioncells = ElementAvailable("motioncells");

  std::string vtest;
  if (!o.fetch.empty() &&
      !divertrack_test::FetchVtest(o.fetch, o.data_dir, "bench_compare", &vtest))
    vtest.clear();

  const int small_frames = o.quick ? 40 : 120, large_frames = o.quick ? 40 : 60;
  PassPlan plan;
  plan.passes = o.quick ? 2 : o.passes;
  plan.target_seconds = o.quick ? 0.02 : 0.15;
  struct SetSpec {
    bool file;
    int width, height, frames;
  };
  const SetSpec specs[] = {{false, 720, 480, small_frames},
                           {false, 1920, 1080, large_frames},
                           {true, 720, 480, small_frames},
                           {true, 1920, 1080, large_frames}};
  for (const SetSpec &s : specs) {
    if (s.file && vtest.empty())
      continue;
    std::unique_ptr<FrameSet> set =
        s.file ? LoadVideoFile(vtest, s.width, s.height, s.frames, kVtestWalker, true)
               : LoadTestSource(s.width, s.height, s.frames, true);
    if (!set || set->size() < 2) {
      std::fprintf(stderr, "bench_compare: cannot load %s frames at %dx%d\n",
                   s.file ? vtest.c_str() : "divertestsrc", s.width, s.height);
      return 2;
    }
    std::printf(
        "[%4.0f s] %s: %d frames at %.3g fps in memory, trackers start on %dx%d at "
        "%d,%d\n",
        Elapsed(start), set->label().c_str(), set->size(), set->fps, set->init_box.width,
        set->init_box.height, set->init_box.x, set->init_box.y);
    std::fflush(stdout);
    plan.round_to = set->size();
    plan.min_frames = set->size();
    for (Row &r : MeasureSet(*set, plan, report.opencv_trackers, report.motioncells))
      report.rows.push_back(r);

    if (!s.file && s.width == 720) {
      std::printf("[%4.0f s] latency, memory, several streams, cells and window\n", Elapsed(start));
      std::fflush(stdout);
      report.latency = MeasureLatency(*set, o.quick ? 200 : 1000);
      report.memory =
          MeasureMemoryGrowth(*set, o.quick ? std::vector<long>{200, 400, 800}
                                            : std::vector<long>{1000, 4000, 7000, 10000});
      report.multi = MeasureMultiStream(*set, {1, 2, 3, 4}, o.quick ? 120 : 200, o.quick ? 1 : 3);
      PassPlan scale = plan;
      scale.passes = o.quick ? 2 : 5;
      scale.target_seconds = plan.target_seconds / 2;
      scale.min_frames = 4;
      scale.warmup_frames = PipelineWarmup(*set);  // fills the default window
      report.scaling.push_back(ScaleCells(*set, {0.25, 0.125, 0.0625, 0.03125}, scale));
      scale.warmup_frames = long(1.5 * 4 * set->fps);  // fills the longest window below
      report.scaling.push_back(ScaleWindow(*set, {0.5, 1.0, 2.0, 4.0}, scale));
    }
  }
  std::printf("[%4.0f s] frame sizes\n", Elapsed(start));
  std::fflush(stdout);
  PassPlan scale = plan;
  scale.passes = o.quick ? 2 : 5;
  scale.target_seconds = plan.target_seconds / 2;
  scale.min_frames = 4;
  scale.warmup_frames = 60;  // twice the default window
  report.scaling.insert(
      report.scaling.begin(),
      ScaleFrameSize({{320, 240}, {720, 480}, {1280, 720}, {1920, 1080}, {3840, 2160}},
                     o.quick ? 20 : 40, scale));

  report.machine.load_after = LoadAverage();
  report.seconds = Elapsed(start);
  if (g_misordering_warnings)
    std::printf("(%d GStreamer warnings 'segment before caps' from motioncells pipelines)\n",
                g_misordering_warnings);
  g_mkdir_with_parents((o.out + "/figures").c_str(), 0755);
  const std::string md = MeasuredMarkdown(report, "figures/performance.png");
  std::printf("\n%s", md.c_str());
  std::ofstream(o.out + "/performance.md") << md;
  const bool ok = WriteJson(report, o.out + "/compare.json") &&
                  DrawPlot(report, o.out + "/figures/performance.png");
  std::printf("\nwrote %s/performance.md, compare.json, figures/performance.png\n", o.out.c_str());
  return ok ? 0 : 1;
}
