/**
 * SECTION:gstdivercontrol
 * @title: diver-control event
 * @short_description: a vehicle command sent upstream, from the control sink to the source
 *
 * divercontrolsink sends each command it computes upstream as a custom upstream event whose
 * structure is named `diver-control`, with the fields `yaw`, `pitch`, `surge` (gdouble,
 * -1..1), `valid` (gboolean: false for the failsafe's neutral commands) and `pts` (guint64,
 * the PTS of the buffer it was computed on, in nanoseconds, or GST_CLOCK_TIME_NONE for a command
 * with no buffer behind it, as the stall failsafe's). Elements in between forward it, as they
 * forward any custom upstream event; a source that simulates the vehicle (divertestsrc) applies it,
 * and any other source ignores it.
 *
 * Since: 0.1
 */
#ifndef __GST_DIVER_CONTROL_H__
#define __GST_DIVER_CONTROL_H__

#include <gst/gst.h>

#include "gstdivertrack-prelude.h"

G_BEGIN_DECLS

/**
 * GST_DIVER_CONTROL_EVENT_NAME:
 *
 * The name of the structure of a diver-control event.
 *
 * Since: 0.1
 */
#define GST_DIVER_CONTROL_EVENT_NAME "diver-control"

GST_DIVERTRACK_API GstEvent *gst_diver_control_event_new(gdouble yaw, gdouble pitch, gdouble surge,
                                                         gboolean valid, GstClockTime pts);

GST_DIVERTRACK_API gboolean gst_diver_control_event_parse(GstEvent *event, gdouble *yaw,
                                                          gdouble *pitch, gdouble *surge,
                                                          gboolean *valid, GstClockTime *pts);

G_END_DECLS

#endif /* __GST_DIVER_CONTROL_H__ */
