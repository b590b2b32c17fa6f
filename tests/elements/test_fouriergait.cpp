// fouriergait through GstHarness: detection, rejection, formats, timing, robustness.
#include <gst/check/gstcheck.h>
#include <gst/check/gstharness.h>
#include <gst/video/video.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "gait_scene.h"
#include "gstdivermeta.h"
#include "undersized_buffer.h"
#include "video_fill.h"

using divertrack_test::GaitScene;

namespace {

constexpr int kWidth = 720, kHeight = 480;
// The kicking patch sits inside cell (3, 3) of the default 7x7 lattice; its centre:
constexpr int kKickX = 330, kKickY = 240;

GaitScene KickScene(int width = kWidth, int height = kHeight) {
  GaitScene scene(width, height);
  scene.patches.push_back({kKickX - 30, kKickY - 40, 60, 80, 1.5, 40.0});  // the "flippers"
  scene.patches.push_back({560, 60, 60, 60, 8.0, 40.0});                   // fast flicker
  scene.noise_sigma = 3.0;
  return scene;
}

struct Frames {
  int analysed = 0;  // buffers that carried a gait section
  std::vector<int> analysed_indices;
  bool have_best = false;
  GstDiverGaitCandidate best = {};  // best candidate on the last analysed buffer
  guint last_candidates = 0;
};

std::string Caps(const char *format, int w, int h, const char *rate) {
  return std::string("video/x-raw,format=") + format + ",width=" + std::to_string(w) +
         ",height=" + std::to_string(h) + ",framerate=" + rate;
}

// Pushes `n` frames of the scene at `fps` (timestamps pts(i)), pulls them and collects the
// gait sections.
template <typename Pts>
Frames Run(GstHarness *h, GaitScene &scene, const char *format, int n, double fps, Pts pts) {
  GstVideoInfo info;
  gst_video_info_set_format(&info, gst_video_format_from_string(format), scene.width(),
                            scene.height());
  std::vector<uint8_t> gray(static_cast<size_t>(scene.width()) * scene.height());
  Frames out;
  for (int i = 0; i < n; ++i) {
    scene.Render(i / fps, gray.data(), scene.width());
    GstBuffer *buf = gst_buffer_new_allocate(NULL, GST_VIDEO_INFO_SIZE(&info), NULL);
    GstVideoFrame frame;
    fail_unless(gst_video_frame_map(&frame, &info, buf, GST_MAP_WRITE));
    divertrack_test::FillFrameFromGray(&frame, gray.data(), scene.width());
    gst_video_frame_unmap(&frame);
    GST_BUFFER_PTS(buf) = pts(i);
    fail_unless_equals_int(gst_harness_push(h, buf), GST_FLOW_OK);
    GstBuffer *o = gst_harness_pull(h);
    GstDiverMeta *meta = gst_buffer_get_diver_meta(o);
    if (meta && gst_diver_meta_has_section(meta, GST_DIVER_META_SECTION_GAIT)) {
      out.analysed++;
      out.analysed_indices.push_back(i);
      out.last_candidates = gst_diver_meta_get_n_gait_candidates(meta);
      out.have_best = out.last_candidates > 0;
      if (out.have_best)
        out.best = *gst_diver_meta_get_gait_candidate(meta, 0);
    }
    gst_buffer_unref(o);
  }
  return out;
}

Frames Run(GstHarness *h, GaitScene &scene, const char *format, int n, double fps = 30.0) {
  return Run(h, scene, format, n, fps,
             [fps](int i) { return GstClockTime(std::llround(i * GST_SECOND / fps)); });
}

GstHarness *Harness(const std::string &caps) {
  GstHarness *h = gst_harness_new("fouriergait");
  gst_harness_set_src_caps_str(h, caps.c_str());
  return h;
}

bool Contains(const GstVideoRectangle &r, int x, int y) {
  return x >= r.x && x < r.x + r.w && y >= r.y && y < r.y + r.h;
}

}  // namespace

GST_START_TEST(test_finds_the_kicking_patch) {
  GaitScene scene = KickScene();
  GstHarness *h = Harness(Caps("GRAY8", kWidth, kHeight, "30/1"));
  Frames f = Run(h, scene, "GRAY8", 60);
  fail_unless_equals_int(f.analysed, 60 - 30 + 1);  // every frame once the 1 s window is full
  fail_unless(f.have_best, "no candidate");
  fail_unless(Contains(f.best.box, kKickX, kKickY), "best box %d,%d %dx%d misses the kick",
              f.best.box.x, f.best.box.y, f.best.box.w, f.best.box.h);
  fail_unless(std::fabs(f.best.frequency - 1.5) < 0.15, "frequency %.3f", f.best.frequency);
  fail_unless(f.best.score >= 0.25);
  gst_harness_teardown(h);
}
GST_END_TEST;

