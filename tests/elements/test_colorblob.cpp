// colorblob through GstHarness: blobs on rendered underwater frames, formats, presets,
// calibration, messages, the debug mask and bad settings.
#include <gst/check/gstcheck.h>
#include <gst/check/gstharness.h>
#include <gst/video/video.h>

#include <cstring>
#include <vector>

#include "gstdivermeta.h"
#include "undersized_buffer.h"
#include "water_scene.h"

using namespace divertrack_test;

namespace {

constexpr int kW = 640, kH = 360;

// A buffer of `format` holding the scene; pad > 0 adds bytes to every row and a GstVideoMeta
// describing those strides (what a decoder with aligned planes hands out).
GstBuffer *SceneBuffer(const WaterScene &s, GstVideoFormat format, int pad = 0) {
  GstVideoInfo info;
  gst_video_info_set_format(&info, format, s.width, s.height);
  if (pad > 0) {
    gsize offset = 0;
    for (guint p = 0; p < GST_VIDEO_INFO_N_PLANES(&info); ++p) {
      const int rows =
          p == 0 ? s.height : GST_VIDEO_FORMAT_INFO_SCALE_HEIGHT(info.finfo, p, s.height);
      info.stride[p] += pad;
      info.offset[p] = offset;
      offset += gsize(info.stride[p]) * rows;
    }
    info.size = offset;
  }
  GstBuffer *buf = gst_buffer_new_allocate(nullptr, info.size, nullptr);
  if (pad > 0)
    gst_buffer_add_video_meta_full(buf, GST_VIDEO_FRAME_FLAG_NONE, format, s.width, s.height,
                                   GST_VIDEO_INFO_N_PLANES(&info), info.offset, info.stride);
  GstVideoFrame frame;
  fail_unless(gst_video_frame_map(&frame, &info, buf, GST_MAP_WRITE));
  auto data = [&](int c) { return static_cast<uint8_t *>(GST_VIDEO_FRAME_COMP_DATA(&frame, c)); };
  if (GST_VIDEO_INFO_IS_RGB(&info)) {
    const int alpha =
        GST_VIDEO_INFO_HAS_ALPHA(&info) ? GST_VIDEO_FRAME_COMP_POFFSET(&frame, 3) : -1;
    // Offsets are relative to the pixel: start from the plane, not from component 0.
    WritePacked(s, static_cast<uint8_t *>(GST_VIDEO_FRAME_PLANE_DATA(&frame, 0)),
                GST_VIDEO_FRAME_PLANE_STRIDE(&frame, 0), GST_VIDEO_FRAME_COMP_PSTRIDE(&frame, 0),
                GST_VIDEO_FRAME_COMP_POFFSET(&frame, 0), GST_VIDEO_FRAME_COMP_POFFSET(&frame, 1),
                GST_VIDEO_FRAME_COMP_POFFSET(&frame, 2), alpha);
  } else {
    WriteYuv420(s, data(0), GST_VIDEO_FRAME_COMP_STRIDE(&frame, 0), data(1), data(2),
                GST_VIDEO_FRAME_COMP_STRIDE(&frame, 1), GST_VIDEO_FRAME_COMP_PSTRIDE(&frame, 1));
  }
  gst_video_frame_unmap(&frame);
  GST_BUFFER_PTS(buf) = 0;
  GST_BUFFER_DURATION(buf) = GST_SECOND / 30;
  return buf;
}

GstHarness *NewHarness(const char *format, GstBus **bus = nullptr) {
  GstHarness *h = gst_harness_new("colorblob");
  gchar *caps =
      g_strdup_printf("video/x-raw,format=%s,width=%d,height=%d,framerate=30/1", format, kW, kH);
  gst_harness_set_src_caps_str(h, caps);
  g_free(caps);
  if (bus) {
    *bus = gst_bus_new();
    gst_element_set_bus(h->element, *bus);
  }
  return h;
}

// Pushes the buffer and returns the blobs the element attached.
std::vector<GstDiverBlob> PushAndGetBlobs(GstHarness *h, GstBuffer *in) {
  fail_unless_equals_int(gst_harness_push(h, in), GST_FLOW_OK);
  GstBuffer *out = gst_harness_pull(h);
  fail_unless(out != nullptr);
  GstDiverMeta *meta = gst_buffer_get_diver_meta(out);
  fail_unless(meta != nullptr);
  fail_unless(gst_diver_meta_has_section(meta, GST_DIVER_META_SECTION_BLOBS));
  std::vector<GstDiverBlob> blobs;
  for (guint i = 0; i < gst_diver_meta_get_n_blobs(meta); ++i)
    blobs.push_back(*gst_diver_meta_get_blob(meta, i));
  gst_buffer_unref(out);
  return blobs;
}

void AssertBoxNear(const GstDiverBlob &b, const SceneBox &t, int tol = 3) {
  fail_unless(std::abs(b.box.x - t.x) <= tol && std::abs(b.box.y - t.y) <= tol &&
                  std::abs(b.box.x + b.box.w - (t.x + t.w)) <= tol &&
                  std::abs(b.box.y + b.box.h - (t.y + t.h)) <= tol,
              "blob %d,%d %dx%d vs truth %d,%d %dx%d", b.box.x, b.box.y, b.box.w, b.box.h, t.x, t.y,
              t.w, t.h);
}

GstMessage *PopElementMessage(GstBus *bus, const char *name) {
  GstMessage *m;
  while ((m = gst_bus_pop_filtered(bus, GST_MESSAGE_ELEMENT))) {
    if (gst_structure_has_name(gst_message_get_structure(m), name))
      return m;
    gst_message_unref(m);
  }
  return nullptr;
}

WaterScene TwoFins() {
  return RenderWaterScene(kW, kH,
                          {Fin(kYellowFin, 180, 120, 50, 30), Fin(kBlueFin, 440, 250, 45, 28)});
}

}  // namespace

