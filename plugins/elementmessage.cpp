#include "elementmessage.h"

GstStructure *DivertrackMessageStructure(const char *name, const GstSegment *segment,
                                         GstBuffer *buffer) {
  const GstClockTime pts = GST_BUFFER_PTS(buffer);
  GstClockTime stream_time = GST_CLOCK_TIME_NONE, running_time = GST_CLOCK_TIME_NONE;
  if (GST_CLOCK_TIME_IS_VALID(pts) && segment->format == GST_FORMAT_TIME) {
    stream_time = gst_segment_to_stream_time(segment, GST_FORMAT_TIME, pts);
    running_time = gst_segment_to_running_time(segment, GST_FORMAT_TIME, pts);
  }
  return gst_structure_new(name, "timestamp", G_TYPE_UINT64, pts, "stream-time", G_TYPE_UINT64,
                           stream_time, "running-time", G_TYPE_UINT64, running_time, "duration",
                           G_TYPE_UINT64, GST_BUFFER_DURATION(buffer), nullptr);
}

void DivertrackSetDoubleArray(GstStructure *s, const char *field, const double *values, int n) {
  GValue array = G_VALUE_INIT, v = G_VALUE_INIT;
  g_value_init(&array, GST_TYPE_ARRAY);
  g_value_init(&v, G_TYPE_DOUBLE);
  for (int i = 0; i < n; ++i) {
    g_value_set_double(&v, values[i]);
    gst_value_array_append_value(&array, &v);
  }
  gst_structure_take_value(s, field, &array);
  g_value_unset(&v);
}