GST_START_TEST(test_static_and_noise_scenes_give_nothing) {
  for (double noise : {0.0, 4.0}) {
    GaitScene scene(kWidth, kHeight, 3);
    scene.noise_sigma = noise;
    GstHarness *h = Harness(Caps("GRAY8", kWidth, kHeight, "30/1"));
    Frames f = Run(h, scene, "GRAY8", 60);
    fail_unless(f.analysed > 0);
    fail_unless_equals_int(f.last_candidates, 0);
    gst_harness_teardown(h);
  }
}
GST_END_TEST;

GST_START_TEST(test_uniform_frames_score_nothing) {
  // A uniformly bright or dark scene, however its level moves, has no local structure.
  for (guint8 level : {guint8(0), guint8(255), guint8(128)}) {
    GstHarness *h = Harness(Caps("GRAY8", 64, 48, "30/1"));
    g_object_set(h->element, "export-grid", TRUE, NULL);
    GstBuffer *o = NULL;
    for (int i = 0; i < 40; ++i) {
      GstBuffer *buf = gst_buffer_new_allocate(NULL, 64 * 48, NULL);
      const guint8 v =
          level == 128 ? guint8(128 + 60 * std::sin(2 * M_PI * 1.5 * i / 30.0)) : level;
      gst_buffer_memset(buf, 0, v, 64 * 48);
      GST_BUFFER_PTS(buf) = i * GST_SECOND / 30;
      gst_harness_push(h, buf);
      if (o)
        gst_buffer_unref(o);
      o = gst_harness_pull(h);
    }
    GstDiverMeta *meta = gst_buffer_get_diver_meta(o);
    fail_unless(meta != NULL);
    fail_unless_equals_int(gst_diver_meta_get_n_gait_candidates(meta), 0);
    guint n = 0;
    const gfloat *scores = gst_diver_meta_get_gait_scores(meta, &n);
    for (guint i = 0; i < n; ++i)
      fail_unless(scores[i] < 0.05f, "level %u cell %u: %f", level, i, scores[i]);
    gst_buffer_unref(o);
    gst_harness_teardown(h);
  }
}
GST_END_TEST;

GST_START_TEST(test_gap_and_renegotiation_restart_the_window) {
  GaitScene scene = KickScene();
  GstHarness *h = Harness(Caps("GRAY8", kWidth, kHeight, "30/1"));
  fail_unless_equals_int(Run(h, scene, "GRAY8", 31).analysed, 2);
  fail_unless(gst_harness_push_event(h, gst_event_new_gap(40 * GST_SECOND / 30, GST_SECOND)));
  Frames a = Run(h, scene, "GRAY8", 29, 30.0,
                 [](int i) { return GstClockTime((70 + i) * GST_SECOND / 30); });
  fail_unless_equals_int(a.analysed, 0);
  // New caps, new size: a new lattice, and the kick is found again at the new size.
  GaitScene small = KickScene(360, 240);
  small.patches[0] = {165 - 15, 120 - 20, 30, 40, 1.5, 40.0};
  gst_harness_set_src_caps_str(h, Caps("I420", 360, 240, "30/1").c_str());
  Frames b = Run(h, small, "I420", 40, 30.0,
                 [](int i) { return GstClockTime((100 + i) * GST_SECOND / 30); });
  fail_unless_equals_int(b.analysed, 40 - 30 + 1);
  fail_unless(b.have_best && Contains(b.best.box, 165, 120));
  fail_unless_equals_int(b.best.box.w, 90);
  gst_harness_teardown(h);
}
GST_END_TEST;

GST_START_TEST(test_global_flicker_rejected) {
  for (gboolean cmr : {gboolean(TRUE), gboolean(FALSE)}) {
    GaitScene scene(kWidth, kHeight, 4);
    scene.flicker_frequency = 1.5;
    scene.flicker_depth = 0.1;
    scene.noise_sigma = 2.0;
    GstHarness *h = Harness(Caps("GRAY8", kWidth, kHeight, "30/1"));
    // A low threshold: the isolation term and the kick's compactness (a whole-frame flicker
    // is on every tile alike) already keep a whole-frame flicker below the default one, so
    // this shows what the common-mode rejection itself removes.
    g_object_set(h->element, "common-mode-rejection", cmr, "threshold", 0.01, NULL);
    Frames f = Run(h, scene, "GRAY8", 60);
    if (cmr) {
      fail_unless_equals_int(f.last_candidates, 0);
    } else {
      fail_unless(f.last_candidates > 0, "the flicker scene should fool the tracker without CMR");
    }
    gst_harness_teardown(h);
  }
}
GST_END_TEST;

