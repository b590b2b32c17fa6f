// The closed loop (issue 17) as a user runs it: divertestsrc vehicle=true, the trackers, and
// divercontrolsink sending its commands upstream, in one pipeline. Whole-pipeline runs of
// hundreds of frames: suite 'pipeline', not the element tests valgrind runs.
#include <gst/check/gstcheck.h>

#include <cmath>
#include <string>
#include <vector>

#include "gstdivermeta.h"
#include "run_pipeline.h"

namespace {

// The closed loop (issue 17): divertestsrc as a vehicle, the trackers, and divercontrolsink
// sending its commands upstream. Returns the truth diver box's centre x of every frame the
// sink received, and the bus's warnings.
struct LoopRun {
  std::vector<double> centre_x;
  std::vector<std::string> warnings;
};

GstPadProbeReturn CollectTruth(GstPad *, GstPadProbeInfo *info, gpointer user_data) {
  auto *run = static_cast<LoopRun *>(user_data);
  const GstDiverMeta *m = gst_buffer_get_diver_meta(GST_PAD_PROBE_INFO_BUFFER(info));
  const GstDiverTruth *t = m ? gst_diver_meta_get_truth(m) : NULL;
  run->centre_x.push_back(t && t->visible ? t->diver.x + 0.5 * t->diver.w : -1.0);
  return GST_PAD_PROBE_OK;
}

LoopRun RunLoop(const char *source_properties, const char *sink_properties, int frames) {
  gchar *desc = g_strdup_printf(
      "divertestsrc %s num-buffers=%d ! video/x-raw,width=320,height=240,framerate=30/1 "
      "! queue ! fouriergait ! colorblob ! tee name=t ! queue ! diverfuse "
      "! divercontrolsink name=sink %s t. ! queue ! fakesink",
      source_properties, frames, sink_properties);
  GError *err = NULL;
  GstElement *pipeline = gst_parse_launch(desc, &err);
  g_free(desc);
  fail_unless(pipeline != NULL && err == NULL, "%s", err ? err->message : "");
  LoopRun run;
  GstElement *sink = gst_bin_get_by_name(GST_BIN(pipeline), "sink");
  GstPad *pad = gst_element_get_static_pad(sink, "sink");
  gst_pad_add_probe(pad, GST_PAD_PROBE_TYPE_BUFFER, CollectTruth, &run, NULL);
  gst_object_unref(pad);
  gst_object_unref(sink);
  // The pipeline stops before `run` goes out of scope, whatever happens.
  const bool ok = divertrack_test::PlayToEosKeepingWarnings(pipeline, "closed_loop",
                                                            600 * GST_SECOND, &run.warnings);
  gst_object_unref(pipeline);
  fail_unless(ok, "the loop failed or hung");
  return run;
}

}  // namespace

// Started 15 degrees right of the diver (who appears on the left), the vehicle turns onto the
// diver once the trackers have it: within 10 s the diver is near the middle of the frame.
// Without the commands (upstream-events off) it never turns, and the source says so.
GST_START_TEST(test_vehicle_turns_onto_the_diver) {
  const int frames = 300;
  LoopRun loop = RunLoop("vehicle=true vehicle-yaw=15", "", frames);
  fail_unless_equals_int(int(loop.centre_x.size()), frames);
  fail_unless(loop.centre_x.front() > 0 && loop.centre_x.front() < 110,
              "the diver starts on the left (%.0f)", loop.centre_x.front());
  const double end = loop.centre_x.back();
  fail_unless(end > 0 && std::fabs(end - 160) < 20, "the diver is not centred (%.0f)", end);
  fail_unless(loop.warnings.empty(), "%s", loop.warnings.empty() ? "" : loop.warnings[0].c_str());

  LoopRun open =
      RunLoop("vehicle=true vehicle-yaw=15 command-timeout=50", "upstream-events=false", frames);
  fail_unless(std::fabs(open.centre_x.back() - open.centre_x.front()) < 25,
              "the vehicle moved without commands (%.0f -> %.0f)", open.centre_x.front(),
              open.centre_x.back());
  fail_unless_equals_int(int(open.warnings.size()), 1);
  fail_unless(open.warnings[0].find("No vehicle commands") != std::string::npos, "%s",
              open.warnings[0].c_str());
}
GST_END_TEST;

// Not live, each frame waits for its command: the same seed gives the same loop, however the
// queues' threads run.
GST_START_TEST(test_vehicle_loop_is_the_same_for_the_same_seed) {
  LoopRun a = RunLoop("vehicle=true vehicle-yaw=-12 seed=4", "", 150);
  LoopRun b = RunLoop("vehicle=true vehicle-yaw=-12 seed=4", "", 150);
  fail_unless(a.warnings.empty() && b.warnings.empty(), "the loop waited in vain");
  fail_unless_equals_int(int(a.centre_x.size()), 150);
  fail_unless(a.centre_x == b.centre_x, "two runs of the loop differ");
}
GST_END_TEST;

static Suite *closed_loop_suite(void) {
  Suite *s = suite_create("closed_loop");
  TCase *tc = tcase_create("general");
  tcase_set_timeout(tc, 600);
  suite_add_tcase(s, tc);
  tcase_add_test(tc, test_vehicle_turns_onto_the_diver);
  tcase_add_test(tc, test_vehicle_loop_is_the_same_for_the_same_seed);
  return s;
}

GST_CHECK_MAIN(closed_loop);