GST_START_TEST(test_yellow_and_blue_fins) {
  const WaterScene s = TwoFins();
  GstBus *bus;
  GstHarness *h = NewHarness("I420", &bus);
  GstBuffer *in = SceneBuffer(s, GST_VIDEO_FORMAT_I420);
  // Pixels must pass untouched, and without a copy.
  GstMapInfo before;
  fail_unless(gst_buffer_map(in, &before, GST_MAP_READ));
  const guint8 *in_data = before.data;
  std::vector<guint8> original(before.data, before.data + before.size);
  gst_buffer_unmap(in, &before);

  fail_unless_equals_int(gst_harness_push(h, in), GST_FLOW_OK);
  GstBuffer *out = gst_harness_pull(h);
  GstMapInfo after;
  fail_unless(gst_buffer_map(out, &after, GST_MAP_READ));
  fail_unless(after.data == in_data, "pixels were copied");
  fail_unless(after.size == original.size() &&
              memcmp(after.data, original.data(), after.size) == 0);
  gst_buffer_unmap(out, &after);
  GstDiverMeta *meta = gst_buffer_get_diver_meta(out);
  fail_unless(meta != nullptr);
  fail_unless_equals_int(gst_diver_meta_get_n_blobs(meta), 1);
  const GstDiverBlob yellow_blob = *gst_diver_meta_get_blob(meta, 0);
  const GstDiverBlob *yellow = &yellow_blob;
  AssertBoxNear(*yellow, s.boxes[0]);
  fail_unless(std::abs(yellow->cx - 180) < 2 && std::abs(yellow->cy - 120) < 2);
  fail_unless(yellow->g > yellow->b, "mean colour is the fin's");
  fail_unless(gst_diver_meta_get_blob_mask(meta, nullptr, nullptr, nullptr) == nullptr);
  gst_buffer_unref(out);

  GstMessage *m = PopElementMessage(bus, "colorblob");
  fail_unless(m != nullptr);
  const GstStructure *st = gst_message_get_structure(m);
  guint n = 0, area = 0;
  gint x = -1, w = -1;
  GstClockTime ts = GST_CLOCK_TIME_NONE, running = GST_CLOCK_TIME_NONE;
  fail_unless(gst_structure_get_uint(st, "blobs", &n) && n == 1);
  fail_unless(gst_structure_get_int(st, "x", &x) && x == yellow->box.x);
  fail_unless(gst_structure_get_int(st, "w", &w) && w == yellow->box.w);
  fail_unless(gst_structure_get_uint(st, "area", &area) && area > 0);
  fail_unless(gst_structure_has_field(st, "cx") && gst_structure_has_field(st, "cy"));
  fail_unless(gst_structure_get_uint64(st, "timestamp", &ts) && ts == 0);
  fail_unless(gst_structure_get_uint64(st, "running-time", &running) && running == 0);
  fail_unless(gst_structure_has_field(st, "stream-time") &&
              gst_structure_has_field(st, "duration"));
  gst_message_unref(m);

  g_object_set(h->element, "preset", 3 /* blue */, nullptr);
  guint hue_min = 0;
  g_object_get(h->element, "hue-min", &hue_min, nullptr);
  fail_unless(hue_min >= 100, "preset=blue loads the blue box");
  const std::vector<GstDiverBlob> blue = PushAndGetBlobs(h, SceneBuffer(s, GST_VIDEO_FORMAT_I420));
  fail_unless_equals_int(blue.size(), 1);
  AssertBoxNear(blue[0], s.boxes[1]);
  fail_unless(blue[0].b > blue[0].r);

  gst_element_set_bus(h->element, nullptr);
  gst_object_unref(bus);
  gst_harness_teardown(h);
}
GST_END_TEST;

