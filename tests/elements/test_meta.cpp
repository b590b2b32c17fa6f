// GstDiverMeta: accessors, COPY, and the video SCALE transform through videoscale.
#include <gst/check/gstcheck.h>
#include <gst/check/gstharness.h>
#include <gst/video/video.h>

#include "gstdivermeta.h"

static GstDiverGaitCandidate make_candidate(gint x, gint y, gint w, gint h, gdouble score) {
  GstDiverGaitCandidate c = {};
  c.box.x = x;
  c.box.y = y;
  c.box.w = w;
  c.box.h = h;
  c.score = score;
  c.frequency = 1.4;
  c.energy = 2.0;
  return c;
}

static void fill_all_sections(GstDiverMeta *meta) {
  GstDiverGaitCandidate a = make_candidate(270, 180, 180, 120, 0.8);
  GstDiverGaitCandidate b = make_candidate(0, 0, 260, 60, 0.3);
  b.kind = GST_DIVER_GAIT_KIND_CROSSING;
  gst_diver_meta_begin_gait(meta);
  fail_unless(gst_diver_meta_add_gait_candidate(meta, &a));
  fail_unless(gst_diver_meta_add_gait_candidate(meta, &b));
  GstDiverGaitGrid grid = {7, 7, 0.0, 0.0, 90.0, 60.0, 180.0, 120.0};
  gfloat scores[49];
  for (int i = 0; i < 49; i++)
    scores[i] = i / 49.0f;
  gst_diver_meta_set_gait_grid(meta, &grid, scores);
  const gfloat spectrum[5] = {0.0f, 0.5f, 2.0f, 0.7f, 0.1f};
  gst_diver_meta_set_gait_spectrum(meta, 0.25, spectrum, 5);

  GstDiverBlob blob = {};
  blob.box = {310, 230, 40, 26};
  blob.cx = 330.0;
  blob.cy = 243.0;
  blob.area = 800;
  blob.r = 220;
  gst_diver_meta_begin_blobs(meta);
  fail_unless(gst_diver_meta_add_blob(meta, &blob));

  GstDiverTrack track = {};
  track.state = GST_DIVER_TRACK_STATE_TRACKING;
  track.box = {300, 180, 90, 70};
  track.cx = 345.0;
  track.cy = 215.0;
  track.vx = 10.0;
  track.vy = -4.0;
  track.confidence = 0.9;
  track.source = GST_DIVER_TRACK_SOURCE_FUSED;
  track.id = 3;
  gst_diver_meta_set_track(meta, &track);

  GstDiverTruth truth = {};
  truth.diver = {280, 160, 120, 200};
  truth.fins = {290, 300, 100, 60};
  truth.kicking = TRUE;
  truth.visible = TRUE;
  truth.has_buddy = TRUE;
  truth.buddy_visible = TRUE;
  truth.buddy = {420, 180, 100, 160};
  truth.has_poses = TRUE;
  truth.diver_pose = {0.5, 3.5, 12.8, 0.1};
  gst_diver_meta_set_truth(meta, &truth);
}

