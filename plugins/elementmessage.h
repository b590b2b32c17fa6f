// Element messages in the shape `level` and `facedetect` post: the buffer's timestamp,
// stream-time, running-time and duration, then the element's results.
#pragma once

#include <gst/gst.h>

// A new structure `name` with timestamp, stream-time, running-time and duration filled in
// from the buffer and the segment it belongs to (GST_CLOCK_TIME_NONE where unknown).
GstStructure *DivertrackMessageStructure(const char *name, const GstSegment *segment,
                                         GstBuffer *buffer);

// Appends a GstValueArray of doubles named `field`.
void DivertrackSetDoubleArray(GstStructure *s, const char *field, const double *values, int n);