GST_START_TEST(test_every_format_gives_the_same_best_cell) {
  const char *formats[] = {"GRAY8", "I420", "YV12", "NV12", "NV21", "Y42B", "Y444",
                           "YUY2",  "UYVY", "RGB",  "BGR",  "BGRx", "RGBA", "xRGB"};
  // An odd width: rows are padded to 4 bytes, so the stride is not the width.
  const int w = 718, h = 478;
  gboolean have_reference = FALSE;
  GstDiverGaitCandidate reference = {};
  for (const char *format : formats) {
    GaitScene scene = KickScene(w, h);
    GstHarness *hh = Harness(Caps(format, w, h, "30/1"));
    Frames f = Run(hh, scene, format, 45);
    fail_unless(f.have_best, "%s: no candidate", format);
    if (!have_reference) {
      reference = f.best;
      have_reference = TRUE;
      fail_unless(Contains(reference.box, kKickX, kKickY));
    }
    fail_unless(f.best.column == reference.column && f.best.row == reference.row,
                "%s: best cell %u,%u, GRAY8 %u,%u", format, f.best.column, f.best.row,
                reference.column, reference.row);
    fail_unless(std::fabs(f.best.frequency - reference.frequency) < 0.05, "%s", format);
    gst_harness_teardown(hh);
  }
}
GST_END_TEST;

GST_START_TEST(test_interval_reproduces_the_paper) {
  GaitScene scene = KickScene();
  GstHarness *h = Harness(Caps("GRAY8", kWidth, kHeight, "30/1"));
  g_object_set(h->element, "window", 0.5, "interval", 15u, NULL);
  Frames f = Run(h, scene, "GRAY8", 60);
  fail_unless_equals_int(f.analysed, 4);
  const int expected[] = {14, 29, 44, 59};
  for (int i = 0; i < 4; ++i)
    fail_unless_equals_int(f.analysed_indices[i], expected[i]);
  fail_unless(f.have_best && Contains(f.best.box, kKickX, kKickY));
  gst_harness_teardown(h);
}
GST_END_TEST;

GST_START_TEST(test_variable_framerate_uses_timestamps) {
  // framerate=0/1 and frames really at 25 fps with jitter: the 1 s window must hold 25
  // frames and the frequency must come out in Hz, not in cycles per frame.
  GaitScene scene = KickScene();
  GstHarness *h = Harness(Caps("GRAY8", kWidth, kHeight, "0/1"));
  const double fps = 25.0;
  Frames f = Run(h, scene, "GRAY8", 60, fps, [fps](int i) {
    const double jitter = ((i * 7919) % 5 - 2) * 0.001;  // +-2 ms
    return GstClockTime(std::llround((i / fps + 0.01 + jitter) * GST_SECOND));
  });
  fail_unless(f.have_best);
  fail_unless(std::fabs(f.best.frequency - 1.5) < 0.15, "frequency %.3f", f.best.frequency);
  // 25-frame window: the first analysis is at index 24 or within a frame or two of it
  // (the rate is measured from the first intervals).
  fail_unless(f.analysed_indices.front() >= 24 && f.analysed_indices.front() <= 27,
              "first analysis at %d", f.analysed_indices.front());
  gst_harness_teardown(h);
}
GST_END_TEST;

GST_START_TEST(test_jittered_timestamps_keep_the_window) {
  // framerate=0/1, 300 frames at 30 fps each stamped up to ±30% or ±50% of an interval off
  // (seeded): the window fills once (frame 29, or a few frames later when the first rate
  // estimates re-plan it) and is never restarted after. The median of single intervals
  // restarted it (198 and 83 frames analysed).
  GaitScene scene = KickScene();
  for (const double jitter : {0.3, 0.5}) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> off(-jitter, jitter);
    std::vector<GstClockTime> pts;
    for (int i = 0; i < 300; ++i)
      pts.push_back(GstClockTime(std::llround((1.0 + (i + off(rng)) / 30.0) * GST_SECOND)));
    GstHarness *h = Harness(Caps("GRAY8", kWidth, kHeight, "0/1"));
    Frames f = Run(h, scene, "GRAY8", 300, 30.0, [&pts](int i) { return pts[i]; });
    fail_unless(f.analysed >= 260, "±%.0f%%: %d frames analysed", 100 * jitter, f.analysed);
    fail_unless_equals_int(f.analysed, 300 - f.analysed_indices.front());
    gst_harness_teardown(h);
  }
}
GST_END_TEST;

