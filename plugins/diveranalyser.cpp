#include "diveranalyser.h"

GST_DEBUG_CATEGORY_STATIC(gst_diver_analyser_debug);
#define GST_CAT_DEFAULT gst_diver_analyser_debug

namespace {

// Plain data: GObject zero-fills it, and it needs no constructor or destructor.
struct GstDiverAnalyserPrivate {
  GstVideoInfo info;
  gboolean have_info;
  gint reset_pending;  // atomic: set from event handlers, taken per frame
  guint64 unmappable;  // buffers passed on unanalysed since start
};

}  // namespace

G_DEFINE_ABSTRACT_TYPE_WITH_PRIVATE(GstDiverAnalyser, gst_diver_analyser, GST_TYPE_BASE_TRANSFORM)

// What the base logs goes to the element's own category.
static GstDebugCategory *category_of(GstDiverAnalyser *self) {
  GstDebugCategory *cat = GST_DIVER_ANALYSER_GET_CLASS(self)->debug_category;
  return cat ? cat : gst_diver_analyser_debug;
}

static GstDiverAnalyserPrivate *private_of(GstDiverAnalyser *self) {
  return static_cast<GstDiverAnalyserPrivate *>(gst_diver_analyser_get_instance_private(self));
}

const GstVideoInfo *gst_diver_analyser_get_info(GstDiverAnalyser *self) {
  return &private_of(self)->info;
}

void gst_diver_analyser_request_reset(GstDiverAnalyser *self) {
  g_atomic_int_set(&private_of(self)->reset_pending, TRUE);
}

static gboolean gst_diver_analyser_set_caps(GstBaseTransform *trans, GstCaps *incaps, GstCaps *) {
  GstDiverAnalyser *self = GST_DIVER_ANALYSER(trans);
  GstDiverAnalyserPrivate *priv = private_of(self);
  GstVideoInfo info;
  if (!gst_video_info_from_caps(&info, incaps)) {
    GST_CAT_ERROR_OBJECT(category_of(self), self, "invalid caps %" GST_PTR_FORMAT, incaps);
    return FALSE;
  }
  const GstVideoInfo previous = priv->info;
  const bool had_info = priv->have_info;
  priv->info = info;
  priv->have_info = TRUE;
  GstDiverAnalyserClass *klass = GST_DIVER_ANALYSER_GET_CLASS(self);
  if (klass->set_info)
    klass->set_info(self, had_info ? &previous : nullptr, &priv->info);
  GST_CAT_DEBUG_OBJECT(category_of(self), self, "caps %" GST_PTR_FORMAT, incaps);
  return TRUE;
}

static gboolean gst_diver_analyser_sink_event(GstBaseTransform *trans, GstEvent *event) {
  switch (GST_EVENT_TYPE(event)) {
    case GST_EVENT_FLUSH_STOP:
    case GST_EVENT_STREAM_START:
      // What came before is another stream (or a seek away): no history spans it.
      gst_diver_analyser_request_reset(GST_DIVER_ANALYSER(trans));
      break;
    default:
      break;
  }
  return GST_BASE_TRANSFORM_CLASS(gst_diver_analyser_parent_class)->sink_event(trans, event);
}

static void reset(GstDiverAnalyser *self) {
  GstDiverAnalyserClass *klass = GST_DIVER_ANALYSER_GET_CLASS(self);
  if (klass->reset)
    klass->reset(self);
}

static gboolean gst_diver_analyser_start(GstBaseTransform *trans) {
  GstDiverAnalyser *self = GST_DIVER_ANALYSER(trans);
  GstDiverAnalyserPrivate *priv = private_of(self);
  priv->have_info = FALSE;
  g_atomic_int_set(&priv->reset_pending, FALSE);
  reset(self);
  return TRUE;
}

static gboolean gst_diver_analyser_stop(GstBaseTransform *trans) {
  GstDiverAnalyserPrivate *priv = private_of(GST_DIVER_ANALYSER(trans));
  priv->have_info = FALSE;
  priv->unmappable = 0;
  return TRUE;
}

