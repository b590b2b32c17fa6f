// diverfuse through GstHarness: evidence in the meta in, track section, ROI meta and
// diver-location messages out.
#include <gst/check/gstcheck.h>
#include <gst/check/gstharness.h>
#include <gst/video/video.h>

#include <cmath>
#include <initializer_list>

#include "gstdivermeta.h"
#include "undersized_buffer.h"

namespace {

constexpr int kW = 720, kH = 480;

// Frame `frame` of a 30 fps stream, with an empty meta for the evidence.
GstBuffer *FrameBuffer(int frame, GstDiverMeta **meta) {
  GstBuffer *buf = gst_buffer_new_allocate(NULL, kW * kH, NULL);
  GST_BUFFER_PTS(buf) = frame * GST_SECOND / 30;
  GST_BUFFER_DURATION(buf) = GST_SECOND / 30;
  *meta = gst_buffer_add_diver_meta(buf);
  return buf;
}

// One frame of evidence: the diver's kick at (300, 290) with its fin blob, a plant kicking
// at (600, 100) with no colour, and a sponge of the fin colour at (100, 420).
GstBuffer *EvidenceBuffer(int frame, bool with_diver = true, double kick_score = 0.7,
                          double fin_area = 830) {
  GstDiverMeta *meta;
  GstBuffer *buf = FrameBuffer(frame, &meta);
  gst_diver_meta_begin_gait(meta);
  GstDiverGaitCandidate plant = {};
  plant.box = {510, 40, 180, 120};
  plant.score = 0.8;
  gst_diver_meta_add_gait_candidate(meta, &plant);
  if (with_diver) {
    GstDiverGaitCandidate kick = {};
    kick.box = {210, 230, 180, 120};
    kick.score = kick_score;
    gst_diver_meta_add_gait_candidate(meta, &kick);
  }
  gst_diver_meta_begin_blobs(meta);
  GstDiverBlob sponge = {};
  sponge.box = {75, 400, 50, 40};
  sponge.cx = 100;
  sponge.cy = 420;
  sponge.area = 1600;
  gst_diver_meta_add_blob(meta, &sponge);
  if (with_diver) {
    GstDiverBlob fin = {};
    fin.box = {285, 292, 40, 26};
    fin.cx = 305;
    fin.cy = 305;
    // A kicking fin's apparent area swings (a static blob is not taken for a fin).
    fin.area = guint(fin_area * (1.0 + 0.4 * std::sin(2 * M_PI * 1.5 * frame / 30.0)));
    gst_diver_meta_add_blob(meta, &fin);
  }
  return buf;
}

GstHarness *Harness() {
  GstHarness *h = gst_harness_new("diverfuse");
  gst_harness_set_src_caps_str(h, "video/x-raw,format=GRAY8,width=720,height=480,framerate=30/1");
  return h;
}

}  // namespace