GST_START_TEST(test_buffers_without_timestamps) {
  GaitScene scene = KickScene();
  GstHarness *h = Harness(Caps("GRAY8", kWidth, kHeight, "30/1"));
  Frames f = Run(h, scene, "GRAY8", 45, 30.0, [](int) { return GST_CLOCK_TIME_NONE; });
  fail_unless(f.have_best && Contains(f.best.box, kKickX, kKickY));
  fail_unless(std::fabs(f.best.frequency - 1.5) < 0.15);
  gst_harness_teardown(h);
}
GST_END_TEST;

GST_START_TEST(test_stray_timestamp_keeps_the_window) {
  // Frame 20 stamped 0.1 s early (a glitch): left out, the window goes on (full one frame
  // later, at 30 instead of 29). From frame 20 on all 1 s early (the stream went back): two
  // strays, then the window restarts at frame 22 and is not full again by frame 44.
  GaitScene scene = KickScene();
  GstHarness *h = Harness(Caps("GRAY8", kWidth, kHeight, "30/1"));
  Frames glitch = Run(h, scene, "GRAY8", 45, 30.0, [](int i) {
    return GstClockTime(i * GST_SECOND / 30 - (i == 20 ? GST_SECOND / 10 : 0));
  });
  fail_unless_equals_int(glitch.analysed, 15);
  fail_unless_equals_int(glitch.analysed_indices.front(), 30);
  fail_unless(glitch.have_best && Contains(glitch.best.box, kKickX, kKickY));
  gst_harness_teardown(h);

  h = Harness(Caps("GRAY8", kWidth, kHeight, "30/1"));
  Frames back = Run(h, scene, "GRAY8", 45, 30.0, [](int i) {
    return GstClockTime((i + 30) * GST_SECOND / 30 - (i >= 20 ? GST_SECOND : 0));
  });
  fail_unless_equals_int(back.analysed, 0);
  gst_harness_teardown(h);
}
GST_END_TEST;

GST_START_TEST(test_flush_and_discont_restart_the_window) {
  GaitScene scene = KickScene();
  GstHarness *h = Harness(Caps("GRAY8", kWidth, kHeight, "30/1"));
  Frames a = Run(h, scene, "GRAY8", 35);
  fail_unless_equals_int(a.analysed, 6);
  fail_unless(gst_harness_push_event(h, gst_event_new_flush_start()));
  fail_unless(gst_harness_push_event(h, gst_event_new_flush_stop(TRUE)));
  GstSegment segment;
  gst_segment_init(&segment, GST_FORMAT_TIME);
  fail_unless(gst_harness_push_event(h, gst_event_new_segment(&segment)));
  Frames b = Run(h, scene, "GRAY8", 29);
  fail_unless_equals_int(b.analysed, 0);  // the window refills from scratch
  Frames c = Run(h, scene, "GRAY8", 2, 30.0,
                 [](int i) { return GstClockTime((29 + i) * GST_SECOND / 30); });
  fail_unless_equals_int(c.analysed, 2);  // frames 30 and 31 since the flush
  // A DISCONT buffer restarts it too, and so do timestamps that go backwards.
  GstVideoInfo info;
  gst_video_info_set_format(&info, GST_VIDEO_FORMAT_GRAY8, kWidth, kHeight);
  GstBuffer *buf = gst_buffer_new_allocate(NULL, GST_VIDEO_INFO_SIZE(&info), NULL);
  gst_buffer_memset(buf, 0, 128, GST_VIDEO_INFO_SIZE(&info));  // analysed: no garbage pixels
  GST_BUFFER_PTS(buf) = 31 * GST_SECOND / 30;
  GST_BUFFER_FLAG_SET(buf, GST_BUFFER_FLAG_DISCONT);
  gst_harness_push(h, buf);
  gst_buffer_unref(gst_harness_pull(h));
  Frames d = Run(h, scene, "GRAY8", 28, 30.0,
                 [](int i) { return GstClockTime((32 + i) * GST_SECOND / 30); });
  fail_unless_equals_int(d.analysed, 0);
  Frames e = Run(h, scene, "GRAY8", 5);  // back to pts 0
  fail_unless_equals_int(e.analysed, 0);
  gst_harness_teardown(h);
}
GST_END_TEST;

// Exactly one warning was posted on `bus`, its message `text` and its debug string holding
// `detail`; then detaches the bus and tears the harness down.
static void ExpectOneWarningAndTearDown(GstHarness *h, GstBus *bus, const char *text,
                                        const char *detail) {
  GstMessage *msg = gst_bus_pop_filtered(bus, GST_MESSAGE_WARNING);
  fail_unless(msg != NULL, "no warning: %s", text);
  GError *err = NULL;
  gchar *debug = NULL;
  gst_message_parse_warning(msg, &err, &debug);
  fail_unless(g_strcmp0(err->message, text) == 0, "%s", err->message);
  fail_unless(debug && strstr(debug, detail) != NULL, "%s", debug);
  g_error_free(err);
  g_free(debug);
  gst_message_unref(msg);
  fail_unless(gst_bus_pop_filtered(bus, GST_MESSAGE_WARNING) == NULL, "warn once, not per frame");
  gst_element_set_bus(h->element, NULL);
  gst_object_unref(bus);
  gst_harness_teardown(h);
}