GST_START_TEST(test_formats_agree) {
  const WaterScene s = RenderWaterScene(
      kW, kH, {Fin(kYellowFin, 150, 100, 45, 28), Fin(kYellowFin, 420, 240, 70, 40)});
  struct Case {
    const char *name;
    GstVideoFormat format;
    int pad;
  } cases[] = {{"I420", GST_VIDEO_FORMAT_I420, 0},  {"NV12", GST_VIDEO_FORMAT_NV12, 0},
               {"BGRx", GST_VIDEO_FORMAT_BGRx, 0},  {"I420", GST_VIDEO_FORMAT_I420, 40},
               {"NV12", GST_VIDEO_FORMAT_NV12, 24}, {"BGRx", GST_VIDEO_FORMAT_BGRx, 36}};
  std::vector<GstDiverBlob> reference;
  for (const Case &c : cases) {
    GstHarness *h = NewHarness(c.name);
    const std::vector<GstDiverBlob> blobs = PushAndGetBlobs(h, SceneBuffer(s, c.format, c.pad));
    gst_harness_teardown(h);
    fail_unless_equals_int(blobs.size(), 2);
    AssertBoxNear(blobs[0], s.boxes[1]);
    AssertBoxNear(blobs[1], s.boxes[0]);
    if (reference.empty()) {
      reference = blobs;
      continue;
    }
    for (size_t i = 0; i < blobs.size(); ++i) {
      fail_unless(std::abs(blobs[i].box.x - reference[i].box.x) <= 2 &&
                      std::abs(blobs[i].box.w - reference[i].box.w) <= 2 &&
                      std::abs(blobs[i].box.y - reference[i].box.y) <= 2 &&
                      std::abs(blobs[i].box.h - reference[i].box.h) <= 2,
                  "%s (pad %d) blob %zu differs", c.name, c.pad, i);
      fail_unless(std::abs(int(blobs[i].area) - int(reference[i].area)) <=
                  int(reference[i].area) / 20);
    }
  }
}
GST_END_TEST;

GST_START_TEST(test_min_area) {
  const WaterScene s = RenderWaterScene(
      kW, kH, {Fin(kYellowFin, 200, 150, 55, 32), Fin(kYellowFin, 480, 260, 12, 8)});
  GstHarness *h = NewHarness("I420");
  g_object_set(h->element, "min-area", 0.0002, nullptr);
  fail_unless_equals_int(PushAndGetBlobs(h, SceneBuffer(s, GST_VIDEO_FORMAT_I420)).size(), 2);
  // The small fin is ~300 px, 0.0013 of the frame; the large ~5500 px, 0.024.
  g_object_set(h->element, "min-area", 0.005, nullptr);
  const std::vector<GstDiverBlob> blobs = PushAndGetBlobs(h, SceneBuffer(s, GST_VIDEO_FORMAT_I420));
  fail_unless_equals_int(blobs.size(), 1);
  AssertBoxNear(blobs[0], s.boxes[0]);
  g_object_set(h->element, "max-blobs", 0, "min-area", 0.0002, nullptr);
  fail_unless_equals_int(PushAndGetBlobs(h, SceneBuffer(s, GST_VIDEO_FORMAT_I420)).size(), 0);
  gst_harness_teardown(h);
}
GST_END_TEST;