GST_START_TEST(test_track_roi_and_message) {
  GstHarness *h = Harness();
  GstBus *bus = gst_bus_new();
  gst_element_set_bus(h->element, bus);
  GstBuffer *out = NULL;
  for (int i = 0; i < 30; ++i) {
    gst_harness_push(h, EvidenceBuffer(i));
    if (out)
      gst_buffer_unref(out);
    out = gst_harness_pull(h);
  }
  GstDiverMeta *meta = gst_buffer_get_diver_meta(out);
  const GstDiverTrack *track = gst_diver_meta_get_track(meta);
  fail_unless(track != NULL);
  fail_unless_equals_int(track->state, GST_DIVER_TRACK_STATE_TRACKING);
  fail_unless_equals_int(track->source, GST_DIVER_TRACK_SOURCE_FUSED);
  fail_unless(std::fabs(track->cx - 305) < 10 && std::fabs(track->cy - 305) < 10,
              "track at %.1f,%.1f", track->cx, track->cy);
  fail_unless(track->confidence > 0.5 && track->confidence <= 1.0);
  fail_unless_equals_int(track->id, 1);

  GstVideoRegionOfInterestMeta *roi = gst_buffer_get_video_region_of_interest_meta_id(out, 1);
  fail_unless(roi != NULL, "no ROI meta with the track id");
  fail_unless_equals_string(g_quark_to_string(roi->roi_type), "diver");
  fail_unless_equals_int(roi->x, track->box.x);
  fail_unless_equals_int(roi->w, track->box.w);
  GstStructure *param = gst_video_region_of_interest_meta_get_param(roi, "diver");
  fail_unless(param != NULL);
  fail_unless_equals_string(gst_structure_get_string(param, "state"), "tracking");
  gst_buffer_unref(out);

  int locations = 0;
  GstMessage *msg, *last = NULL;
  while ((msg = gst_bus_pop_filtered(bus, GST_MESSAGE_ELEMENT))) {
    if (gst_structure_has_name(gst_message_get_structure(msg), "diver-location")) {
      locations++;
      if (last)
        gst_message_unref(last);
      last = msg;
    } else {
      gst_message_unref(msg);
    }
  }
  fail_unless_equals_int(locations, 30);  // one per buffer, tracked or not
  const GstStructure *s = gst_message_get_structure(last);
  fail_unless_equals_string(gst_structure_get_string(s, "state"), "tracking");
  fail_unless_equals_string(gst_structure_get_string(s, "source"), "fused");
  for (const char *f : {"timestamp", "stream-time", "running-time", "duration", "x", "y", "w", "h",
                        "cx", "cy", "vx", "vy", "confidence", "id", "valid"})
    fail_unless(gst_structure_has_field(s, f), "diver-location lacks %s", f);
  gst_message_unref(last);
  gst_element_set_bus(h->element, NULL);
  gst_object_unref(bus);
  gst_harness_teardown(h);
}
GST_END_TEST;

GST_START_TEST(test_searching_without_evidence_and_no_roi) {
  GstHarness *h = Harness();
  for (int i = 0; i < 10; ++i) {
    GstBuffer *buf = gst_buffer_new_allocate(NULL, kW * kH, NULL);
    GST_BUFFER_PTS(buf) = i * GST_SECOND / 30;
    gst_harness_push(h, buf);
    GstBuffer *out = gst_harness_pull(h);
    GstDiverMeta *meta = gst_buffer_get_diver_meta(out);
    fail_unless(meta != NULL);
    fail_unless_equals_int(gst_diver_meta_get_track(meta)->state, GST_DIVER_TRACK_STATE_SEARCHING);
    fail_unless(gst_buffer_get_video_region_of_interest_meta(out) == NULL);
    gst_buffer_unref(out);
  }
  gst_harness_teardown(h);
}
GST_END_TEST;

GST_START_TEST(test_lost_after_coast_time_and_flush_resets) {
  GstHarness *h = Harness();
  // Shorter than this still diver's box allows a coast: coast-time is what ends it.
  g_object_set(h->element, "coast-time", 0.1, NULL);
  int i = 0;
  for (; i < 30; ++i)
    gst_buffer_unref(gst_harness_push_and_pull(h, EvidenceBuffer(i)));
  int coasting = 0;
  GstDiverTrackState state = GST_DIVER_TRACK_STATE_TRACKING;
  for (; i < 60; ++i) {
    GstBuffer *out = gst_harness_push_and_pull(h, EvidenceBuffer(i, false));
    state = gst_diver_meta_get_track(gst_buffer_get_diver_meta(out))->state;
    if (state == GST_DIVER_TRACK_STATE_COASTING)
      coasting++;
    gst_buffer_unref(out);
  }
  fail_unless(coasting >= 2 && coasting <= 4, "coasted %d frames", coasting);
  fail_unless_equals_int(state, GST_DIVER_TRACK_STATE_LOST);

  for (; i < 70; ++i)
    gst_buffer_unref(gst_harness_push_and_pull(h, EvidenceBuffer(i)));
  fail_unless(gst_harness_push_event(h, gst_event_new_flush_start()));
  fail_unless(gst_harness_push_event(h, gst_event_new_flush_stop(TRUE)));
  GstSegment segment;
  gst_segment_init(&segment, GST_FORMAT_TIME);
  fail_unless(gst_harness_push_event(h, gst_event_new_segment(&segment)));
  GstBuffer *out = gst_harness_push_and_pull(h, EvidenceBuffer(0));
  const GstDiverTrack *t = gst_diver_meta_get_track(gst_buffer_get_diver_meta(out));
  fail_if(t->state == GST_DIVER_TRACK_STATE_TRACKING, "a flush must restart the track");
  gst_buffer_unref(out);
  gst_harness_teardown(h);
}
GST_END_TEST;

