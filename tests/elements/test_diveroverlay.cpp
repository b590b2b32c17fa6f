// diveroverlay through GstHarness: it draws where the meta says, in every format, and
// leaves the rest of the frame alone.
#include <gst/check/gstcheck.h>
#include <gst/check/gstharness.h>
#include <gst/video/video.h>

#include <string>

#include "gstdivermeta.h"

namespace {

constexpr int kW = 320, kH = 240;
constexpr int kCx = 160, kCy = 120;  // the track's centre

GstBuffer *GreyFrameWithTrack(const GstVideoInfo *info, bool with_meta) {
  GstBuffer *buf = gst_buffer_new_allocate(NULL, GST_VIDEO_INFO_SIZE(info), NULL);
  GstVideoFrame frame;
  fail_unless(gst_video_frame_map(&frame, info, buf, GST_MAP_WRITE));
  // Mid grey: Y = 128 with neutral chroma, or R = G = B = 128.
  for (guint p = 0; p < GST_VIDEO_FRAME_N_PLANES(&frame); ++p) {
    guint8 *data = static_cast<guint8 *>(GST_VIDEO_FRAME_PLANE_DATA(&frame, p));
    const gsize bytes = gsize(GST_VIDEO_FRAME_PLANE_STRIDE(&frame, p)) *
                        GST_VIDEO_FRAME_COMP_HEIGHT(&frame, p == 0 ? 0 : 1);
    memset(data, 128, bytes);
  }
  gst_video_frame_unmap(&frame);
  if (with_meta) {
    GstDiverMeta *meta = gst_buffer_add_diver_meta(buf);
    GstDiverTrack t = {};
    t.state = GST_DIVER_TRACK_STATE_TRACKING;
    t.box = {kCx - 40, kCy - 30, 80, 60};
    t.cx = kCx;
    t.cy = kCy;
    t.confidence = 0.9;
    t.id = 1;
    gst_diver_meta_set_track(meta, &t);
  }
  return buf;
}

// Red-ness of the pixel at (x, y): R - G for RGB, V - 128 for YUV.
int Redness(GstBuffer *buf, const GstVideoInfo *info, int x, int y) {
  GstVideoFrame frame;
  fail_unless(gst_video_frame_map(&frame, info, buf, GST_MAP_READ));
  int value;
  if (GST_VIDEO_INFO_IS_RGB(info)) {
    const guint8 *px = static_cast<const guint8 *>(GST_VIDEO_FRAME_PLANE_DATA(&frame, 0)) +
                       y * GST_VIDEO_FRAME_PLANE_STRIDE(&frame, 0) +
                       x * GST_VIDEO_FRAME_COMP_PSTRIDE(&frame, 0);
    value =
        px[GST_VIDEO_FRAME_COMP_POFFSET(&frame, 0)] - px[GST_VIDEO_FRAME_COMP_POFFSET(&frame, 1)];
  } else {
    const guint8 *v = static_cast<const guint8 *>(GST_VIDEO_FRAME_COMP_DATA(&frame, 2)) +
                      (y / 2) * GST_VIDEO_FRAME_COMP_STRIDE(&frame, 2) +
                      (x / 2) * GST_VIDEO_FRAME_COMP_PSTRIDE(&frame, 2);
    value = *v - 128;
  }
  gst_video_frame_unmap(&frame);
  return value;
}

GstBuffer *Draw(const char *format, bool with_meta, const char *props = nullptr) {
  GstHarness *h = gst_harness_new("diveroverlay");
  if (props)
    gst_util_set_object_arg(G_OBJECT(h->element), "show-track", props);
  const std::string caps = std::string("video/x-raw,format=") + format +
                           ",width=" + std::to_string(kW) + ",height=" + std::to_string(kH) +
                           ",framerate=30/1";
  gst_harness_set_src_caps_str(h, caps.c_str());
  GstVideoInfo info;
  gst_video_info_set_format(&info, gst_video_format_from_string(format), kW, kH);
  GstBuffer *out = gst_harness_push_and_pull(h, GreyFrameWithTrack(&info, with_meta));
  gst_harness_teardown(h);
  return out;
}

}  // namespace

GST_START_TEST(test_draws_the_track_in_every_format) {
  for (const char *format : {"I420", "YV12", "NV12", "NV21", "BGRx", "RGBx", "RGB", "ARGB"}) {
    GstVideoInfo info;
    gst_video_info_set_format(&info, gst_video_format_from_string(format), kW, kH);
    GstBuffer *out = Draw(format, true);
    fail_unless(Redness(out, &info, kCx, kCy) > 60, "%s: no red marker at the centre (%d)", format,
                Redness(out, &info, kCx, kCy));
    fail_unless(std::abs(Redness(out, &info, 10, kH - 10)) <= 1, "%s: drew far from the track",
                format);
    gst_buffer_unref(out);
  }
}
GST_END_TEST;

