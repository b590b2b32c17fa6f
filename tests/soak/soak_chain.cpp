// Soak: the whole chain over many small frames, checking that it reaches a steady state.
//
//   soak_chain [--frames N] [--width W] [--height H] --out FILE.jsonl
//
// divertestsrc ! queue ! fouriergait ! colorblob ! diverfuse ! diveroverlay !
// divercontrolsink location=FILE, as fast as it runs. The queue puts the scene synthesis on
// its own thread, so the chain's thread does the analysis alone; a probe on fouriergait's
// sink pad, in that thread, reads the thread's CPU time per frame (CPU time, not wall time:
// the machine may be shared) and, every kRssEvery frames, VmRSS from /proc/self/status.
// Element messages are counted and dropped as they are posted (a bus sync handler), so no
// queue of unread messages grows. Asserts, after a warm-up of the first tenth:
//   memory: the largest VmRSS of the last half exceeds the largest of the second tenth by
//           at most kMaxRssGrowth (a leak of a few dozen bytes a frame goes over);
//   time:   the median frame time of the last tenth is at most kMaxDrift times that of the
//           second tenth (anything that grows with the frame count goes over).
#include <gst/gst.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

#include "run_pipeline.h"

namespace {

constexpr int kRssEvery = 500;
constexpr long kMaxRssGrowth = 1024 * 1024;  // bytes
constexpr double kMaxDrift = 1.5;

long ResidentBytes() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmRSS:", 0) == 0)
      return std::atol(line.c_str() + 6) * 1024;  // "VmRSS:   1234 kB"
  return -1;
}

double ThreadCpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

struct Samples {
  int frames = 0;
  double last_cpu = 0.0;
  std::vector<double> frame_cpu;     // per frame, from its arrival to the next one's
  std::vector<long> rss;             // every kRssEvery frames
  std::atomic<guint64> messages{0};  // element messages posted (in any thread)
};

GstPadProbeReturn OnFrame(GstPad *, GstPadProbeInfo *, gpointer data) {
  Samples *s = static_cast<Samples *>(data);
  const double now = ThreadCpuSeconds();
  if (s->frames > 0)
    s->frame_cpu.push_back(now - s->last_cpu);
  s->last_cpu = now;
  if (s->frames % kRssEvery == 0)
    s->rss.push_back(ResidentBytes());
  s->frames++;
  return GST_PAD_PROBE_OK;
}

GstBusSyncReply DropElementMessages(GstBus *, GstMessage *msg, gpointer data) {
  if (GST_MESSAGE_TYPE(msg) != GST_MESSAGE_ELEMENT)
    return GST_BUS_PASS;
  static_cast<Samples *>(data)->messages++;
  gst_message_unref(msg);  // a sync handler that drops a message owns it
  return GST_BUS_DROP;
}

double Median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// Elements [from, to) of v as fractions of its length.
template <typename T>
std::vector<T> Slice(const std::vector<T> &v, double from, double to) {
  return std::vector<T>(v.begin() + long(from * v.size()), v.begin() + long(to * v.size()));
}

struct RecordCounts {
  long lines = 0, with_diver = 0;
};

// JSON lines written, and those with a tracked diver (so the soak went through the track's
// states, not only "searching").
RecordCounts CountRecords(const char *path) {
  std::ifstream f(path);
  RecordCounts c;
  std::string line;
  while (std::getline(f, line)) {
    c.lines++;
    c.with_diver += line.find("\"diver\": {") != std::string::npos;
  }
  return c;
}

}  // namespace