// A preset loads its transmission floor with its box (colour/veiling_light.h): black fins are
// recovered through the veil, orange ones from a little water, the other coloured ones are
// tested as seen; a set value stays until the next preset.
GST_START_TEST(test_preset_loads_min_transmission) {
  GstElement *e = gst_element_factory_make("colorblob", nullptr);
  gdouble t = 0.0;
  g_object_get(e, "min-transmission", &t, nullptr);
  fail_unless(t == 1.0, "the default (yellow) tests colours as seen, got %g", t);
  gst_util_set_object_arg(G_OBJECT(e), "preset", "black");
  g_object_get(e, "min-transmission", &t, nullptr);
  fail_unless(t == 0.5, "black loads 0.5, got %g", t);
  g_object_set(e, "min-transmission", 0.7, nullptr);
  g_object_get(e, "min-transmission", &t, nullptr);
  fail_unless(t == 0.7);
  gst_util_set_object_arg(G_OBJECT(e), "preset", "orange");
  g_object_get(e, "min-transmission", &t, nullptr);
  fail_unless(t == 0.75, "orange loads 0.75, got %g", t);
  gst_util_set_object_arg(G_OBJECT(e), "preset", "red");
  g_object_get(e, "min-transmission", &t, nullptr);
  fail_unless(t == 1.0, "red loads 1, got %g", t);
  gst_object_unref(e);
}
GST_END_TEST;

GST_START_TEST(test_red_preset_wraps) {
  const WaterScene s =
      RenderWaterScene(kW, kH, {Fin(kRedFin, 200, 150, 50, 30), Fin(kYellowFin, 470, 250, 50, 30)});
  GstHarness *h = NewHarness("NV12");
  gst_util_set_object_arg(G_OBJECT(h->element), "preset", "red");
  guint hue_min = 0, hue_max = 0;
  g_object_get(h->element, "hue-min", &hue_min, "hue-max", &hue_max, nullptr);
  fail_unless(hue_min > hue_max, "the red preset wraps around 0");
  const std::vector<GstDiverBlob> red = PushAndGetBlobs(h, SceneBuffer(s, GST_VIDEO_FORMAT_NV12));
  fail_unless_equals_int(red.size(), 1);
  AssertBoxNear(red[0], s.boxes[0]);
  fail_unless(red[0].r > red[0].g);
  // Without the wrap (only the hues above hue-min), the fin is partly lost.
  g_object_set(h->element, "hue-max", 179, nullptr);
  const std::vector<GstDiverBlob> upper = PushAndGetBlobs(h, SceneBuffer(s, GST_VIDEO_FORMAT_NV12));
  fail_unless(upper.empty() || upper[0].area < red[0].area * 8 / 10);
  gst_harness_teardown(h);
}
GST_END_TEST;

static void count_notify(GObject *, GParamSpec *pspec, gpointer data) {
  ++*static_cast<int *>(data);
}

