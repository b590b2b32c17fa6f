// The analysers' handling of a buffer too small for its caps (one that cannot be mapped):
// passed on untouched, one warning on the bus however many there are, and the analysis
// goes on with the next good buffer.
#pragma once

#include <gst/check/gstcheck.h>
#include <gst/check/gstharness.h>

#include <cstring>
#include <functional>

#include "gstdivermeta.h"

namespace divertrack_test {

// `good(i)` makes the i-th good buffer of the stream; the first `warmup` of them are pushed
// before the bad ones (enough for the element to write `section`, which it must then do on
// the good buffer after them). The element's bus must be `bus`.
inline void CheckUndersizedBuffersPassUntouched(GstHarness *h, GstBus *bus,
                                                const std::function<GstBuffer *(int)> &good,
                                                int warmup, GstDiverMetaSections section) {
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
  // Two bad buffers with a good one between: each passes, the warning comes once.
  for (int round = 0; round < 2; ++round, ++i) {
    const guint8 byte = 0x5a;
    GstBuffer *bad = gst_buffer_new_memdup(&byte, 1);
    GstBuffer *slot = good(i);  // the bad buffer takes the timestamp a good one would have
    GST_BUFFER_PTS(bad) = GST_BUFFER_PTS(slot);
    gst_buffer_unref(slot);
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

    ++i;
    fail_unless_equals_int(gst_harness_push(h, good(i)), GST_FLOW_OK);
    out = gst_harness_pull(h);
    fail_unless(has_section(out), "the analysis stopped after a bad buffer");
    gst_buffer_unref(out);
  }

  int warnings = 0;
  while (GstMessage *m = gst_bus_pop(bus)) {
    fail_if(GST_MESSAGE_TYPE(m) == GST_MESSAGE_ERROR, "an error was posted");
    if (GST_MESSAGE_TYPE(m) != GST_MESSAGE_WARNING) {
      gst_message_unref(m);
      continue;
    }
    GError *error = nullptr;
    gchar *debug = nullptr;
    gst_message_parse_warning(m, &error, &debug);
    fail_unless(debug && std::strstr(debug, "1 so far"), "no count in '%s'", debug);
    g_clear_error(&error);
    g_free(debug);
    gst_message_unref(m);
    warnings++;
  }
  fail_unless_equals_int(warnings, 1);
}

}  // namespace divertrack_test