GST_START_TEST(test_modes) {
  // The single cues see the diver's kick and fins clearly weaker than the plant and the
  // sponge (under 0.8 of them), so each takes its own distractor rather than calling the two
  // ambiguous. Fused sees the diver's kick among the strongest (0.7 of the plant's 0.8):
  // where the kick on the fins is always clearly weaker than another, the stream's cues do
  // not agree and fused starts nothing (test_diver_tracker.cpp).
  struct {
    const char *mode;
    double cx, kick;
  } cases[] = {{"fused", 305, 0.7}, {"gait-only", 600, 0.6}, {"color-only", 100, 0.6}};
  for (auto &c : cases) {
    GstHarness *h = Harness();
    gst_util_set_object_arg(G_OBJECT(h->element), "mode", c.mode);
    GstBuffer *out = NULL;
    for (int i = 0; i < 30; ++i) {
      if (out)
        gst_buffer_unref(out);
      out = gst_harness_push_and_pull(h, EvidenceBuffer(i, true, c.kick, 600));
    }
    const GstDiverTrack *t = gst_diver_meta_get_track(gst_buffer_get_diver_meta(out));
    fail_unless(t->state == GST_DIVER_TRACK_STATE_TRACKING, "%s: state %d", c.mode, t->state);
    fail_unless(std::fabs(t->cx - c.cx) < 12, "%s: track at %.1f, expected %.1f", c.mode, t->cx,
                c.cx);
    gst_buffer_unref(out);
    gst_harness_teardown(h);
  }
}
GST_END_TEST;

GST_START_TEST(test_properties_round_trip) {
  GstElement *e = gst_element_factory_make("diverfuse", NULL);
  gst_util_set_object_arg(G_OBJECT(e), "mode", "gait-only");
  g_object_set(e, "coast-time", 3.5, "gate", 2.5, "gait-memory", 0.7, "confirm-hits", 5u,
               "min-blob-area", 0.01, "roi-type", "person", "post-messages", FALSE, NULL);
  gint mode;
  gdouble coast, gate, memory, area;
  guint hits;
  gchar *roi;
  gboolean post;
  g_object_get(e, "mode", &mode, "coast-time", &coast, "gate", &gate, "gait-memory", &memory,
               "confirm-hits", &hits, "min-blob-area", &area, "roi-type", &roi, "post-messages",
               &post, NULL);
  fail_unless_equals_int(mode, 1);
  fail_unless(coast == 3.5 && gate == 2.5 && memory == 0.7 && hits == 5 && area == 0.01 && !post);
  fail_unless_equals_string(roi, "person");
  g_free(roi);
  gst_object_unref(e);
}
GST_END_TEST;

// A frame where colour ran and saw nothing, and the gait section holds one silhouette-shaped
// candidate of the given kind at a position moving 50 px/s, with the cell lattice's geometry.
static GstBuffer *LoneGaitBuffer(int frame, GstDiverGaitKind kind) {
  const int w = 260, h = 60;
  GstDiverMeta *meta;
  GstBuffer *buf = FrameBuffer(frame, &meta);
  gst_diver_meta_begin_gait(meta);
  GstDiverGaitCandidate c = {};
  const int cx = 150 + 50 * frame / 30;
  c.box = {cx - w / 2, 200 - h / 2, w, h};
  c.score = 0.9;
  c.kind = kind;
  gst_diver_meta_add_gait_candidate(meta, &c);
  GstDiverGaitGrid grid = {};
  grid.columns = 7;
  grid.rows = 7;
  grid.step_x = 90;
  grid.step_y = 60;
  grid.cell_width = 180;
  grid.cell_height = 120;
  gst_diver_meta_set_gait_grid(meta, &grid, NULL);
  gst_diver_meta_begin_blobs(meta);
  return buf;
}