int main(int argc, char **argv) {
  int frames = 100000, width = 96, height = 72;
  const char *out = nullptr;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--frames"))
      frames = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--width"))
      width = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--height"))
      height = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--out"))
      out = argv[i + 1];
  }
  if (!out || frames < 1000) {
    std::fprintf(stderr,
                 "usage: soak_chain [--frames N>=1000] [--width W] [--height H] --out FILE\n");
    return 2;
  }
  gst_init(&argc, &argv);

  // divertestsrc's open-water scene without caustics, snow and fish (they cost the source
  // more than the whole chain costs at this size and are not what is soaked); at 96x72 the
  // track goes through searching, tracking and coasting.
  gchar *description = g_strdup_printf(
      "divertestsrc num-buffers=%d caustics=false snow=false fish=false ! "
      "video/x-raw,format=I420,width=%d,height=%d,framerate=30/1 ! queue ! "
      "fouriergait name=gait ! colorblob ! diverfuse ! diveroverlay show-heatmap=true ! "
      "divercontrolsink sync=false location=\"%s\"",
      frames, width, height, out);
  GError *error = nullptr;
  GstElement *pipeline = gst_parse_launch(description, &error);
  g_free(description);
  if (!pipeline) {
    std::fprintf(stderr, "soak: %s\n", error->message);
    return 1;
  }
  Samples samples;
  samples.frame_cpu.reserve(frames);
  samples.rss.reserve(frames / kRssEvery + 1);
  GstElement *gait = gst_bin_get_by_name(GST_BIN(pipeline), "gait");
  GstPad *sink = gst_element_get_static_pad(gait, "sink");
  gst_pad_add_probe(sink, GST_PAD_PROBE_TYPE_BUFFER, OnFrame, &samples, nullptr);
  gst_object_unref(sink);
  gst_object_unref(gait);
  GstBus *bus = gst_element_get_bus(pipeline);
  gst_bus_set_sync_handler(bus, DropElementMessages, &samples, nullptr);
  gst_object_unref(bus);

  const bool played = divertrack_test::PlayToEos(pipeline, "soak");
  gst_object_unref(pipeline);
  if (!played)
    return 1;

  bool ok = true;
  const RecordCounts records = CountRecords(out);
  std::printf(
      "soak: %d frames of %dx%d, %ld JSON lines (%ld with a diver), %llu element messages\n",
      samples.frames, width, height, records.lines, records.with_diver,
      (unsigned long long)samples.messages.load());
  if (samples.frames != frames || records.lines < frames || records.with_diver == 0 ||
      samples.messages < guint64(frames)) {
    std::fprintf(stderr,
                 "soak: expected %d frames through the chain, a line and messages each, and a "
                 "tracked diver\n",
                 frames);
    return 1;
  }

  const std::vector<long> warm = Slice(samples.rss, 0.1, 0.2), late = Slice(samples.rss, 0.5, 1.0);
  const long warm_max = *std::max_element(warm.begin(), warm.end());
  const long late_max = *std::max_element(late.begin(), late.end());
  std::printf(
      "soak: VmRSS %.1f MiB at the start, %.1f MiB max in the second tenth, %.1f MiB max "
      "in the last half, %.1f MiB at the end (growth %+ld bytes, bound %ld)\n",
      samples.rss.front() / 1048576.0, warm_max / 1048576.0, late_max / 1048576.0,
      samples.rss.back() / 1048576.0, late_max - warm_max, kMaxRssGrowth);
  if (late_max - warm_max > kMaxRssGrowth) {
    std::fprintf(stderr, "soak: resident memory keeps growing after warm-up\n");
    ok = false;
  }

  std::printf("soak: median CPU time per frame by tenth (us):");
  for (int t = 0; t < 10; ++t)
    std::printf(" %.0f", Median(Slice(samples.frame_cpu, t / 10.0, (t + 1) / 10.0)) * 1e6);
  std::printf("\n");
  const double early = Median(Slice(samples.frame_cpu, 0.1, 0.2));
  const double last = Median(Slice(samples.frame_cpu, 0.9, 1.0));
  std::printf(
      "soak: median CPU time per frame %.1f us in the second tenth, %.1f us in the last "
      "tenth (ratio %.2f, bound %.2f)\n",
      early * 1e6, last * 1e6, last / early, kMaxDrift);
  if (last > kMaxDrift * early) {
    std::fprintf(stderr, "soak: per-frame processing time drifts upwards\n");
    ok = false;
  }
  return ok ? 0 : 1;
}
