// Drives divercontrolsink in MAVLink mode for the node-mavlink cross-check
// (tests/node/check_mavlink.cjs): mavlink_capture PORT JSONFILE.
// Sends 20 buffers (15 tracked at moving positions, 5 lost) to 127.0.0.1:PORT, writing the
// JSON lines to JSONFILE, then stalls for 1.2 s so the failsafe and the heartbeat fire.
#include <gst/check/gstharness.h>
#include <gst/gst.h>

#include <cstdlib>

#include "gstdivermeta.h"

int main(int argc, char **argv) {
  gst_init(&argc, &argv);
  if (argc != 3) {
    g_printerr("usage: %s PORT JSONFILE\n", argv[0]);
    return 2;
  }
  GstElement *sink = gst_element_factory_make("divercontrolsink", NULL);
  if (!sink) {
    g_printerr("divercontrolsink not found\n");
    return 1;
  }
  g_object_set(sink, "protocol", 1, "udp-host", "127.0.0.1", "udp-port", atoi(argv[1]), "location",
               argv[2], "timeout", 300, "target-system", 1, "yaw-ki", 0.5, NULL);
  GstHarness *h = gst_harness_new_with_element(sink, "sink", NULL);
  gst_harness_set_src_caps_str(h, "video/x-raw,format=GRAY8,width=720,height=480,framerate=30/1");
  for (int i = 0; i < 20; ++i) {
    GstBuffer *buf = gst_buffer_new_allocate(NULL, 16, NULL);
    GST_BUFFER_PTS(buf) = i * GST_SECOND / 30;
    GstDiverTrack t = {};
    t.state = i < 15 ? GST_DIVER_TRACK_STATE_TRACKING : GST_DIVER_TRACK_STATE_LOST;
    t.cx = 100 + 40 * i;  // sweeps left to right
    t.cy = 400 - 20 * i;  // and bottom to top
    t.box = {int(t.cx) - 30 - 3 * i, int(t.cy) - 25, 60 + 6 * i, 50 + 8 * i};
    t.confidence = 0.9;
    t.id = 1;
    gst_diver_meta_set_track(gst_buffer_add_diver_meta(buf), &t);
    if (gst_harness_push(h, buf) != GST_FLOW_OK) {
      g_printerr("push failed\n");
      return 1;
    }
    g_usleep(10000);
  }
  g_usleep(1200000);
  gst_harness_teardown(h);
  return 0;
}