// Fused: a crossing swimmer's silhouette starts a track where colour sees nothing, a cell's
// kick does not. The kind decides, not the box: both have the same one.
GST_START_TEST(test_crossing_swimmer_starts_a_fused_track) {
  for (int cell = 0; cell < 2; ++cell) {
    GstHarness *h = Harness();
    gboolean tracked = FALSE;
    guint source = 0;
    for (int i = 0; i < 60; ++i) {
      gst_harness_push(
          h, LoneGaitBuffer(i, cell ? GST_DIVER_GAIT_KIND_CELL : GST_DIVER_GAIT_KIND_CROSSING));
      GstBuffer *out = gst_harness_pull(h);
      const GstDiverTrack *track = gst_diver_meta_get_track(gst_buffer_get_diver_meta(out));
      fail_unless(track != NULL);
      if (track->state == GST_DIVER_TRACK_STATE_TRACKING) {
        tracked = TRUE;
        source = track->source;
        fail_unless(i >= 30, "started after %d frames, before a second of crossing", i);
      }
      gst_buffer_unref(out);
    }
    fail_unless_equals_int(tracked, !cell);
    if (tracked)
      fail_unless_equals_int(source, GST_DIVER_TRACK_SOURCE_GAIT);
    gst_harness_teardown(h);
  }
}
GST_END_TEST;

GST_START_TEST(test_undersized_buffer_passes_untouched) {
  GstHarness *h = Harness();
  auto good = [](int i) { return EvidenceBuffer(i); };
  divertrack_test::CheckUndersizedBuffersPassUntouched(h, good, 1, GST_DIVER_META_SECTION_TRACK);
  gst_harness_teardown(h);
}
GST_END_TEST;

// A discont buffer that cannot be read still marks a break: the next good frame restarts.
GST_START_TEST(test_undersized_discont_buffer_restarts_the_track) {
  GstHarness *h = Harness();
  int i = 0;
  for (; i < 30; ++i)
    gst_buffer_unref(gst_harness_push_and_pull(h, EvidenceBuffer(i)));
  const guint8 byte = 0;
  GstBuffer *bad = gst_buffer_new_memdup(&byte, 1);
  GST_BUFFER_PTS(bad) = i++ * GST_SECOND / 30;
  GST_BUFFER_FLAG_SET(bad, GST_BUFFER_FLAG_DISCONT);
  gst_buffer_unref(gst_harness_push_and_pull(h, bad));
  GstBuffer *out = gst_harness_push_and_pull(h, EvidenceBuffer(i));
  const GstDiverTrack *t = gst_diver_meta_get_track(gst_buffer_get_diver_meta(out));
  fail_if(t->state == GST_DIVER_TRACK_STATE_TRACKING, "the discont was lost with its buffer");
  gst_buffer_unref(out);
  gst_harness_teardown(h);
}
GST_END_TEST;

static Suite *diverfuse_suite(void) {
  Suite *s = suite_create("diverfuse");
  TCase *tc = tcase_create("general");
  suite_add_tcase(s, tc);
  tcase_add_test(tc, test_track_roi_and_message);
  tcase_add_test(tc, test_searching_without_evidence_and_no_roi);
  tcase_add_test(tc, test_lost_after_coast_time_and_flush_resets);
  tcase_add_test(tc, test_modes);
  tcase_add_test(tc, test_properties_round_trip);
  tcase_add_test(tc, test_crossing_swimmer_starts_a_fused_track);
  tcase_add_test(tc, test_undersized_buffer_passes_untouched);
  tcase_add_test(tc, test_undersized_discont_buffer_restarts_the_track);
  return s;
}

GST_CHECK_MAIN(diverfuse);