GST_START_TEST(test_frame_smaller_than_a_cell_warns) {
  GaitScene scene(16, 12);
  GstHarness *h = Harness(Caps("GRAY8", 16, 12, "30/1"));
  GstBus *bus = gst_bus_new();
  gst_element_set_bus(h->element, bus);
  g_object_set(h->element, "cell-width", 32, NULL);
  Frames f = Run(h, scene, "GRAY8", 40);
  fail_unless_equals_int(f.analysed, 0);
  ExpectOneWarningAndTearDown(h, bus, "Frame too small for the gait cells", "must be at least");
}
GST_END_TEST;

GST_START_TEST(test_cells_past_the_memory_budget_warn_once) {
  // 4x4 px cells overlapping by 0.9 at 640x480 would take 867 MB: larger cells are used, with
  // one warning naming both sizes, and the analysis runs.
  GaitScene scene(640, 480);
  GstHarness *h = Harness(Caps("GRAY8", 640, 480, "30/1"));
  GstBus *bus = gst_bus_new();
  gst_element_set_bus(h->element, bus);
  g_object_set(h->element, "cell-width", 4, "cell-height", 4, "overlap", 0.9, NULL);
  Frames f = Run(h, scene, "GRAY8", 35);
  fail_unless(f.analysed > 0);
  ExpectOneWarningAndTearDown(h, bus, "Gait cells enlarged to fit the memory budget",
                              "cells of 4x4 px (overlap 0.90) would need");
}
GST_END_TEST;

GST_START_TEST(test_invalid_band_warns_and_keeps_the_last_valid) {
  GaitScene scene = KickScene();
  GstHarness *h = Harness(Caps("GRAY8", kWidth, kHeight, "30/1"));
  GstBus *bus = gst_bus_new();
  gst_element_set_bus(h->element, bus);
  g_object_set(h->element, "min-frequency", 4.0, "max-frequency", 2.0, NULL);
  Frames f = Run(h, scene, "GRAY8", 45);
  fail_unless(f.have_best && std::fabs(f.best.frequency - 1.5) < 0.15);
  GstMessage *msg = gst_bus_pop_filtered(bus, GST_MESSAGE_WARNING);
  fail_unless(msg != NULL);
  gst_message_unref(msg);
  gst_element_set_bus(h->element, NULL);
  gst_object_unref(bus);
  gst_harness_teardown(h);
}
GST_END_TEST;

GST_START_TEST(test_pixels_pass_through_without_a_copy) {
  GaitScene scene = KickScene(64, 48);
  GstHarness *h = Harness(Caps("GRAY8", 64, 48, "30/1"));
  GstVideoInfo info;
  gst_video_info_set_format(&info, GST_VIDEO_FORMAT_GRAY8, 64, 48);
  GstBuffer *in = gst_buffer_new_allocate(NULL, GST_VIDEO_INFO_SIZE(&info), NULL);
  gst_buffer_memset(in, 0, 0x42, GST_VIDEO_INFO_SIZE(&info));
  GstMemory *mem = gst_buffer_peek_memory(in, 0);
  gst_buffer_ref(in);  // not writable: as behind a tee
  fail_unless_equals_int(gst_harness_push(h, in), GST_FLOW_OK);
  GstBuffer *out = gst_harness_pull(h);
  fail_unless(gst_buffer_peek_memory(out, 0) == mem, "pixels were copied");
  GstMapInfo map;
  fail_unless(gst_buffer_map(out, &map, GST_MAP_READ));
  for (gsize i = 0; i < map.size; i++)
    fail_unless_equals_int(map.data[i], 0x42);
  gst_buffer_unmap(out, &map);
  gst_buffer_unref(out);
  gst_buffer_unref(in);
  gst_harness_teardown(h);
}
GST_END_TEST;

