// An element's cost inside a real pipeline: appsrc ! <element> ! fakesink against
// appsrc ! fakesink, on the same pre-made frames, interleaved, median of repeated passes.
// Usage: bench_element_pipeline ELEMENT FORMAT WIDTH HEIGHT [FRAMES] [PASSES]
#include <gst/app/gstappsrc.h>
#include <gst/gst.h>
#include <gst/video/video.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace {

// Seconds to push `frames` buffers through the pipeline and see EOS.
double RunOnce(const std::string &launch, const std::vector<GstBuffer *> &pool, int frames,
               double fps) {
  GError *error = nullptr;
  GstElement *pipeline = gst_parse_launch(launch.c_str(), &error);
  if (!pipeline) {
    std::fprintf(stderr, "cannot build '%s': %s\n", launch.c_str(), error ? error->message : "?");
    std::exit(2);
  }
  GstElement *src = gst_bin_get_by_name(GST_BIN(pipeline), "src");
  gst_element_set_state(pipeline, GST_STATE_PLAYING);
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i) {
    GstBuffer *buf = gst_buffer_copy(pool[i % pool.size()]);  // shallow: shares the pixels
    GST_BUFFER_PTS(buf) = GstClockTime(i * GST_SECOND / fps);
    GST_BUFFER_DURATION(buf) = GstClockTime(GST_SECOND / fps);
    gst_app_src_push_buffer(GST_APP_SRC(src), buf);
  }
  gst_app_src_end_of_stream(GST_APP_SRC(src));
  GstBus *bus = gst_element_get_bus(pipeline);
  GstMessage *msg = gst_bus_timed_pop_filtered(bus, GST_CLOCK_TIME_NONE,
                                               GstMessageType(GST_MESSAGE_EOS | GST_MESSAGE_ERROR));
  const auto end = std::chrono::steady_clock::now();
  if (GST_MESSAGE_TYPE(msg) == GST_MESSAGE_ERROR) {
    std::fprintf(stderr, "pipeline error in '%s'\n", launch.c_str());
    std::exit(2);
  }
  gst_message_unref(msg);
  gst_object_unref(bus);
  gst_element_set_state(pipeline, GST_STATE_NULL);
  gst_object_unref(src);
  gst_object_unref(pipeline);
  return std::chrono::duration<double>(end - start).count();
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char **argv) {
  gst_init(&argc, &argv);
  if (argc < 5) {
    std::fprintf(stderr, "usage: %s ELEMENT FORMAT WIDTH HEIGHT [FRAMES] [PASSES]\n", argv[0]);
    return 2;
  }
  const std::string element = argv[1], format = argv[2];
  const int width = std::atoi(argv[3]), height = std::atoi(argv[4]);
  const int frames = argc > 5 ? std::atoi(argv[5]) : 600;
  const int passes = argc > 6 ? std::atoi(argv[6]) : 5;
  const double fps = 30.0;

  GstVideoInfo info;
  gst_video_info_set_format(&info, gst_video_format_from_string(format.c_str()), width, height);
  info.fps_n = 30;
  info.fps_d = 1;
  std::mt19937 rng(1);
  std::vector<GstBuffer *> pool;
  for (int i = 0; i < 8; ++i) {
    GstBuffer *buf = gst_buffer_new_allocate(nullptr, GST_VIDEO_INFO_SIZE(&info), nullptr);
    GstMapInfo map;
    gst_buffer_map(buf, &map, GST_MAP_WRITE);
    for (gsize b = 0; b < map.size; ++b)
      map.data[b] = guint8(rng());
    gst_buffer_unmap(buf, &map);
    pool.push_back(buf);
  }
  gchar *caps = gst_caps_to_string(gst_video_info_to_caps(&info));
  const std::string head = std::string(
                               "appsrc name=src is-live=false format=time block=true "
                               "max-bytes=0 max-buffers=16 caps=\"") +
                           caps + "\" ! ";
  g_free(caps);
  const std::string with = head + element + " ! fakesink sync=false";
  const std::string without = head + "fakesink sync=false";

  RunOnce(with, pool, frames / 4, fps);  // warm-up: plugin loading, first planning
  std::vector<double> t_with, t_without;
  for (int p = 0; p < passes; ++p) {
    t_without.push_back(RunOnce(without, pool, frames, fps));
    t_with.push_back(RunOnce(with, pool, frames, fps));
  }
  const double base = Median(t_without) / frames * 1e9, full = Median(t_with) / frames * 1e9;
  std::printf(
      "%s %s %dx%d: pipeline %.0f ns/frame, without it %.0f ns/frame, element %.0f "
      "ns/frame (%d frames, median of %d passes)\n",
      element.c_str(), format.c_str(), width, height, full, base, full - base, frames, passes);
  for (GstBuffer *b : pool)
    gst_buffer_unref(b);
  return 0;
}
