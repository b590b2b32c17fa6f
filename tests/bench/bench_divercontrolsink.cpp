// The sink's render path per buffer, through GstHarness: meta in, PID, JSON line to /dev/null,
// a UDP datagram to 127.0.0.1, a diver-control message on a bus. Prints ns per buffer.
#include <gst/check/gstharness.h>
#include <gst/gst.h>

#include <cstdio>
#include <cstring>

#include "gstdivermeta.h"

static double run(const char *protocol, gboolean messages, int n, bool outputs = true) {
  GstElement *sink = gst_element_factory_make("divercontrolsink", NULL);
  GstBus *bus = gst_bus_new();
  gst_element_set_bus(sink, bus);
  gst_util_set_object_arg(G_OBJECT(sink), "protocol", protocol);
  g_object_set(sink, "post-messages", messages, "timeout", 0, NULL);
  if (outputs)
    g_object_set(sink, "location", "/dev/null", "udp-host", "127.0.0.1", "udp-port", 9, NULL);
  GstHarness *h = gst_harness_new_with_element(sink, "sink", NULL);
  gst_harness_set_src_caps_str(h, "video/x-raw,format=I420,width=720,height=480,framerate=30/1");
  GstBuffer *proto = gst_buffer_new_allocate(NULL, 16, NULL);
  GstDiverMeta *meta = gst_buffer_add_diver_meta(proto);
  gst_diver_meta_begin_gait(meta);
  for (int i = 0; i < 5; ++i) {
    GstDiverGaitCandidate c = {};
    c.box = {100 * i, 50, 180, 120};
    c.score = 0.8 - 0.1 * i;
    c.frequency = 1.5;
    gst_diver_meta_add_gait_candidate(meta, &c);
  }
  gst_diver_meta_begin_blobs(meta);
  for (int i = 0; i < 8; ++i) {
    GstDiverBlob b = {};
    b.box = {40 * i, 200, 30, 20};
    b.area = 500 - i;
    gst_diver_meta_add_blob(meta, &b);
  }
  GstDiverTrack t = {};
  t.state = GST_DIVER_TRACK_STATE_TRACKING;
  t.box = {300, 180, 90, 70};
  t.cx = 345.5;
  t.cy = 215.25;
  t.confidence = 0.93;
  t.id = 1;
  gst_diver_meta_set_track(meta, &t);

  gint64 total = 0;
  for (int i = 0; i < n; ++i) {
    GstBuffer *buf = gst_buffer_copy(proto);  // outside the timing: upstream's cost
    GST_BUFFER_PTS(buf) = i * GST_SECOND / 30;
    const gint64 t0 = g_get_monotonic_time();
    gst_harness_push(h, buf);
    total += g_get_monotonic_time() - t0;
    if ((i & 255) == 0)
      gst_bus_set_flushing(bus, TRUE), gst_bus_set_flushing(bus, FALSE);
  }
  gst_buffer_unref(proto);
  gst_harness_teardown(h);
  gst_bus_set_flushing(bus, TRUE);
  gst_object_unref(bus);
  return 1000.0 * double(total) / n;
}

int main(int argc, char **argv) {
  gst_init(&argc, &argv);
  const int n = argc > 1 ? atoi(argv[1]) : 20000;
  run("json", TRUE, 1000);  // warm up
  std::printf("divercontrolsink push->return, %d buffers, 5 gait + 8 blobs + track:\n", n);
  std::printf("  json,    with messages: %8.0f ns/buffer\n", run("json", TRUE, n));
  std::printf("  json,    no messages:   %8.0f ns/buffer\n", run("json", FALSE, n));
  std::printf("  mavlink, with messages: %8.0f ns/buffer\n", run("mavlink", TRUE, n));
  std::printf("  mavlink, no messages:   %8.0f ns/buffer\n", run("mavlink", FALSE, n));
  std::printf("  no file, no UDP, no messages: %8.0f ns/buffer\n", run("json", FALSE, n, false));
  return 0;
}