GST_START_TEST(test_message_and_spectrum) {
  GaitScene scene = KickScene();
  GstHarness *h = Harness(Caps("GRAY8", kWidth, kHeight, "30/1"));
  GstBus *bus = gst_bus_new();
  gst_element_set_bus(h->element, bus);
  g_object_set(h->element, "post-spectrum", TRUE, "export-grid", TRUE, NULL);
  Run(h, scene, "GRAY8", 31);
  int messages = 0;
  GstMessage *msg;
  const GstStructure *last = NULL;
  GstMessage *last_msg = NULL;
  while ((msg = gst_bus_pop_filtered(bus, GST_MESSAGE_ELEMENT))) {
    if (gst_structure_has_name(gst_message_get_structure(msg), "fouriergait")) {
      messages++;
      if (last_msg)
        gst_message_unref(last_msg);
      last_msg = msg;
      last = gst_message_get_structure(msg);
    } else {
      gst_message_unref(msg);
    }
  }
  fail_unless_equals_int(messages, 2);
  GstClockTime ts = 0, rt = 0, st = 0;
  fail_unless(gst_structure_get_uint64(last, "timestamp", &ts));
  fail_unless_equals_uint64(ts, GstClockTime(std::llround(30 * GST_SECOND / 30.0)));
  fail_unless(gst_structure_get_uint64(last, "running-time", &rt) && rt == ts);
  fail_unless(gst_structure_get_uint64(last, "stream-time", &st) && st == ts);
  fail_unless(gst_structure_has_field(last, "duration"));
  double freq = 0;
  fail_unless(gst_structure_get_double(last, "frequency", &freq));
  fail_unless(std::fabs(freq - 1.5) < 0.15);
  const GValue *spectrum = gst_structure_get_value(last, "spectrum");
  const GValue *freqs = gst_structure_get_value(last, "frequencies");
  fail_unless(spectrum && freqs && GST_VALUE_HOLDS_ARRAY(spectrum));
  fail_unless(gst_value_array_get_size(spectrum) == gst_value_array_get_size(freqs));
  // The spectrum peaks near the kick (Fig. 4 of the paper).
  guint peak = 1;
  for (guint i = 1; i < gst_value_array_get_size(spectrum); i++)
    if (g_value_get_double(gst_value_array_get_value(spectrum, i)) >
        g_value_get_double(gst_value_array_get_value(spectrum, peak)))
      peak = i;
  fail_unless(std::fabs(g_value_get_double(gst_value_array_get_value(freqs, peak)) - 1.5) < 0.3);
  gst_message_unref(last_msg);
  gst_element_set_bus(h->element, NULL);
  gst_object_unref(bus);
  gst_harness_teardown(h);
}
GST_END_TEST;

GST_START_TEST(test_grid_export) {
  GaitScene scene = KickScene();
  GstHarness *h = Harness(Caps("GRAY8", kWidth, kHeight, "30/1"));
  g_object_set(h->element, "export-grid", TRUE, "export-spectrum", TRUE, "cell-width", 120,
               "cell-height", 96, "overlap", 0.25, NULL);
  GstVideoInfo info;
  gst_video_info_set_format(&info, GST_VIDEO_FORMAT_GRAY8, kWidth, kHeight);
  std::vector<uint8_t> gray(kWidth * kHeight);
  GstDiverMeta *meta = NULL;
  GstBuffer *o = NULL;
  for (int i = 0; i < 30; ++i) {
    scene.Render(i / 30.0, gray.data(), kWidth);
    GstBuffer *buf = gst_buffer_new_wrapped(g_memdup2(gray.data(), gray.size()), gray.size());
    GST_BUFFER_PTS(buf) = i * GST_SECOND / 30;
    gst_harness_push(h, buf);
    if (o)
      gst_buffer_unref(o);
    o = gst_harness_pull(h);
  }
  meta = gst_buffer_get_diver_meta(o);
  fail_unless(meta != NULL);
  const GstDiverGaitGrid *grid = gst_diver_meta_get_gait_grid(meta);
  fail_unless(grid != NULL);
  fail_unless_equals_int(grid->columns, (720 - 120) / 90 + 1);
  fail_unless_equals_int(grid->rows, (480 - 96) / 72 + 1);
  fail_unless_equals_float(grid->cell_width, 120.0);
  guint n = 0;
  const gfloat *scores = gst_diver_meta_get_gait_scores(meta, &n);
  fail_unless_equals_int(n, grid->columns * grid->rows);
  // The cell over the kick outscores the grid's median cell.
  const int col = int((kKickX - grid->origin_x - grid->cell_width / 2) / grid->step_x + 0.5);
  const int row = int((kKickY - grid->origin_y - grid->cell_height / 2) / grid->step_y + 0.5);
  std::vector<float> sorted(scores, scores + n);
  std::sort(sorted.begin(), sorted.end());
  fail_unless(scores[row * grid->columns + col] > sorted[n / 2] + 0.2f);
  gdouble bin_hz = 0;
  guint bins = 0;
  const gfloat *spectrum = gst_diver_meta_get_gait_spectrum(meta, &bin_hz, &bins);
  fail_unless(spectrum != NULL && bins > 2 && bin_hz > 0);
  guint peak = 1;
  for (guint k = 1; k < bins; ++k)
    if (spectrum[k] > spectrum[peak])
      peak = k;
  fail_unless(std::fabs(peak * bin_hz - 1.5) < 0.3, "spectrum peaks at %.2f Hz", peak * bin_hz);
  gst_buffer_unref(o);
  gst_harness_teardown(h);
}
GST_END_TEST;

