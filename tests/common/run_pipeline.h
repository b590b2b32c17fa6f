// Plays a pipeline to its end: PLAYING, then waits for EOS or an error (printed to stderr
// with `who` in front), then NULL. Shared by the evaluation and real-footage programs.
#pragma once

#include <gst/gst.h>

#include <cstdio>

namespace divertrack_test {

inline bool PlayToEos(GstElement *pipeline, const char *who) {
  bool ok = true;
  if (gst_element_set_state(pipeline, GST_STATE_PLAYING) == GST_STATE_CHANGE_FAILURE) {
    fprintf(stderr, "%s: the pipeline does not start\n", who);
    ok = false;
  } else {
    GstBus *bus = gst_element_get_bus(pipeline);
    GstMessage *msg = gst_bus_timed_pop_filtered(
        bus, GST_CLOCK_TIME_NONE, GstMessageType(GST_MESSAGE_EOS | GST_MESSAGE_ERROR));
    if (GST_MESSAGE_TYPE(msg) == GST_MESSAGE_ERROR) {
      GError *e = nullptr;
      gchar *dbg = nullptr;
      gst_message_parse_error(msg, &e, &dbg);
      fprintf(stderr, "%s: error from %s: %s (%s)\n", who, GST_OBJECT_NAME(msg->src), e->message,
              dbg ? dbg : "");
      g_clear_error(&e);
      g_free(dbg);
      ok = false;
    }
    gst_message_unref(msg);
    gst_object_unref(bus);
  }
  gst_element_set_state(pipeline, GST_STATE_NULL);
  return ok;
}

}  // namespace divertrack_test
