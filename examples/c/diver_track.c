/* Prints the diver track, gait candidates and colour blobs gst-divertrack's elements attach to
 * each video buffer, read with the gstdivertrack-1.0 C API from a pad probe.
 *
 * Build against an installed gst-divertrack:
 *   cc diver_track.c -o diver_track $(pkg-config --cflags --libs gstreamer-divertrack-1.0)
 * Usage: diver_track [INPUT]
 *   INPUT: a video file or URI, or a source pipeline fragment ("divertestsrc num-buffers=300");
 *   the default is a 10 s divertestsrc dive scene.
 * Output: the same lines as examples/python/diver_track.py (see there). */
#include <gst/gst.h>
#include <gstdivermeta.h>

#define DEFAULT_SOURCE "divertestsrc num-buffers=300"
#define CHAIN "videoconvert ! fouriergait ! colorblob ! diverfuse"

static gchar *source_description(const gchar *arg) {
  gchar *uri, *description;
  if (!arg)
    return g_strdup(DEFAULT_SOURCE);
  if (gst_uri_is_valid(arg))
    return g_strdup_printf("uridecodebin uri=%s", arg);
  if (!g_file_test(arg, G_FILE_TEST_EXISTS))
    return g_strdup(arg);
  uri = gst_filename_to_uri(arg, NULL);
  description = g_strdup_printf("uridecodebin uri=%s", uri);
  g_free(uri);
  return description;
}

static void print_box(const GstVideoRectangle *box) {
  g_print("x=%d y=%d w=%d h=%d", box->x, box->y, box->w, box->h);
}

static void print_track(const GstDiverMeta *meta) {
  const GstDiverTrack *track = meta ? gst_diver_meta_get_track(meta) : NULL;
  if (!track) {
    g_print("track=none");
    return;
  }
  g_print("track=%s id=%u ", gst_diver_track_state_get_nick(track->state), track->id);
  print_box(&track->box);
  g_print(" cx=%.1f cy=%.1f confidence=%.2f source=%s", track->cx, track->cy, track->confidence,
          gst_diver_track_source_get_nick(track->source));
}

static GstPadProbeReturn print_buffer(GstPad *pad, GstPadProbeInfo *info, gpointer user_data) {
  guint *frame = user_data;
  GstBuffer *buffer = GST_PAD_PROBE_INFO_BUFFER(info);
  const GstDiverMeta *meta = gst_buffer_get_diver_meta(buffer);
  guint n_gait = meta ? gst_diver_meta_get_n_gait_candidates(meta) : 0;
  guint n_blobs = meta ? gst_diver_meta_get_n_blobs(meta) : 0;
  GstCaps *caps = gst_pad_get_current_caps(pad);
  GstVideoInfo vinfo;
  guint i;

  if (!caps || !gst_video_info_from_caps(&vinfo, caps))
    gst_video_info_init(&vinfo);
  if (caps)
    gst_caps_unref(caps);

  g_print("frame=%u pts=", (*frame)++);
  if (GST_BUFFER_PTS_IS_VALID(buffer))
    g_print("%" G_GUINT64_FORMAT, GST_BUFFER_PTS(buffer));
  else
    g_print("null");
  g_print(" width=%d height=%d ", GST_VIDEO_INFO_WIDTH(&vinfo), GST_VIDEO_INFO_HEIGHT(&vinfo));
  print_track(meta);
  g_print(" gait=%u blobs=%u\n", n_gait, n_blobs);
  for (i = 0; i < n_gait; i++) {
    const GstDiverGaitCandidate *c = gst_diver_meta_get_gait_candidate(meta, i);
    g_print("  gait ");
    print_box(&c->box);
    g_print(" score=%.2f frequency=%.2f\n", c->score, c->frequency);
  }
  for (i = 0; i < n_blobs; i++) {
    const GstDiverBlob *b = gst_diver_meta_get_blob(meta, i);
    g_print("  blob ");
    print_box(&b->box);
    g_print(" area=%u\n", b->area);
  }
  return GST_PAD_PROBE_OK;
}

int main(int argc, char **argv) {
  GError *error = NULL;
  gchar *source, *description;
  GstElement *pipeline, *sink;
  GstPad *pad;
  GstMessage *msg;
  guint frame = 0;
  int status = 0;

  gst_init(&argc, &argv);
  source = source_description(argc > 1 ? argv[1] : NULL);
  description = g_strdup_printf("%s ! %s ! fakesink name=sink", source, CHAIN);
  pipeline = gst_parse_launch(description, &error);
  g_free(description);
  g_free(source);
  if (!pipeline) {
    g_printerr("error: %s\n", error->message);
    g_error_free(error);
    return 1;
  }

  sink = gst_bin_get_by_name(GST_BIN(pipeline), "sink");
  pad = gst_element_get_static_pad(sink, "sink");
  gst_pad_add_probe(pad, GST_PAD_PROBE_TYPE_BUFFER, print_buffer, &frame, NULL);
  gst_object_unref(pad);
  gst_object_unref(sink);

  gst_element_set_state(pipeline, GST_STATE_PLAYING);
  msg = gst_bus_timed_pop_filtered(GST_ELEMENT_BUS(pipeline), GST_CLOCK_TIME_NONE,
                                   GST_MESSAGE_EOS | GST_MESSAGE_ERROR);
  if (GST_MESSAGE_TYPE(msg) == GST_MESSAGE_ERROR) {
    gchar *debug = NULL;
    gst_message_parse_error(msg, &error, &debug);
    g_printerr("error: %s (%s)\n", error->message, debug ? debug : "");
    g_clear_error(&error);
    g_free(debug);
    status = 1;
  }
  gst_message_unref(msg);
  gst_element_set_state(pipeline, GST_STATE_NULL);
  gst_object_unref(pipeline);
  return status;
}
