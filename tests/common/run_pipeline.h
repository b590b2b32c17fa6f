// Plays a pipeline to its end: PLAYING, then waits for EOS or an error (printed to stderr
// with `who` in front), then NULL. Shared by the evaluation and real-footage programs.
#pragma once

#include <gst/gst.h>

#include <cstdio>
#include <string>
#include <vector>

namespace divertrack_test {

// The pipeline `desc` describes, or nullptr after printing why not (with `who` in front).
inline GstElement *Launch(const std::string &desc, const char *who) {
  GError *err = nullptr;
  GstElement *pipeline = gst_parse_launch(desc.c_str(), &err);
  if (!pipeline || err) {
    fprintf(stderr, "%s: cannot build \"%s\": %s\n", who, desc.c_str(), err ? err->message : "?");
    g_clear_error(&err);
    if (pipeline)
      gst_object_unref(pipeline);
    return nullptr;
  }
  return pipeline;
}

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

// As PlayToEos, but waits at most `timeout` for the end and keeps the text of every warning
// posted on the way (in order). False on an error or when the end does not come in time.
inline bool PlayToEosKeepingWarnings(GstElement *pipeline, const char *who, GstClockTime timeout,
                                     std::vector<std::string> *warnings) {
  bool ok = gst_element_set_state(pipeline, GST_STATE_PLAYING) != GST_STATE_CHANGE_FAILURE;
  if (!ok)
    fprintf(stderr, "%s: the pipeline does not start\n", who);
  GstBus *bus = gst_element_get_bus(pipeline);
  while (ok) {
    GstMessage *msg = gst_bus_timed_pop_filtered(
        bus, timeout, GstMessageType(GST_MESSAGE_EOS | GST_MESSAGE_ERROR | GST_MESSAGE_WARNING));
    if (!msg) {
      fprintf(stderr, "%s: no end within %" GST_TIME_FORMAT "\n", who, GST_TIME_ARGS(timeout));
      ok = false;
      break;
    }
    const GstMessageType type = GST_MESSAGE_TYPE(msg);
    GError *e = nullptr;
    if (type == GST_MESSAGE_WARNING) {
      gst_message_parse_warning(msg, &e, nullptr);
      warnings->push_back(e->message);
    } else if (type == GST_MESSAGE_ERROR) {
      gst_message_parse_error(msg, &e, nullptr);
      fprintf(stderr, "%s: error from %s: %s\n", who, GST_OBJECT_NAME(msg->src), e->message);
      ok = false;
    }
    g_clear_error(&e);
    gst_message_unref(msg);
    if (type == GST_MESSAGE_EOS)
      break;
  }
  gst_object_unref(bus);
  gst_element_set_state(pipeline, GST_STATE_NULL);
  return ok;
}

}  // namespace divertrack_test
