// divercontrolsink: turns the diver track into visual-servo commands (JSON lines, UDP,
// MAVLink for ArduSub) with a failsafe when the track is lost or the stream stalls.
#pragma once

#include <gst/base/gstbasesink.h>
#include <gst/gst.h>

G_BEGIN_DECLS

/**
 * GstDiverControlProtocol:
 * @GST_DIVER_CONTROL_PROTOCOL_JSON: each UDP datagram is the JSON record of the buffer
 * @GST_DIVER_CONTROL_PROTOCOL_MAVLINK: MAVLink v2 MANUAL_CONTROL (and a 1 Hz HEARTBEAT)
 */
typedef enum {
  GST_DIVER_CONTROL_PROTOCOL_JSON = 0,
  GST_DIVER_CONTROL_PROTOCOL_MAVLINK = 1,
} GstDiverControlProtocol;

GType gst_diver_control_protocol_get_type(void);
#define GST_TYPE_DIVER_CONTROL_PROTOCOL (gst_diver_control_protocol_get_type())

#define GST_TYPE_DIVER_CONTROL_SINK (gst_diver_control_sink_get_type())
G_DECLARE_FINAL_TYPE(GstDiverControlSink, gst_diver_control_sink, GST, DIVER_CONTROL_SINK,
                     GstBaseSink)

GST_ELEMENT_REGISTER_DECLARE(divercontrolsink);

G_END_DECLS