// With two divers in the meta, the other one is drawn too (green, under the followed red).
GST_START_TEST(test_draws_every_divers_track) {
  GstHarness *h = gst_harness_new("diveroverlay");
  gst_harness_set_src_caps_str(h, "video/x-raw,format=RGB,width=320,height=240,framerate=30/1");
  GstVideoInfo info;
  gst_video_info_set_format(&info, GST_VIDEO_FORMAT_RGB, kW, kH);
  GstBuffer *in = GreyFrameWithTrack(&info, true);
  GstDiverTrack t = *gst_diver_meta_get_track(gst_buffer_get_diver_meta(in));
  t.id = 2;
  t.box = {30, 30, 60, 50};
  t.cx = 60;
  t.cy = 55;
  fail_unless(gst_diver_meta_add_track(gst_buffer_get_diver_meta(in), &t));
  GstBuffer *out = gst_harness_push_and_pull(h, in);
  gst_harness_teardown(h);
  GstVideoFrame frame;
  fail_unless(gst_video_frame_map(&frame, &info, out, GST_MAP_READ));
  const guint8 *px = static_cast<const guint8 *>(GST_VIDEO_FRAME_PLANE_DATA(&frame, 0)) +
                     55 * GST_VIDEO_FRAME_PLANE_STRIDE(&frame, 0) + 60 * 3;
  const int greenness = px[1] - px[0];
  gst_video_frame_unmap(&frame);
  fail_unless(greenness > 60, "the other diver's marker is missing (%d)", greenness);
  fail_unless(Redness(out, &info, kCx, kCy) > 60, "the followed diver's marker is missing");
  gst_buffer_unref(out);
}
GST_END_TEST;

GST_START_TEST(test_no_meta_or_layer_off_leaves_pixels) {
  GstVideoInfo info;
  gst_video_info_set_format(&info, GST_VIDEO_FORMAT_BGRx, kW, kH);
  GstBuffer *plain = Draw("BGRx", false);
  fail_unless_equals_int(Redness(plain, &info, kCx, kCy), 0);
  gst_buffer_unref(plain);
  GstBuffer *off = Draw("BGRx", true, "false");
  fail_unless_equals_int(Redness(off, &info, kCx, kCy), 0);
  gst_buffer_unref(off);
}
GST_END_TEST;

GST_START_TEST(test_nothing_to_draw_makes_no_copy) {
  // Behind a tee the buffer is not writable: without meta it must pass as it is.
  GstHarness *h = gst_harness_new("diveroverlay");
  gst_harness_set_src_caps_str(h, "video/x-raw,format=I420,width=320,height=240,framerate=30/1");
  GstVideoInfo info;
  gst_video_info_set_format(&info, GST_VIDEO_FORMAT_I420, kW, kH);
  GstBuffer *in = GreyFrameWithTrack(&info, false);
  GstMemory *mem = gst_buffer_peek_memory(in, 0);
  gst_buffer_ref(in);
  GstBuffer *out = gst_harness_push_and_pull(h, in);
  fail_unless(gst_buffer_peek_memory(out, 0) == mem, "pixels copied with nothing to draw");
  gst_buffer_unref(out);
  gst_buffer_unref(in);
  // With a track it draws (into a copy, since the buffer is shared).
  GstBuffer *with = GreyFrameWithTrack(&info, true);
  gst_buffer_ref(with);
  out = gst_harness_push_and_pull(h, with);
  fail_unless(Redness(out, &info, kCx, kCy) > 60, "no marker after a passthrough buffer");
  fail_unless(Redness(with, &info, kCx, kCy) == 0, "drew into the shared input");
  gst_buffer_unref(out);
  gst_buffer_unref(with);
  gst_harness_teardown(h);
}
GST_END_TEST;

GST_START_TEST(test_properties_round_trip) {
  GstElement *e = gst_element_factory_make("diveroverlay", NULL);
  const char *flags[] = {"show-track",   "show-gait",     "show-blobs", "show-mask",
                         "show-heatmap", "show-spectrum", "show-truth", "show-labels"};
  for (const char *f : flags) {
    gboolean before, after;
    g_object_get(e, f, &before, NULL);
    g_object_set(e, f, !before, NULL);
    g_object_get(e, f, &after, NULL);
    fail_unless(after == !before, "%s did not round-trip", f);
  }
  guint lw;
  g_object_set(e, "line-width", 5u, NULL);
  g_object_get(e, "line-width", &lw, NULL);
  fail_unless_equals_int(lw, 5);
  gst_object_unref(e);
}
GST_END_TEST;

static Suite *diveroverlay_suite(void) {
  Suite *s = suite_create("diveroverlay");
  TCase *tc = tcase_create("general");
  suite_add_tcase(s, tc);
  tcase_add_test(tc, test_draws_the_track_in_every_format);
  tcase_add_test(tc, test_draws_every_divers_track);
  tcase_add_test(tc, test_no_meta_or_layer_off_leaves_pixels);
  tcase_add_test(tc, test_nothing_to_draw_makes_no_copy);
  tcase_add_test(tc, test_properties_round_trip);
  return s;
}

GST_CHECK_MAIN(diveroverlay);
