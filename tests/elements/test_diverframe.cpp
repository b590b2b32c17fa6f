// The glue between GstDiverMeta and the core's frame type (plugins/diverframe.h): every
// section written from a frame reads back the same, kinds included, and diverfuse's evidence
// marks exactly the crossing swimmers' candidates.
// The C++ headers first: check's fail() macro would break them.
#include "diverframe.h"

#include <cmath>

#include <gst/check/gstcheck.h>

using namespace divertrack;

static DiverFrame example_frame(void) {
  DiverFrame f;
  f.has_gait = f.has_blobs = true;
  f.gait.push_back({3, 2, {270, 180, 180, 120}, 0.8, 1.4, 2.0, GaitKind::kCell});
  f.gait.push_back({1, 4, {40, 300, 260, 60}, 0.6, 2.8, 9.0, GaitKind::kCrossing});
  f.grid = {7, 7, 0.0, 0.0, 90.0, 60.0, 180.0, 120.0};
  f.blobs.push_back({{310, 230, 40, 26}, 330.0, 243.0, 800, 220, 200, 10});
  f.track = {TrackState::kCoasting,
             {300, 180, 90, 70},
             345.0,
             215.0,
             10.0,
             -4.0,
             0.7,
             TrackSource::kGait,
             5};
  f.truth = {true, false, {280, 160, 120, 200}, {290, 300, 100, 60}};
  return f;
}

static bool same_box(const Box &a, const Box &b) {
  return a.x == b.x && a.y == b.y && a.width == b.width && a.height == b.height;
}

GST_START_TEST(test_sections_round_trip) {
  const DiverFrame f = example_frame();
  GstBuffer *buf = gst_buffer_new();
  GstDiverMeta *meta = gst_buffer_add_diver_meta(buf);
  WriteGaitSection(meta, f);
  WriteBlobSection(meta, f);
  WriteTrack(meta, f.track);
  WriteTruth(meta, f.truth);

  DiverFrame r;
  ReadDiverMeta(meta, &r);
  fail_unless(r.has_gait && r.has_blobs && r.has_track && r.has_truth);
  fail_unless_equals_int(r.gait.size(), 2);
  for (size_t i = 0; i < 2; ++i) {
    fail_unless(same_box(r.gait[i].box, f.gait[i].box));
    fail_unless(r.gait[i].kind == f.gait[i].kind, "candidate %zu changed kind", i);
    fail_unless(r.gait[i].column == f.gait[i].column && r.gait[i].row == f.gait[i].row);
    fail_unless(r.gait[i].score == f.gait[i].score && r.gait[i].energy == f.gait[i].energy);
  }
  fail_unless(r.grid.columns == 7 && r.grid.cell_width == 180.0 && r.grid_scores == NULL);
  fail_unless_equals_int(r.blobs.size(), 1);
  fail_unless(same_box(r.blobs[0].box, f.blobs[0].box) && r.blobs[0].area == 800 &&
              r.blobs[0].r == 220 && r.blobs[0].b == 10);
  fail_unless(r.track.state == TrackState::kCoasting && r.track.source == TrackSource::kGait);
  fail_unless(same_box(r.track.box, f.track.box) && r.track.vy == -4.0 && r.track.id == 5);
  fail_unless(r.truth.visible && !r.truth.kicking && same_box(r.truth.fins, f.truth.fins));

  std::vector<GaitEvidence> gait;
  std::vector<BlobEvidence> blobs;
  const FrameEvidence e = GatherEvidence(r, 1.5, 720, 480, &gait, &blobs);
  fail_unless(e.gait_analysed && e.blobs_analysed && e.time == 1.5 && e.width == 720);
  fail_unless_equals_int(e.gait_count, 2);
  fail_unless(!e.gait[0].crossing && e.gait[1].crossing, "the kind reaches the fusion");
  fail_unless(
      std::fabs(e.gait[0].frequency - 1.4) < 1e-6 && std::fabs(e.gait[1].frequency - 2.8) < 1e-6,
      "the kick's frequency reaches the fusion");
  fail_unless(e.blob_count == 1 && e.blobs[0].area == 800.0);

  // A buffer without a meta reads as a frame with no section.
  ReadDiverMeta(NULL, &r);
  fail_unless(!r.has_gait && !r.has_blobs && !r.has_track && !r.has_truth && r.gait.empty());
  gst_buffer_unref(buf);
}
GST_END_TEST;

static Suite *diverframe_suite(void) {
  Suite *s = suite_create("diverframe");
  TCase *tc = tcase_create("general");
  suite_add_tcase(s, tc);
  tcase_add_test(tc, test_sections_round_trip);
  return s;
}

GST_CHECK_MAIN(diverframe);