// A buffer smaller than its caps say (or whose memory cannot be read) is not worth stopping
// the pipeline for: it goes on as it came, as GstVideoFilter (diveroverlay) lets it, but
// with one warning for the application, not one per buffer; the running count is logged.
static void pass_unmappable(GstDiverAnalyser *self, GstBuffer *buf) {
  GstDiverAnalyserPrivate *priv = private_of(self);
  priv->unmappable++;
  const GstVideoInfo &info = priv->info;
  GST_CAT_WARNING_OBJECT(category_of(self), self,
                         "cannot map %" GST_PTR_FORMAT " as a %dx%d %s frame of %" G_GSIZE_FORMAT
                         " bytes: passed on unanalysed (%" G_GUINT64_FORMAT " so far)",
                         buf, GST_VIDEO_INFO_WIDTH(&info), GST_VIDEO_INFO_HEIGHT(&info),
                         GST_VIDEO_INFO_NAME(&info), GST_VIDEO_INFO_SIZE(&info), priv->unmappable);
  if (priv->unmappable == 1) {
    GST_ELEMENT_WARNING(
        self, STREAM, FORMAT, ("Cannot read a video frame"),
        ("a %" G_GSIZE_FORMAT "-byte buffer does not hold a %dx%d %s frame "
         "(%" G_GSIZE_FORMAT " bytes): passed on unanalysed (%" G_GUINT64_FORMAT
         " so far; later ones are counted in the debug log)",
         gst_buffer_get_size(buf), GST_VIDEO_INFO_WIDTH(&info), GST_VIDEO_INFO_HEIGHT(&info),
         GST_VIDEO_INFO_NAME(&info), GST_VIDEO_INFO_SIZE(&info), priv->unmappable));
  }
  // Its discont flag still applies to the next frame analysed.
  if (GST_BUFFER_IS_DISCONT(buf))
    gst_diver_analyser_request_reset(self);
}

static GstFlowReturn gst_diver_analyser_transform_ip(GstBaseTransform *trans, GstBuffer *buf) {
  GstDiverAnalyser *self = GST_DIVER_ANALYSER(trans);
  GstDiverAnalyserPrivate *priv = private_of(self);
  if (!priv->have_info)
    return GST_FLOW_NOT_NEGOTIATED;

  // NO_REF: a mapped frame holding a reference would make the buffer's metadata read-only.
  GstVideoFrame frame;
  if (!gst_video_frame_map(&frame, &priv->info, buf,
                           GstMapFlags(GST_MAP_READ | GST_VIDEO_FRAME_MAP_FLAG_NO_REF))) {
    pass_unmappable(self, buf);
    return GST_FLOW_OK;
  }
  if (g_atomic_int_compare_and_exchange(&priv->reset_pending, TRUE, FALSE) ||
      GST_BUFFER_IS_DISCONT(buf)) {
    GST_CAT_DEBUG_OBJECT(category_of(self), self, "reset before %" GST_TIME_FORMAT,
                         GST_TIME_ARGS(GST_BUFFER_PTS(buf)));
    reset(self);
  }
  const GstFlowReturn ret = GST_DIVER_ANALYSER_GET_CLASS(self)->analyse(self, buf, &frame);
  gst_video_frame_unmap(&frame);
  return ret;
}

static void gst_diver_analyser_class_init(GstDiverAnalyserClass *klass) {
  GstBaseTransformClass *trans_class = GST_BASE_TRANSFORM_CLASS(klass);
  // Metadata only: never passthrough (the meta is written), always in place (pixels kept).
  trans_class->passthrough_on_same_caps = FALSE;
  trans_class->transform_ip_on_passthrough = FALSE;
  trans_class->set_caps = GST_DEBUG_FUNCPTR(gst_diver_analyser_set_caps);
  trans_class->transform_ip = GST_DEBUG_FUNCPTR(gst_diver_analyser_transform_ip);
  trans_class->sink_event = GST_DEBUG_FUNCPTR(gst_diver_analyser_sink_event);
  trans_class->start = GST_DEBUG_FUNCPTR(gst_diver_analyser_start);
  trans_class->stop = GST_DEBUG_FUNCPTR(gst_diver_analyser_stop);
  gst_type_mark_as_plugin_api(GST_TYPE_DIVER_ANALYSER, GstPluginAPIFlags(0));
  GST_DEBUG_CATEGORY_INIT(gst_diver_analyser_debug, "diveranalyser", 0, "divertrack analyser base");
}

static void gst_diver_analyser_init(GstDiverAnalyser *self) {
  gst_base_transform_set_in_place(GST_BASE_TRANSFORM(self), TRUE);
  gst_base_transform_set_passthrough(GST_BASE_TRANSFORM(self), FALSE);
}