GST_START_TEST(test_accessors) {
  GstBuffer *buf = gst_buffer_new_allocate(NULL, 16, NULL);
  fail_unless(gst_buffer_get_diver_meta(buf) == NULL);
  GstDiverMeta *meta = gst_buffer_add_diver_meta(buf);
  fail_unless(meta != NULL);
  fail_unless(gst_buffer_get_or_add_diver_meta(buf) == meta, "one meta per buffer");
  fail_if(gst_diver_meta_has_section(meta, GST_DIVER_META_SECTION_GAIT));
  fail_unless(gst_diver_meta_get_track(meta) == NULL);
  fill_all_sections(meta);
  fail_unless(gst_diver_meta_has_section(meta, GST_DIVER_META_SECTION_GAIT));
  fail_unless(gst_diver_meta_has_section(meta, GST_DIVER_META_SECTION_TRUTH));
  fail_unless_equals_int(gst_diver_meta_get_n_gait_candidates(meta), 2);
  fail_unless_equals_float(gst_diver_meta_get_gait_candidate(meta, 0)->score, 0.8);
  fail_unless(gst_diver_meta_get_gait_candidate(meta, 2) == NULL);
  guint n = 0;
  const gfloat *scores = gst_diver_meta_get_gait_scores(meta, &n);
  fail_unless_equals_int(n, 49);
  fail_unless_equals_float(scores[48], 48 / 49.0f);
  fail_unless_equals_string(gst_diver_track_state_get_nick(gst_diver_meta_get_track(meta)->state),
                            "tracking");

  for (int i = 0; i < GST_DIVER_META_MAX_GAIT_CANDIDATES; i++) {
    GstDiverGaitCandidate c = make_candidate(i, i, 10, 10, 0.1);
    gst_diver_meta_add_gait_candidate(meta, &c);
  }
  fail_unless_equals_int(gst_diver_meta_get_n_gait_candidates(meta),
                         GST_DIVER_META_MAX_GAIT_CANDIDATES);
  gst_diver_meta_begin_gait(meta);
  fail_unless_equals_int(gst_diver_meta_get_n_gait_candidates(meta), 0);
  fail_unless(gst_diver_meta_get_gait_grid(meta) == NULL);
  gst_buffer_unref(buf);
}
GST_END_TEST;

GST_START_TEST(test_copy) {
  GstBuffer *buf = gst_buffer_new_allocate(NULL, 16, NULL);
  fill_all_sections(gst_buffer_add_diver_meta(buf));
  GstBuffer *copy = gst_buffer_copy(buf);
  gst_buffer_unref(buf);  // the copy must own its grid scores
  GstDiverMeta *meta = gst_buffer_get_diver_meta(copy);
  fail_unless(meta != NULL);
  fail_unless_equals_int(gst_diver_meta_get_n_gait_candidates(meta), 2);
  fail_unless_equals_int(gst_diver_meta_get_gait_candidate(meta, 0)->box.x, 270);
  fail_unless_equals_int(gst_diver_meta_get_gait_candidate(meta, 0)->kind,
                         GST_DIVER_GAIT_KIND_CELL);
  fail_unless_equals_int(gst_diver_meta_get_gait_candidate(meta, 1)->kind,
                         GST_DIVER_GAIT_KIND_CROSSING);
  guint n = 0;
  const gfloat *scores = gst_diver_meta_get_gait_scores(meta, &n);
  fail_unless_equals_int(n, 49);
  fail_unless_equals_float(scores[10], 10 / 49.0f);
  fail_unless_equals_int(gst_diver_meta_get_track(meta)->id, 3);
  fail_unless(gst_diver_meta_get_truth(meta)->kicking);
  gdouble bin_hz = 0;
  guint bins = 0;
  const gfloat *spectrum = gst_diver_meta_get_gait_spectrum(meta, &bin_hz, &bins);
  fail_unless(spectrum != NULL && bins == 5 && bin_hz == 0.25);
  fail_unless_equals_float(spectrum[2], 2.0f);
  gst_buffer_unref(copy);
}
GST_END_TEST;

static void check_box(const GstVideoRectangle *r, gint x, gint y, gint w, gint h) {
  fail_unless(r->x == x && r->y == y && r->w == w && r->h == h,
              "box %d,%d %dx%d, expected %d,%d %dx%d", r->x, r->y, r->w, r->h, x, y, w, h);
}

// videoscale from 720x480 to 360x240, and a grey I420 frame to push through it.
static GstHarness *videoscale_halving(void) {
  GstHarness *h = gst_harness_new("videoscale");
  gst_harness_set_caps_str(h, "video/x-raw,format=I420,width=720,height=480,framerate=30/1",
                           "video/x-raw,format=I420,width=360,height=240,framerate=30/1");
  return h;
}

static GstBuffer *grey_frame_720x480(void) {
  GstVideoInfo info;
  gst_video_info_set_format(&info, GST_VIDEO_FORMAT_I420, 720, 480);
  GstBuffer *in = gst_buffer_new_allocate(NULL, GST_VIDEO_INFO_SIZE(&info), NULL);
  gst_buffer_memset(in, 0, 0x80, GST_VIDEO_INFO_SIZE(&info));
  return in;
}

