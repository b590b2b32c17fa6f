#include "latency.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "interleaved.h"
#include "measure_set.h"
#include "pipeline_run.h"

namespace compare {

namespace {

using Clock = std::chrono::steady_clock;

// When each frame passed one pad, by frame number (from the PTS): the wall clock and the
// streaming thread's CPU clock.
struct PadTimes {
  std::vector<Clock::time_point> wall;
  std::vector<double> thread_cpu;
  double fps;
};

GstPadProbeReturn Stamp(GstPad *, GstPadProbeInfo *info, gpointer data) {
  auto *times = static_cast<PadTimes *>(data);
  const GstClockTime pts = GST_BUFFER_PTS(GST_PAD_PROBE_INFO_BUFFER(info));
  const size_t i = size_t(std::llround(double(pts) * times->fps / GST_SECOND));
  if (i < times->wall.size()) {
    times->wall[i] = Clock::now();
    times->thread_cpu[i] = ThreadCpuNs();
  }
  return GST_PAD_PROBE_OK;
}

void Watch(GstElement *pipeline, const char *element, const char *pad_name, PadTimes *times) {
  GstElement *e = gst_bin_get_by_name(GST_BIN(pipeline), element);
  GstPad *pad = gst_element_get_static_pad(e, pad_name);
  gst_pad_add_probe(pad, GST_PAD_PROBE_TYPE_BUFFER, Stamp, times, nullptr);
  gst_object_unref(pad);
  gst_object_unref(e);
}

double Percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, size_t(q * double(v.size())))];
}

struct Paced {
  std::vector<double> push_to_sink, inside, inside_cpu;  // ns per frame
};

// Pushes the warm-up freely, then `frames` frames one at a time. `chain`: the elements named
// chain_in and chain_out are watched.
Paced RunPaced(const FrameSet &set, const std::string &elements, bool chain, int frames) {
  const long warm = PipelineWarmup(set);
  const size_t total = size_t(warm + frames);
  std::vector<Clock::time_point> pushed(total), arrived(total);
  PadTimes in{std::vector<Clock::time_point>(total), std::vector<double>(total), set.fps};
  PadTimes out = in;
  PipelineRun run(set.i420, set.fps, elements, 0);
  run.RecordArrivals(&arrived);
  if (chain) {
    Watch(run.pipeline(), "chain_in", "sink", &in);
    Watch(run.pipeline(), "chain_out", "src", &out);
  }
  run.Push(warm);
  run.Drain();
  Paced p;
  for (size_t i = size_t(warm); i < total; ++i) {
    pushed[i] = Clock::now();
    run.Push(1);
    run.Drain();
    p.push_to_sink.push_back(Nanoseconds(pushed[i], arrived[i]));
    if (chain) {
      p.inside.push_back(Nanoseconds(in.wall[i], out.wall[i]));
      p.inside_cpu.push_back(out.thread_cpu[i] - in.thread_cpu[i]);
    }
  }
  run.Finish();
  return p;
}

}  // namespace

Latency MeasureLatency(const FrameSet &set, int frames) {
  const Paced base = RunPaced(set, "", false, frames);
  const Paced chain = RunPaced(
      set, "fouriergait name=chain_in ! colorblob ! diverfuse name=chain_out", true, frames);
  Latency l;
  l.frames = frames;
  l.chain_median = Median(chain.inside);
  l.chain_p99 = Percentile(chain.inside, 0.99);
  l.chain_max = *std::max_element(chain.inside.begin(), chain.inside.end());
  l.chain_cpu_median = Median(chain.inside_cpu);
  l.chain_cpu_p99 = Percentile(chain.inside_cpu, 0.99);
  l.push_to_sink_median = Median(chain.push_to_sink);
  l.push_to_sink_p99 = Percentile(chain.push_to_sink, 0.99);
  l.baseline_median = Median(base.push_to_sink);
  l.baseline_p99 = Percentile(base.push_to_sink, 0.99);
  return l;
}

}  // namespace compare
