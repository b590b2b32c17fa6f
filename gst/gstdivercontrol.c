#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

#include "gstdivercontrol.h"

#include <math.h>

/**
 * gst_diver_control_event_new:
 * @yaw: turn command, -1 (left) .. 1 (right)
 * @pitch: vertical command, -1 (down) .. 1 (up)
 * @surge: forward command, -1 (back) .. 1 (ahead)
 * @valid: whether the command steers on a diver (false: neutral, the failsafe's)
 * @pts: the timestamp of the buffer the command was computed on, or GST_CLOCK_TIME_NONE
 *
 * Makes the custom upstream event that divercontrolsink sends for each command. The
 * commands are stored as given: a receiver clamps them to its own range.
 *
 * Returns: (transfer full): a new %GST_EVENT_CUSTOM_UPSTREAM event named
 *   %GST_DIVER_CONTROL_EVENT_NAME
 *
 * Since: 0.1
 */
GstEvent *gst_diver_control_event_new(gdouble yaw, gdouble pitch, gdouble surge, gboolean valid,
                                      GstClockTime pts) {
  GstStructure *s =
      gst_structure_new(GST_DIVER_CONTROL_EVENT_NAME, "yaw", G_TYPE_DOUBLE, yaw, "pitch",
                        G_TYPE_DOUBLE, pitch, "surge", G_TYPE_DOUBLE, surge, "valid",
                        G_TYPE_BOOLEAN, valid, "pts", G_TYPE_UINT64, (guint64)pts, NULL);
  return gst_event_new_custom(GST_EVENT_CUSTOM_UPSTREAM, s);
}

/**
 * gst_diver_control_event_parse:
 * @event: an event
 * @yaw: (out) (optional): the turn command
 * @pitch: (out) (optional): the vertical command
 * @surge: (out) (optional): the forward command
 * @valid: (out) (optional): whether the command steers on a diver
 * @pts: (out) (optional): the timestamp of the command's buffer, or GST_CLOCK_TIME_NONE
 *
 * Reads a diver-control event. Nothing is written unless it is one: a custom upstream event
 * named %GST_DIVER_CONTROL_EVENT_NAME holding every field with its type, the three commands
 * finite numbers.
 *
 * Returns: %TRUE when @event is a well-formed diver-control event
 *
 * Since: 0.1
 */
gboolean gst_diver_control_event_parse(GstEvent *event, gdouble *yaw, gdouble *pitch,
                                       gdouble *surge, gboolean *valid, GstClockTime *pts) {
  const GstStructure *s;
  gdouble y, p, f;
  gboolean v;
  guint64 t;

  g_return_val_if_fail(GST_IS_EVENT(event), FALSE);
  if (GST_EVENT_TYPE(event) != GST_EVENT_CUSTOM_UPSTREAM)
    return FALSE;
  s = gst_event_get_structure(event);
  if (!s || !gst_structure_has_name(s, GST_DIVER_CONTROL_EVENT_NAME))
    return FALSE;
  if (!gst_structure_get_double(s, "yaw", &y) || !gst_structure_get_double(s, "pitch", &p) ||
      !gst_structure_get_double(s, "surge", &f) || !gst_structure_get_boolean(s, "valid", &v) ||
      !gst_structure_get_uint64(s, "pts", &t))
    return FALSE;
  if (!isfinite(y) || !isfinite(p) || !isfinite(f))
    return FALSE;
  if (yaw)
    *yaw = y;
  if (pitch)
    *pitch = p;
  if (surge)
    *surge = f;
  if (valid)
    *valid = v;
  if (pts)
    *pts = t;
  return TRUE;
}
