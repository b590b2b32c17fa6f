// The analysers' handling of a buffer too small for its caps (one that cannot be mapped):
// passed on untouched, one warning on the bus however many there are, and the analysis
// goes on with the next good buffer.
#pragma once

#include <gst/check/gstcheck.h>
#include <gst/check/gstharness.h>

#include <atomic>
#include <cstring>
#include <functional>

#include "gstdivermeta.h"

namespace divertrack_test {

// Counts the warnings on `bus` (each naming the count so far, 1: the first buffer), and
// fails on an error.
inline int CountUnmappableWarnings(GstBus *bus) {
  int warnings = 0;
  while (GstMessage *m = gst_bus_pop(bus)) {
    fail_if(GST_MESSAGE_TYPE(m) == GST_MESSAGE_ERROR, "an error was posted");
    if (GST_MESSAGE_TYPE(m) == GST_MESSAGE_WARNING) {
      GError *error = nullptr;
      gchar *debug = nullptr;
      gst_message_parse_warning(m, &error, &debug);
      fail_unless(debug && std::strstr(debug, "1 so far"), "no count in '%s'", debug);
      g_clear_error(&error);
      g_free(debug);
      warnings++;
    }
    gst_message_unref(m);
  }
  return warnings;
}

// Counts the debug-log warnings about unreadable buffers in one category (the element's own:
// GST_DEBUG=fouriergait:2 must show them, not only the base class's category).
struct CategoryWarnings {
  const char *category;
  std::atomic<int> count{0};

  static void Log(GstDebugCategory *cat, GstDebugLevel level, const gchar *, const gchar *, gint,
                  GObject *, GstDebugMessage *message, gpointer data) {
    auto *self = static_cast<CategoryWarnings *>(data);
    const gchar *text = gst_debug_message_get(message);
    if (level == GST_LEVEL_WARNING &&
        std::strcmp(gst_debug_category_get_name(cat), self->category) == 0 && text &&
        std::strstr(text, "passed on unanalysed"))
      self->count++;
  }
};

// Pushes a 1-byte buffer stamped `pts` and checks it comes out as it went in.
inline void PushUndersizedBuffer(GstHarness *h, GstClockTime pts) {
  const guint8 byte = 0x5a;
  GstBuffer *bad = gst_buffer_new_memdup(&byte, 1);
  GST_BUFFER_PTS(bad) = pts;
  fail_unless_equals_int(gst_harness_push(h, bad), GST_FLOW_OK);
  GstBuffer *out = gst_harness_pull(h);
  fail_unless(out != nullptr);
  fail_unless_equals_int(gst_buffer_get_size(out), 1);
  guint8 out_byte = 0;
  gst_buffer_extract(out, 0, &out_byte, 1);
  fail_unless_equals_int(out_byte, byte);
  gpointer state = nullptr;
  fail_unless(gst_buffer_iterate_meta(out, &state) == nullptr, "a meta was added");
  gst_buffer_unref(out);
}

// `good(i)` makes the i-th good buffer of the stream; the first `warmup` of
// them are pushed before the bad ones (enough for the element to write `section`, which it
// must then do on the good buffer after each bad one).
inline void CheckUndersizedBuffersPassUntouched(GstHarness *h,
                                                const std::function<GstBuffer *(int)> &good,
                                                int warmup, GstDiverMetaSections section) {
  GstBus *bus = gst_bus_new();
  gst_element_set_bus(h->element, bus);
  CategoryWarnings logged;
  logged.category = GST_OBJECT_NAME(gst_element_get_factory(h->element));
  gst_debug_set_active(TRUE);
  gst_debug_set_threshold_for_name(logged.category, GST_LEVEL_WARNING);
  gst_debug_add_log_function(CategoryWarnings::Log, &logged, nullptr);
  auto has_section = [section](GstBuffer *b) {
    GstDiverMeta *meta = gst_buffer_get_diver_meta(b);
    return meta && gst_diver_meta_has_section(meta, section);
  };
  int i = 0;
  for (; i < warmup; ++i) {
    fail_unless_equals_int(gst_harness_push(h, good(i)), GST_FLOW_OK);
    GstBuffer *out = gst_harness_pull(h);
    if (i == warmup - 1)
      fail_unless(has_section(out), "no section after %d good buffers", warmup);
    gst_buffer_unref(out);
  }
  // Two bad buffers with a good one after each: each passes, the warning comes once.
  for (int round = 0; round < 2; ++round, ++i) {
    GstBuffer *slot = good(i);  // the bad buffer takes the timestamp a good one would have
    PushUndersizedBuffer(h, GST_BUFFER_PTS(slot));
    gst_buffer_unref(slot);
    ++i;
    fail_unless_equals_int(gst_harness_push(h, good(i)), GST_FLOW_OK);
    GstBuffer *out = gst_harness_pull(h);
    fail_unless(has_section(out), "the analysis stopped after a bad buffer");
    gst_buffer_unref(out);
  }
  fail_unless_equals_int(CountUnmappableWarnings(bus), 1);
  gst_debug_remove_log_function(CategoryWarnings::Log);
  fail_unless_equals_int(logged.count.load(), 2);  // each bad buffer, with its running count

  // A new run (stop, start) counts again from 1, and warns again.
  GstCaps *caps = gst_pad_get_current_caps(h->srcpad);
  fail_unless_equals_int(gst_element_set_state(h->element, GST_STATE_READY),
                         GST_STATE_CHANGE_SUCCESS);
  fail_unless_equals_int(gst_element_set_state(h->element, GST_STATE_PLAYING),
                         GST_STATE_CHANGE_SUCCESS);
  fail_unless(gst_harness_push_event(h, gst_event_new_stream_start("restarted")));
  gst_harness_set_src_caps(h, caps);
  PushUndersizedBuffer(h, 0);
  fail_unless_equals_int(CountUnmappableWarnings(bus), 1);

  gst_element_set_bus(h->element, nullptr);
  gst_object_unref(bus);
}

}  // namespace divertrack_test
