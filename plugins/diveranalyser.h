// GstDiverAnalyser: the skeleton fouriergait, colorblob and diverfuse share. An in-place,
// never-passthrough GstBaseTransform that keeps the caps' GstVideoInfo, turns flushes,
// stream starts and discontinuities into one reset in the streaming thread, maps each frame
// READ (pixels are never written or copied) and hands it to the subclass's analyse(). A
// buffer that cannot be mapped as its caps say is passed on untouched with one warning.
#pragma once

#include <gst/base/gstbasetransform.h>
#include <gst/gst.h>
#include <gst/video/video.h>

G_BEGIN_DECLS

#define GST_TYPE_DIVER_ANALYSER (gst_diver_analyser_get_type())
G_DECLARE_DERIVABLE_TYPE(GstDiverAnalyser, gst_diver_analyser, GST, DIVER_ANALYSER,
                         GstBaseTransform)

struct _GstDiverAnalyserClass {
  GstBaseTransformClass parent_class;

  // New caps: rebuild what depends on the frame size, format or rate. `previous` is NULL on
  // the first caps since start. Optional.
  void (*set_info)(GstDiverAnalyser *self, const GstVideoInfo *previous, const GstVideoInfo *info);
  // Forget the stream's history: called on start, and before the first frame after a flush,
  // a stream start, a discont buffer or gst_diver_analyser_request_reset(). Optional.
  void (*reset)(GstDiverAnalyser *self);
  // One frame, mapped READ: read `frame`, write only `buffer`'s metadata (the buffer is
  // writable; `frame` holds no reference to it). Required.
  GstFlowReturn (*analyse)(GstDiverAnalyser *self, GstBuffer *buffer, const GstVideoFrame *frame);
  // The subclass's debug category, so that what the base logs for an element (its caps,
  // resets, unreadable buffers) shows under that element's name: GST_DEBUG=fouriergait:6.
  // The base's own ("diveranalyser") when unset.
  GstDebugCategory *debug_category;
};

// The video info of the current caps. Valid in set_info (the new one), reset and analyse.
const GstVideoInfo *gst_diver_analyser_get_info(GstDiverAnalyser *self);

// Asks for a reset before the next frame. Safe from any thread (event handlers).
void gst_diver_analyser_request_reset(GstDiverAnalyser *self);

G_END_DECLS