// A diver crossing side-on (divertestsrc scenario=lateral): the cells miss it, the crossing
// stage finds it by its outline; with crossing=false no candidate is of the crossing kind.
constexpr int kLateralWidth = 360, kLateralHeight = 240, kLateralFrames = 180;

struct CrossingCount {
  int frames = 0, crossing = 0, crossing_on_diver = 0;
};

static void count_crossings(GstElement *, GstBuffer *buf, GstPad *, gpointer data) {
  auto *c = static_cast<CrossingCount *>(data);
  GstDiverMeta *meta = gst_buffer_get_diver_meta(buf);
  if (!meta || !gst_diver_meta_has_section(meta, GST_DIVER_META_SECTION_GAIT))
    return;
  c->frames++;
  const GstDiverTruth *truth = gst_diver_meta_get_truth(meta);
  for (guint i = 0; i < gst_diver_meta_get_n_gait_candidates(meta); ++i) {
    const GstDiverGaitCandidate *g = gst_diver_meta_get_gait_candidate(meta, i);
    if (g->kind == GST_DIVER_GAIT_KIND_CELL)
      continue;
    c->crossing++;
    if (truth && truth->visible &&
        Contains(truth->diver, g->box.x + g->box.w / 2, g->box.y + g->box.h / 2))
      c->crossing_on_diver++;
  }
}

static CrossingCount RunLateral(gboolean crossing) {
  // Small frames and 6 s: the test also runs under valgrind.
  const std::string desc =
      "divertestsrc scenario=lateral seed=1 num-buffers=" + std::to_string(kLateralFrames) +
      " ! video/x-raw,width=" + std::to_string(kLateralWidth) +
      ",height=" + std::to_string(kLateralHeight) +
      " ! fouriergait post-messages=false crossing=" + (crossing ? "true" : "false") +
      " ! fakesink name=sink sync=false signal-handoffs=true";
  GError *error = NULL;
  GstElement *pipeline = gst_parse_launch(desc.c_str(), &error);
  fail_unless(pipeline != NULL && error == NULL);
  CrossingCount count;
  GstElement *sink = gst_bin_get_by_name(GST_BIN(pipeline), "sink");
  g_signal_connect(sink, "handoff", G_CALLBACK(count_crossings), &count);
  gst_object_unref(sink);
  fail_unless(gst_element_set_state(pipeline, GST_STATE_PLAYING) != GST_STATE_CHANGE_FAILURE);
  GstBus *bus = gst_element_get_bus(pipeline);
  // No deadline of its own (valgrind is slow); meson's timeout catches a hang.
  GstMessage *msg = gst_bus_timed_pop_filtered(bus, GST_CLOCK_TIME_NONE,
                                               GstMessageType(GST_MESSAGE_EOS | GST_MESSAGE_ERROR));
  fail_unless(msg != NULL && GST_MESSAGE_TYPE(msg) == GST_MESSAGE_EOS);
  gst_message_unref(msg);
  gst_object_unref(bus);
  gst_element_set_state(pipeline, GST_STATE_NULL);
  gst_object_unref(pipeline);
  return count;
}

GST_START_TEST(test_crossing_swimmer) {
  const CrossingCount on = RunLateral(TRUE), off = RunLateral(FALSE);
  fail_unless_equals_int(on.frames, off.frames);
  fail_unless_equals_int(off.crossing, 0);
  // 6 s of the side-on diver; the stage needs 3 s of outline first.
  fail_unless(on.crossing_on_diver >= 30, "crossing candidates on the diver: %d of %d frames",
              on.crossing_on_diver, on.frames);
  fail_unless(on.crossing_on_diver * 10 >= on.crossing * 9,
              "%d of %d crossing candidates off the diver", on.crossing - on.crossing_on_diver,
              on.crossing);
}
GST_END_TEST;