GST_START_TEST(test_videoscale_scales_every_box) {
  GstHarness *h = videoscale_halving();
  GstBuffer *in = grey_frame_720x480();
  fill_all_sections(gst_buffer_add_diver_meta(in));
  fail_unless_equals_int(gst_harness_push(h, in), GST_FLOW_OK);

  GstBuffer *out = gst_harness_pull(h);
  GstDiverMeta *meta = gst_buffer_get_diver_meta(out);
  fail_unless(meta != NULL, "videoscale dropped GstDiverMeta");
  check_box(&gst_diver_meta_get_gait_candidate(meta, 0)->box, 135, 90, 90, 60);
  check_box(&gst_diver_meta_get_gait_candidate(meta, 1)->box, 0, 0, 130, 30);
  fail_unless_equals_int(gst_diver_meta_get_gait_candidate(meta, 0)->kind,
                         GST_DIVER_GAIT_KIND_CELL);
  fail_unless_equals_int(gst_diver_meta_get_gait_candidate(meta, 1)->kind,
                         GST_DIVER_GAIT_KIND_CROSSING);
  fail_unless_equals_float(gst_diver_meta_get_gait_candidate(meta, 0)->frequency, 1.4);
  const GstDiverGaitGrid *grid = gst_diver_meta_get_gait_grid(meta);
  fail_unless(grid != NULL);
  fail_unless_equals_float(grid->step_x, 45.0);
  fail_unless_equals_float(grid->cell_height, 60.0);
  const GstDiverBlob *blob = gst_diver_meta_get_blob(meta, 0);
  check_box(&blob->box, 155, 115, 20, 13);
  fail_unless_equals_float(blob->cx, 165.0);
  fail_unless_equals_int(blob->area, 200);
  const GstDiverTrack *track = gst_diver_meta_get_track(meta);
  check_box(&track->box, 150, 90, 45, 35);
  fail_unless_equals_float(track->cx, 172.5);
  fail_unless_equals_float(track->vx, 5.0);
  fail_unless_equals_float(track->confidence, 0.9);
  const GstDiverTruth *truth = gst_diver_meta_get_truth(meta);
  check_box(&truth->diver, 140, 80, 60, 100);
  check_box(&truth->fins, 145, 150, 50, 30);
  check_box(&truth->buddy, 210, 90, 50, 80);
  fail_unless(truth->has_buddy && truth->buddy_visible && truth->has_poses);
  fail_unless(truth->diver_pose.y == 3.5);  // world poses are not pixels: never scaled
  gst_buffer_unref(out);
  gst_harness_teardown(h);
}
GST_END_TEST;