GST_START_TEST(test_calibrate) {
  // A green-cyan patch and a magenta one: no preset is tuned to either.
  const SceneEllipse green{0, 0, 0, 0, 60, 210, 110}, magenta{0, 0, 0, 0, 200, 50, 170};
  const WaterScene s =
      RenderWaterScene(kW, kH, {Fin(green, 180, 130, 60, 35), Fin(magenta, 460, 240, 60, 35)});
  GstBus *bus;
  GstHarness *h = NewHarness("I420", &bus);
  fail_unless(PushAndGetBlobs(h, SceneBuffer(s, GST_VIDEO_FORMAT_I420)).empty());
  int notifies = 0;
  g_signal_connect(h->element, "notify::hue-min", G_CALLBACK(count_notify), &notifies);
  gboolean accepted = FALSE;
  g_signal_emit_by_name(h->element, "calibrate", 160, 120, 40, 20, &accepted);
  fail_unless(accepted);
  g_signal_emit_by_name(h->element, "calibrate", 10, 10, 0, 5, &accepted);
  fail_if(accepted, "an empty region is refused");
  g_signal_emit_by_name(h->element, "calibrate", kW, 120, 40, 20, &accepted);
  fail_if(accepted, "a region right of the frame is refused");
  g_signal_emit_by_name(h->element, "calibrate", -100, -50, 100, 50, &accepted);
  fail_if(accepted, "a region above and left of the frame is refused");
  g_signal_emit_by_name(h->element, "calibrate", 160, 120, 40, 20, &accepted);
  // Applied on the next frame, which already uses the learnt box.
  const std::vector<GstDiverBlob> blobs = PushAndGetBlobs(h, SceneBuffer(s, GST_VIDEO_FORMAT_I420));
  fail_unless_equals_int(blobs.size(), 1);
  AssertBoxNear(blobs[0], s.boxes[0]);
  fail_unless(notifies >= 1);
  gint preset = -1;
  guint hue_min = 0, hue_max = 0, sat_min = 0, val_min = 0;
  g_object_get(h->element, "preset", &preset, "hue-min", &hue_min, "hue-max", &hue_max,
               "saturation-min", &sat_min, "value-min", &val_min, nullptr);
  fail_unless_equals_int(preset, 6 /* custom */);
  fail_unless(hue_min <= hue_max && hue_max - hue_min < 40, "hue %u-%u", hue_min, hue_max);
  GstMessage *m = PopElementMessage(bus, "colorblob-calibrated");
  fail_unless(m != nullptr);
  guint msg_hue_min = 999;
  fail_unless(gst_structure_get_uint(gst_message_get_structure(m), "hue-min", &msg_hue_min));
  fail_unless_equals_int(msg_hue_min, hue_min);
  gst_message_unref(m);
  // The learnt values, saved as properties of a new element, find the same patch.
  GstHarness *h2 = NewHarness("BGRx");
  g_object_set(h2->element, "hue-min", hue_min, "hue-max", hue_max, "saturation-min", sat_min,
               "value-min", val_min, nullptr);
  const std::vector<GstDiverBlob> again =
      PushAndGetBlobs(h2, SceneBuffer(s, GST_VIDEO_FORMAT_BGRx));
  fail_unless_equals_int(again.size(), 1);
  AssertBoxNear(again[0], s.boxes[0]);
  gst_harness_teardown(h2);
  // And calibrating on the other patch moves the box there.
  g_signal_emit_by_name(h->element, "calibrate", 440, 230, 40, 20, &accepted);
  const std::vector<GstDiverBlob> other = PushAndGetBlobs(h, SceneBuffer(s, GST_VIDEO_FORMAT_I420));
  fail_unless_equals_int(other.size(), 1);
  AssertBoxNear(other[0], s.boxes[1]);
  gst_element_set_bus(h->element, nullptr);
  gst_object_unref(bus);
  gst_harness_teardown(h);
}
GST_END_TEST;

GST_START_TEST(test_export_mask) {
  const WaterScene s = TwoFins();
  GstHarness *h = NewHarness("I420");
  g_object_set(h->element, "export-mask", TRUE, nullptr);
  fail_unless_equals_int(gst_harness_push(h, SceneBuffer(s, GST_VIDEO_FORMAT_I420)), GST_FLOW_OK);
  GstBuffer *out = gst_harness_pull(h);
  GstDiverMeta *meta = gst_buffer_get_diver_meta(out);
  guint w = 0, hh = 0, stride = 0;
  const guint8 *mask = gst_diver_meta_get_blob_mask(meta, &w, &hh, &stride);
  fail_unless(mask != nullptr);
  fail_unless_equals_int(w, kW / 2);
  fail_unless_equals_int(hh, kH / 2);
  fail_unless(stride >= w);
  fail_unless(mask[60 * stride + 90] != 0, "the yellow fin's centre is in the mask");
  fail_unless(mask[125 * stride + 220] == 0, "the blue fin is not");
  fail_unless(mask[10 * stride + 10] == 0, "nor is the water");
  gst_buffer_unref(out);
  gst_harness_teardown(h);
}
GST_END_TEST;