GST_START_TEST(test_properties_round_trip) {
  GstElement *e = gst_element_factory_make("fouriergait", NULL);
  g_object_set(e, "cell-width", 96, "cell-height", 64, "cell-fraction", 0.2, "overlap", 0.25,
               "window", 2.0, "decay", 0.5, "min-frequency", 0.8, "max-frequency", 2.5,
               "common-mode-rejection", FALSE, "detrend", FALSE, "interval", 7u, "threshold", 0.4,
               "min-amplitude", 1.5, "max-candidates", 3u, "export-grid", TRUE, "post-messages",
               FALSE, "post-spectrum", TRUE, "export-spectrum", TRUE, "crossing", FALSE,
               "crossing-window", 4.5, NULL);
  gint cw, ch;
  gdouble cf, ov, win, dec, fmin, fmax, thr, amp;
  gboolean cmr, det, grid, msgs, spec, xspec, crossing;
  gdouble crossing_window;
  guint interval, maxc;
  g_object_get(e, "cell-width", &cw, "cell-height", &ch, "cell-fraction", &cf, "overlap", &ov,
               "window", &win, "decay", &dec, "min-frequency", &fmin, "max-frequency", &fmax,
               "common-mode-rejection", &cmr, "detrend", &det, "interval", &interval, "threshold",
               &thr, "min-amplitude", &amp, "max-candidates", &maxc, "export-grid", &grid,
               "post-messages", &msgs, "post-spectrum", &spec, "export-spectrum", &xspec,
               "crossing", &crossing, "crossing-window", &crossing_window, NULL);
  fail_unless(cw == 96 && ch == 64 && interval == 7 && maxc == 3);
  fail_unless(cf == 0.2 && ov == 0.25 && win == 2.0 && dec == 0.5 && fmin == 0.8 && fmax == 2.5);
  fail_unless(thr == 0.4 && amp == 1.5);
  fail_unless(!cmr && !det && grid && !msgs && spec && xspec);
  fail_unless(!crossing && crossing_window == 4.5);
  gst_object_unref(e);
}
GST_END_TEST;

GST_START_TEST(test_undersized_buffer_passes_untouched) {
  constexpr int kW = 160, kH = 120;
  GaitScene scene = KickScene(kW, kH);
  GstHarness *h = Harness(Caps("GRAY8", kW, kH, "30/1"));
  GstVideoInfo info;
  gst_video_info_set_format(&info, GST_VIDEO_FORMAT_GRAY8, kW, kH);
  std::vector<uint8_t> gray(kW * kH);
  auto good = [&](int i) {
    scene.Render(i / 30.0, gray.data(), kW);
    GstBuffer *buf = gst_buffer_new_allocate(NULL, GST_VIDEO_INFO_SIZE(&info), NULL);
    GstVideoFrame frame;
    fail_unless(gst_video_frame_map(&frame, &info, buf, GST_MAP_WRITE));
    divertrack_test::FillFrameFromGray(&frame, gray.data(), kW);
    gst_video_frame_unmap(&frame);
    GST_BUFFER_PTS(buf) = gst_util_uint64_scale(i, GST_SECOND, 30);
    return buf;
  };
  // The 1 s window fills on the 30th frame.
  divertrack_test::CheckUndersizedBuffersPassUntouched(h, good, 30, GST_DIVER_META_SECTION_GAIT);
  gst_harness_teardown(h);
}
GST_END_TEST;

static Suite *fouriergait_suite(void) {
  Suite *s = suite_create("fouriergait");
  TCase *tc = tcase_create("general");
  tcase_set_timeout(tc, 300);
  suite_add_tcase(s, tc);
  tcase_add_test(tc, test_finds_the_kicking_patch);
  tcase_add_test(tc, test_static_and_noise_scenes_give_nothing);
  tcase_add_test(tc, test_uniform_frames_score_nothing);
  tcase_add_test(tc, test_gap_and_renegotiation_restart_the_window);
  tcase_add_test(tc, test_global_flicker_rejected);
  tcase_add_test(tc, test_every_format_gives_the_same_best_cell);
  tcase_add_test(tc, test_interval_reproduces_the_paper);
  tcase_add_test(tc, test_variable_framerate_uses_timestamps);
  tcase_add_test(tc, test_jittered_timestamps_keep_the_window);
  tcase_add_test(tc, test_buffers_without_timestamps);
  tcase_add_test(tc, test_stray_timestamp_keeps_the_window);
  tcase_add_test(tc, test_flush_and_discont_restart_the_window);
  tcase_add_test(tc, test_frame_smaller_than_a_cell_warns);
  tcase_add_test(tc, test_undersized_buffer_passes_untouched);
  tcase_add_test(tc, test_cells_past_the_memory_budget_warn_once);
  tcase_add_test(tc, test_invalid_band_warns_and_keeps_the_last_valid);
  tcase_add_test(tc, test_pixels_pass_through_without_a_copy);
  tcase_add_test(tc, test_message_and_spectrum);
  tcase_add_test(tc, test_grid_export);
  tcase_add_test(tc, test_crossing_swimmer);
  tcase_add_test(tc, test_properties_round_trip);
  return s;
}

GST_CHECK_MAIN(fouriergait);