// Several divers' tracks: the first is the followed diver's (what a one-track reader gets),
// set replaces them all, add stops at the maximum, and COPY and SCALE carry every one.
GST_START_TEST(test_several_tracks) {
  GstHarness *h = videoscale_halving();
  GstBuffer *in = grey_frame_720x480();
  GstDiverMeta *meta = gst_buffer_add_diver_meta(in);
  fail_unless_equals_int(gst_diver_meta_get_n_tracks(meta), 0);
  fail_unless(gst_diver_meta_get_nth_track(meta, 0) == NULL);
  GstDiverTrack t = {};
  t.state = GST_DIVER_TRACK_STATE_TRACKING;
  for (guint i = 0; i < GST_DIVER_META_MAX_TRACKS; i++) {
    t.id = 10 + i;
    t.box = {int(100 * i), 40, 80, 60};
    t.cx = 100.0 * i + 40;
    fail_unless(gst_diver_meta_add_track(meta, &t));
  }
  t.id = 99;
  fail_if(gst_diver_meta_add_track(meta, &t), "more than GST_DIVER_META_MAX_TRACKS");
  fail_unless_equals_int(gst_diver_meta_get_n_tracks(meta), GST_DIVER_META_MAX_TRACKS);
  fail_unless_equals_int(gst_diver_meta_get_track(meta)->id, 10);

  fail_unless_equals_int(gst_harness_push(h, in), GST_FLOW_OK);
  GstBuffer *out = gst_harness_pull(h);
  const GstDiverMeta *scaled = gst_buffer_get_diver_meta(out);
  fail_unless_equals_int(gst_diver_meta_get_n_tracks(scaled), GST_DIVER_META_MAX_TRACKS);
  for (guint i = 0; i < GST_DIVER_META_MAX_TRACKS; i++) {
    const GstDiverTrack *s = gst_diver_meta_get_nth_track(scaled, i);
    fail_unless_equals_int(s->id, 10 + i);
    check_box(&s->box, 50 * i, 20, 40, 30);
    fail_unless_equals_float(s->cx, 50.0 * i + 20);
  }
  gst_buffer_unref(out);
  gst_harness_teardown(h);

  GstBuffer *buf = gst_buffer_new_allocate(NULL, 16, NULL);
  meta = gst_buffer_add_diver_meta(buf);
  fail_unless(gst_diver_meta_add_track(meta, &t));
  fail_unless(gst_diver_meta_add_track(meta, &t));
  t.id = 5;
  gst_diver_meta_set_track(meta, &t);
  fail_unless_equals_int(gst_diver_meta_get_n_tracks(meta), 1);
  fail_unless_equals_int(gst_diver_meta_get_track(meta)->id, 5);
  GstBuffer *copy = gst_buffer_copy(buf);
  fail_unless_equals_int(gst_diver_meta_get_n_tracks(gst_buffer_get_diver_meta(copy)), 1);
  gst_buffer_unref(copy);
  gst_buffer_unref(buf);
}
GST_END_TEST;

// A coasting track may reach past the frame's edge: its edges round like the others.
GST_START_TEST(test_videoscale_rounds_edges_past_the_frame) {
  GstHarness *h = videoscale_halving();
  GstBuffer *in = grey_frame_720x480();
  GstDiverTrack track = {};
  track.state = GST_DIVER_TRACK_STATE_COASTING;
  track.box = {-4, -7, 10, 20};
  gst_diver_meta_set_track(gst_buffer_add_diver_meta(in), &track);
  fail_unless_equals_int(gst_harness_push(h, in), GST_FLOW_OK);
  GstBuffer *out = gst_harness_pull(h);
  const GstDiverTrack *scaled = gst_diver_meta_get_track(gst_buffer_get_diver_meta(out));
  fail_unless(scaled != NULL);
  // Edges -2.0 and 3.0 (x), -3.5 and 6.5 (y), each rounded half up.
  check_box(&scaled->box, -2, -3, 5, 10);
  gst_buffer_unref(out);
  gst_harness_teardown(h);
}
GST_END_TEST;

GST_START_TEST(test_videoconvert_keeps_meta) {
  GstHarness *h = gst_harness_new("videoconvert");
  gst_harness_set_caps_str(h, "video/x-raw,format=I420,width=64,height=48,framerate=30/1",
                           "video/x-raw,format=BGRx,width=64,height=48,framerate=30/1");
  GstVideoInfo info;
  gst_video_info_set_format(&info, GST_VIDEO_FORMAT_I420, 64, 48);
  GstBuffer *in = gst_buffer_new_allocate(NULL, GST_VIDEO_INFO_SIZE(&info), NULL);
  fill_all_sections(gst_buffer_add_diver_meta(in));
  fail_unless_equals_int(gst_harness_push(h, in), GST_FLOW_OK);
  GstBuffer *out = gst_harness_pull(h);
  GstDiverMeta *meta = gst_buffer_get_diver_meta(out);
  fail_unless(meta != NULL, "videoconvert dropped GstDiverMeta");
  check_box(&gst_diver_meta_get_gait_candidate(meta, 0)->box, 270, 180, 180, 120);
  gst_buffer_unref(out);
  gst_harness_teardown(h);
}
GST_END_TEST;

