// diveroverlay: draws what GstDiverMeta holds onto the video.
#pragma once

#include <gst/video/gstvideofilter.h>

G_BEGIN_DECLS

#define GST_TYPE_DIVER_OVERLAY (gst_diver_overlay_get_type())
G_DECLARE_FINAL_TYPE(GstDiverOverlay, gst_diver_overlay, GST, DIVER_OVERLAY, GstVideoFilter)

GST_ELEMENT_REGISTER_DECLARE(diveroverlay);

G_END_DECLS