GST_START_TEST(test_bad_values_warn_and_keep_last_valid) {
  const WaterScene s = TwoFins();
  GstBus *bus;
  GstHarness *h = NewHarness("I420", &bus);
  g_object_set(h->element, "saturation-min", 200, "saturation-max", 100, nullptr);
  const std::vector<GstDiverBlob> blobs = PushAndGetBlobs(h, SceneBuffer(s, GST_VIDEO_FORMAT_I420));
  fail_unless_equals_int(blobs.size(), 1);
  AssertBoxNear(blobs[0], s.boxes[0]);
  GstMessage *w = gst_bus_pop_filtered(bus, GST_MESSAGE_WARNING);
  fail_unless(w != nullptr, "no warning for saturation-min above saturation-max");
  GError *err = nullptr;
  gchar *debug = nullptr;
  gst_message_parse_warning(w, &err, &debug);
  fail_unless(g_error_matches(err, GST_LIBRARY_ERROR, GST_LIBRARY_ERROR_SETTINGS));
  fail_unless(strstr(debug, "saturation-min 200") != nullptr, "unclear warning: %s", debug);
  g_error_free(err);
  g_free(debug);
  gst_message_unref(w);
  // Once, not per frame.
  PushAndGetBlobs(h, SceneBuffer(s, GST_VIDEO_FORMAT_I420));
  fail_unless(gst_bus_pop_filtered(bus, GST_MESSAGE_WARNING) == nullptr);

  g_object_set(h->element, "saturation-max", 255, "min-area", 0.5, "max-area", 0.1, nullptr);
  fail_unless_equals_int(PushAndGetBlobs(h, SceneBuffer(s, GST_VIDEO_FORMAT_I420)).size(), 1);
  w = gst_bus_pop_filtered(bus, GST_MESSAGE_WARNING);
  fail_unless(w != nullptr, "no warning for min-area above max-area");
  gst_message_unref(w);
  gst_element_set_bus(h->element, nullptr);
  gst_object_unref(bus);
  gst_harness_teardown(h);

  // An unknown preset is refused by the type system with a clear error (gst-launch prints
  // it), and an element keeps its value.
  GError *error = nullptr;
  GstElement *pipeline = gst_parse_launch("colorblob preset=purple", &error);
  fail_unless(g_error_matches(error, GST_PARSE_ERROR, GST_PARSE_ERROR_COULD_NOT_SET_PROPERTY), "%s",
              error ? error->message : "no error");
  fail_unless(strstr(error->message, "purple") != nullptr, "%s", error->message);
  g_clear_error(&error);
  if (pipeline)
    gst_object_unref(pipeline);
  GstElement *e = gst_element_factory_make("colorblob", nullptr);
  gst_util_set_object_arg(G_OBJECT(e), "preset", "blue");
  gst_util_set_object_arg(G_OBJECT(e), "preset", "purple");
  gint preset = -1;
  g_object_get(e, "preset", &preset, nullptr);
  fail_unless_equals_int(preset, 3 /* blue */);
  gst_object_unref(e);
}
GST_END_TEST;

GST_START_TEST(test_undersized_buffer_passes_untouched) {
  const WaterScene s = TwoFins();
  GstHarness *h = NewHarness("I420");
  auto good = [&](int i) {
    GstBuffer *buf = SceneBuffer(s, GST_VIDEO_FORMAT_I420);
    GST_BUFFER_PTS(buf) = gst_util_uint64_scale(i, GST_SECOND, 30);
    return buf;
  };
  divertrack_test::CheckUndersizedBuffersPassUntouched(h, good, 1, GST_DIVER_META_SECTION_BLOBS);
  gst_harness_teardown(h);
}
GST_END_TEST;