GST_START_TEST(test_api_tags) {
  fail_unless(gst_meta_api_type_has_tag(GST_DIVER_META_API_TYPE,
                                        g_quark_from_static_string(GST_META_TAG_VIDEO_STR)));
  fail_unless(gst_meta_api_type_has_tag(GST_DIVER_META_API_TYPE,
                                        g_quark_from_static_string(GST_META_TAG_VIDEO_SIZE_STR)));
  fail_unless(G_TYPE_IS_ENUM(GST_TYPE_DIVER_TRACK_STATE));
  fail_unless(G_TYPE_IS_FLAGS(GST_TYPE_DIVER_META_SECTIONS));
  fail_unless(G_TYPE_IS_ENUM(GST_TYPE_DIVER_GAIT_KIND));
  GEnumClass *kinds = G_ENUM_CLASS(g_type_class_ref(GST_TYPE_DIVER_GAIT_KIND));
  fail_unless_equals_int(g_enum_get_value_by_nick(kinds, "cell")->value, GST_DIVER_GAIT_KIND_CELL);
  fail_unless_equals_int(g_enum_get_value_by_nick(kinds, "crossing")->value,
                         GST_DIVER_GAIT_KIND_CROSSING);
  g_type_class_unref(kinds);
  fail_unless_equals_string(gst_diver_gait_kind_get_nick(GST_DIVER_GAIT_KIND_CROSSING), "crossing");
}
GST_END_TEST;

// No path hands out a writable meta of a buffer that is not writable: adding fails with a
// critical whether or not the buffer has a meta, and so does adding a second meta.
GST_START_TEST(test_add_needs_a_writable_buffer) {
  GstBuffer *buf = gst_buffer_new_allocate(NULL, 16, NULL);
  GstBuffer *shared = gst_buffer_ref(buf);
  fail_if(gst_buffer_is_writable(buf));
  ASSERT_CRITICAL(fail_unless(gst_buffer_add_diver_meta(buf) == NULL));
  ASSERT_CRITICAL(fail_unless(gst_buffer_get_or_add_diver_meta(buf) == NULL));
  fail_unless(gst_buffer_get_diver_meta(buf) == NULL);
  gst_buffer_unref(shared);

  GstDiverMeta *meta = gst_buffer_add_diver_meta(buf);
  fail_unless(meta != NULL);
  ASSERT_CRITICAL(fail_unless(gst_buffer_add_diver_meta(buf) == NULL, "a second meta"));
  shared = gst_buffer_ref(buf);
  ASSERT_CRITICAL(fail_unless(gst_buffer_get_or_add_diver_meta(buf) == NULL,
                              "a writable meta of a shared buffer"));
  fail_unless(gst_buffer_get_diver_meta(buf) == meta, "readers still get it");
  gst_buffer_unref(shared);
  gst_buffer_unref(buf);
}
GST_END_TEST;

// get-or-add finds the meta an upstream element added, with its sections, and adds one to a
// buffer without.
GST_START_TEST(test_get_or_add_returns_the_existing_meta) {
  GstBuffer *buf = gst_buffer_new_allocate(NULL, 16, NULL);
  GstDiverMeta *added = gst_buffer_get_or_add_diver_meta(buf);
  fail_unless(added != NULL && gst_buffer_get_diver_meta(buf) == added);
  fill_all_sections(added);
  GstDiverMeta *again = gst_buffer_get_or_add_diver_meta(buf);
  fail_unless(again == added);
  fail_unless(gst_diver_meta_has_section(again, GST_DIVER_META_SECTION_TRUTH));
  fail_unless_equals_int(gst_diver_meta_get_n_gait_candidates(again), 2);
  gst_buffer_unref(buf);
}
GST_END_TEST;

