// Whole gst-launch pipelines as users write them: a file in, an annotated file and the
// JSON-lines track out; a live source; the overlay rendered to a PNG for the docs.
// Usage: test_pipelines OUTPUT_DIR
// Standard headers first: check.h defines a `fail` macro that breaks std::ios::fail.
#include <fstream>
#include <string>

#include <gst/check/gstcheck.h>

namespace {

std::string g_out_dir = ".";

// Runs a launch line to EOS (or error); returns TRUE on EOS.
gboolean RunToEos(const std::string &launch, GstClockTime timeout = 120 * GST_SECOND) {
  GError *error = NULL;
  GstElement *pipeline = gst_parse_launch(launch.c_str(), &error);
  fail_unless(pipeline != NULL, "cannot parse '%s': %s", launch.c_str(),
              error ? error->message : "?");
  g_clear_error(&error);
  fail_unless(gst_element_set_state(pipeline, GST_STATE_PLAYING) != GST_STATE_CHANGE_FAILURE);
  GstBus *bus = gst_element_get_bus(pipeline);
  GstMessage *msg =
      gst_bus_timed_pop_filtered(bus, timeout, GstMessageType(GST_MESSAGE_EOS | GST_MESSAGE_ERROR));
  gboolean eos = msg && GST_MESSAGE_TYPE(msg) == GST_MESSAGE_EOS;
  if (msg && GST_MESSAGE_TYPE(msg) == GST_MESSAGE_ERROR) {
    GError *err = NULL;
    gchar *dbg = NULL;
    gst_message_parse_error(msg, &err, &dbg);
    GST_ERROR("'%s': %s (%s)", launch.c_str(), err->message, dbg ? dbg : "");
    g_printerr("pipeline error: %s\n%s\n", err->message, dbg ? dbg : "");
    g_error_free(err);
    g_free(dbg);
  }
  if (msg)
    gst_message_unref(msg);
  gst_object_unref(bus);
  gst_element_set_state(pipeline, GST_STATE_NULL);
  gst_object_unref(pipeline);
  return eos;
}

// Lines of a JSON-lines file that look like whole records.
int CountRecords(const std::string &path, int *with_diver) {
  std::ifstream in(path);
  std::string line;
  int n = 0;
  *with_diver = 0;
  while (std::getline(in, line)) {
    if (line.rfind("{\"frame\": ", 0) != 0 && line.rfind("{\"frame\":", 0) != 0)
      continue;
    if (line.find("\"command\"") == std::string::npos || line.back() != '}')
      continue;
    if (line.find("\"failsafe\"") != std::string::npos &&
        line.find("\"failsafe\": null") == std::string::npos)
      continue;
    n++;
    if (line.find("\"diver\": {") != std::string::npos)
      (*with_diver)++;
  }
  return n;
}

long FileSize(const std::string &path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  return in ? long(in.tellg()) : -1;
}

const char *kChain = "videoconvert ! fouriergait ! colorblob ! diverfuse";
// What the demo and the examples use: VP8's defaults (256 kbit/s, no keyframe interval) turn
// a 720x480 dive into smears.
const char *kEncoder = "vp8enc deadline=1 cpu-used=4 target-bitrate=4000000 keyframe-max-dist=60";

}  // namespace

GST_START_TEST(test_file_in_annotated_file_and_track_out) {
  const std::string in = g_out_dir + "/dive-in.webm", out = g_out_dir + "/dive-annotated.webm",
                    track = g_out_dir + "/dive-track.jsonl";
  fail_unless(RunToEos(std::string("divertestsrc num-buffers=240 ! videoconvert ! ") + kEncoder +
                       " ! webmmux ! filesink location=" + in));
  fail_unless(RunToEos("filesrc location=" + in + " ! decodebin ! " + kChain +
                       " ! tee name=t t. ! queue ! diveroverlay ! videoconvert ! " + kEncoder +
                       " ! webmmux ! filesink location=" + out +
                       " t. ! queue ! divercontrolsink location=" + track));
  fail_unless(FileSize(out) > 10000, "annotated file is %ld bytes", FileSize(out));
  int with_diver = 0;
  const int records = CountRecords(track, &with_diver);
  fail_unless_equals_int(records, 240);
  // The decoded synthetic dive has a diver most of the time once the window has filled.
  fail_unless(with_diver > 100, "only %d of 240 records have a diver", with_diver);
}
GST_END_TEST;

GST_START_TEST(test_live_source) {
  const std::string track = g_out_dir + "/live-track.jsonl";
  fail_unless(
      RunToEos("videotestsrc is-live=true num-buffers=45 pattern=ball ! "
               "video/x-raw,width=320,height=240,framerate=30/1 ! " +
               std::string(kChain) + " ! divercontrolsink location=" + track));
  int with_diver = 0;
  fail_unless_equals_int(CountRecords(track, &with_diver), 45);
}
GST_END_TEST;

GST_START_TEST(test_overlay_png) {
  // The frame the docs show: every layer on a synthetic dive, after the window has filled.
  const std::string png = g_out_dir + "/overlay.png";
  fail_unless(RunToEos(
      "divertestsrc num-buffers=75 ! videoconvert ! fouriergait export-grid=true "
      "export-spectrum=true ! colorblob export-mask=true ! diverfuse ! diveroverlay "
      "show-heatmap=true show-spectrum=true show-truth=true show-mask=true ! videoconvert ! "
      "pngenc ! multifilesink location=" +
      png));
  std::ifstream in(png, std::ios::binary);
  char magic[8] = {0};
  in.read(magic, 8);
  fail_unless(in && std::string(magic + 1, 3) == "PNG", "%s is not a PNG", png.c_str());
  fail_unless(FileSize(png) > 20000);
}
GST_END_TEST;

static Suite *pipelines_suite(void) {
  Suite *s = suite_create("pipelines");
  TCase *tc = tcase_create("general");
  tcase_set_timeout(tc, 300);
  suite_add_tcase(s, tc);
  tcase_add_test(tc, test_file_in_annotated_file_and_track_out);
  tcase_add_test(tc, test_live_source);
  tcase_add_test(tc, test_overlay_png);
  return s;
}

int main(int argc, char **argv) {
  if (argc > 1)
    g_out_dir = argv[1];
  gst_check_init(&argc, &argv);
  Suite *s = pipelines_suite();
  SRunner *sr = srunner_create(s);
  srunner_run_all(sr, CK_NORMAL);
  const int failed = srunner_ntests_failed(sr);
  srunner_free(sr);
  return failed == 0 ? 0 : 1;
}