GST_START_TEST(test_size_gate) {
  // The defaults document and hold the physical bound: a blob 0.7 of the frame wide is more
  // than fins ever span; max-extent=0 lifts the limit.
  GstElement *e = gst_element_factory_make("colorblob", nullptr);
  GParamSpec *spec = g_object_class_find_property(G_OBJECT_GET_CLASS(e), "max-extent");
  fail_unless(spec != nullptr && strlen(g_param_spec_get_blurb(spec)) > 40);
  gdouble extent = 0.0;
  g_object_get(e, "max-extent", &extent, nullptr);
  fail_unless(extent > 0.6 && extent < 0.7, "%g", extent);
  gst_object_unref(e);

  const WaterScene s = RenderWaterScene(
      kW, kH, {Fin(kYellowFin, 320, 120, 0.35 * kW, 30), Fin(kBlueFin, 320, 280, 50, 30)});
  GstHarness *h = NewHarness("I420");
  fail_unless(PushAndGetBlobs(h, SceneBuffer(s, GST_VIDEO_FORMAT_I420)).empty());
  g_object_set(h->element, "max-extent", 0.0, nullptr);
  const std::vector<GstDiverBlob> blobs = PushAndGetBlobs(h, SceneBuffer(s, GST_VIDEO_FORMAT_I420));
  fail_unless_equals_int(blobs.size(), 1);
  fail_unless(blobs[0].box.w > 0.65 * kW);
  gst_harness_teardown(h);
}
GST_END_TEST;

// Frames of one scene until the blobs are `want` (at most `limit` frames); the count pushed.
static int FramesUntilBlobs(GstHarness *h, const WaterScene &s, size_t want, int limit) {
  for (int i = 1; i <= limit; ++i)
    if (PushAndGetBlobs(h, SceneBuffer(s, GST_VIDEO_FORMAT_I420)).size() == want)
      return i;
  return limit + 1;
}

GST_START_TEST(test_water_model) {
  GstElement *e = gst_element_factory_make("colorblob", nullptr);
  GParamSpec *spec = g_object_class_find_property(G_OBJECT_GET_CLASS(e), "water-model");
  fail_unless(spec != nullptr && strlen(g_param_spec_get_blurb(spec)) > 40);
  gboolean on = FALSE;
  g_object_get(e, "water-model", &on, nullptr);
  fail_unless(on, "on by default");
  gst_object_unref(e);

  // Thresholds that hold the water (unbalanced, the water is saturated blue-green) as well as
  // the fin: the water is one blob the size of the frame until the element has learnt it.
  const WaterScene s = RenderWaterScene(kW, kH, {Fin(kYellowFin, 200, 150, 40, 25)});
  GstHarness *h = NewHarness("I420");
  g_object_set(h->element, "white-balance", 0 /* none */, "hue-min", 0, "hue-max", 179,
               "saturation-min", 100, "saturation-max", 255, "value-min", 60, "value-max", 255,
               nullptr);
  fail_unless(PushAndGetBlobs(h, SceneBuffer(s, GST_VIDEO_FORMAT_I420)).empty());
  const int frames = FramesUntilBlobs(h, s, 1, 30);
  fail_unless(frames <= 15, "the water is learnt within half a second (%d frames)", frames);
  const std::vector<GstDiverBlob> fin = PushAndGetBlobs(h, SceneBuffer(s, GST_VIDEO_FORMAT_I420));
  fail_unless_equals_int(fin.size(), 1);
  AssertBoxNear(fin[0], s.boxes[0]);
  // Off: the water is back, and stays.
  g_object_set(h->element, "water-model", FALSE, nullptr);
  fail_unless(FramesUntilBlobs(h, s, 1, 30) > 30);
  gst_harness_teardown(h);
}
GST_END_TEST;

static Suite *colorblob_suite(void) {
  Suite *s = suite_create("colorblob");
  TCase *tc = tcase_create("general");
  suite_add_tcase(s, tc);
  tcase_add_test(tc, test_yellow_and_blue_fins);
  tcase_add_test(tc, test_formats_agree);
  tcase_add_test(tc, test_min_area);
  tcase_add_test(tc, test_red_preset_wraps);
  tcase_add_test(tc, test_preset_loads_min_transmission);
  tcase_add_test(tc, test_calibrate);
  tcase_add_test(tc, test_export_mask);
  tcase_add_test(tc, test_bad_values_warn_and_keep_last_valid);
  tcase_add_test(tc, test_undersized_buffer_passes_untouched);
  tcase_add_test(tc, test_size_gate);
  tcase_add_test(tc, test_water_model);
  return s;
}

GST_CHECK_MAIN(colorblob);