// The colour tracker's debug mask: copied with the meta, resampled by videoscale.
GST_START_TEST(test_blob_mask) {
  GstBuffer *buf = gst_buffer_new();
  GstDiverMeta *meta = gst_buffer_add_diver_meta(buf);
  guint w = 9, h = 9, stride = 9;
  fail_unless(gst_diver_meta_get_blob_mask(meta, &w, &h, &stride) == NULL);
  fail_unless(w == 0 && h == 0 && stride == 0);
  // 360x240 mask (a 720x480 frame at half resolution) in a padded buffer: left half set.
  const guint mw = 360, mh = 240, mstride = 368;
  guint8 *mask = (guint8 *)g_malloc0(mstride * mh);
  for (guint y = 0; y < mh; y++)
    for (guint x = 0; x < mw / 2; x++)
      mask[y * mstride + x] = 255;
  for (guint y = 0; y < mh; y++)
    mask[y * mstride + mw] = 77;  // padding must not be read
  gst_diver_meta_set_blob_mask(meta, mw, mh, mask, mstride);
  g_free(mask);
  const guint8 *got = gst_diver_meta_get_blob_mask(meta, &w, &h, &stride);
  fail_unless(got != NULL && w == mw && h == mh && stride >= mw);
  fail_unless(got[10 * stride + 179] == 255 && got[10 * stride + 180] == 0);
  fail_unless(gst_diver_meta_has_section(meta, GST_DIVER_META_SECTION_BLOBS));

  GstBuffer *copy = gst_buffer_copy(buf);
  GstDiverMeta *cmeta = gst_buffer_get_diver_meta(copy);
  const guint8 *cgot = gst_diver_meta_get_blob_mask(cmeta, &w, &h, &stride);
  fail_unless(cgot != NULL && cgot != got, "the copy shares the mask");
  fail_unless(w == mw && h == mh && cgot[5 * stride + 100] == 255);
  gst_buffer_unref(copy);

  // begin_blobs empties the section, mask included.
  gst_diver_meta_begin_blobs(meta);
  fail_unless(gst_diver_meta_get_blob_mask(meta, NULL, NULL, NULL) == NULL);
  gst_buffer_unref(buf);

  GstHarness *hs = gst_harness_new("videoscale");
  gst_harness_set_caps_str(hs, "video/x-raw,format=I420,width=720,height=480,framerate=30/1",
                           "video/x-raw,format=I420,width=360,height=240,framerate=30/1");
  GstVideoInfo info;
  gst_video_info_set_format(&info, GST_VIDEO_FORMAT_I420, 720, 480);
  GstBuffer *in = gst_buffer_new_allocate(NULL, GST_VIDEO_INFO_SIZE(&info), NULL);
  gst_buffer_memset(in, 0, 0x80, GST_VIDEO_INFO_SIZE(&info));
  mask = (guint8 *)g_malloc0(mw * mh);
  for (guint y = 0; y < mh; y++)
    for (guint x = 0; x < mw / 2; x++)
      mask[y * mw + x] = 255;
  gst_diver_meta_set_blob_mask(gst_buffer_add_diver_meta(in), mw, mh, mask, mw);
  g_free(mask);
  fail_unless_equals_int(gst_harness_push(hs, in), GST_FLOW_OK);
  GstBuffer *out = gst_harness_pull(hs);
  got = gst_diver_meta_get_blob_mask(gst_buffer_get_diver_meta(out), &w, &h, &stride);
  fail_unless(got != NULL, "videoscale dropped the mask");
  fail_unless_equals_int(w, 180);
  fail_unless_equals_int(h, 120);
  fail_unless(got[60 * stride + 89] == 255 && got[60 * stride + 90] == 0, "the mask's edge moved");
  gst_buffer_unref(out);
  gst_harness_teardown(hs);
}
GST_END_TEST;

static Suite *diver_meta_suite(void) {
  Suite *s = suite_create("divermeta");
  TCase *tc = tcase_create("general");
  suite_add_tcase(s, tc);
  tcase_add_test(tc, test_accessors);
  tcase_add_test(tc, test_copy);
  tcase_add_test(tc, test_videoscale_scales_every_box);
  tcase_add_test(tc, test_videoscale_rounds_edges_past_the_frame);
  tcase_add_test(tc, test_several_tracks);
  tcase_add_test(tc, test_videoconvert_keeps_meta);
  tcase_add_test(tc, test_api_tags);
  tcase_add_test(tc, test_add_needs_a_writable_buffer);
  tcase_add_test(tc, test_get_or_add_returns_the_existing_meta);
  tcase_add_test(tc, test_blob_mask);
  return s;
}

GST_CHECK_MAIN(diver_meta);
