// diveroverlay: draws the diver track, gait candidates, blobs, the colour mask, the gait
// heat map, the spectrum inset and the ground truth from GstDiverMeta onto the frame.
// The only element of the set that writes pixels.
#include "diveroverlay.h"

#include <gst/video/video.h>

#include "diverframe.h"
#include "gstdivermeta.h"
#include "overlay/overlay_canvas.h"
#include "overlay/overlay_painter.h"

GST_DEBUG_CATEGORY_STATIC(gst_diver_overlay_debug);
#define GST_CAT_DEFAULT gst_diver_overlay_debug

#define OVERLAY_FORMATS \
  "{ I420, YV12, NV12, NV21, RGB, BGR, RGBx, BGRx, xRGB, xBGR, RGBA, BGRA, ARGB, ABGR }"

namespace {

struct Settings {
  divertrack::OverlayLayers layers;
  guint line_width = 0;
};

}  // namespace

struct _GstDiverOverlay {
  GstVideoFilter parent;
  Settings settings;
  divertrack::DiverFrame *scene;  // refilled per frame; its vectors keep their storage
};

enum {
  PROP_0,
  PROP_SHOW_TRACK,
  PROP_SHOW_GAIT,
  PROP_SHOW_BLOBS,
  PROP_SHOW_MASK,
  PROP_SHOW_HEATMAP,
  PROP_SHOW_SPECTRUM,
  PROP_SHOW_TRUTH,
  PROP_SHOW_LABELS,
  PROP_LINE_WIDTH,
};

#define gst_diver_overlay_parent_class parent_class
G_DEFINE_TYPE(GstDiverOverlay, gst_diver_overlay, GST_TYPE_VIDEO_FILTER);
GST_ELEMENT_REGISTER_DEFINE(diveroverlay, "diveroverlay", GST_RANK_NONE, GST_TYPE_DIVER_OVERLAY);

static GstStaticPadTemplate sink_template = GST_STATIC_PAD_TEMPLATE(
    "sink", GST_PAD_SINK, GST_PAD_ALWAYS, GST_STATIC_CAPS(GST_VIDEO_CAPS_MAKE(OVERLAY_FORMATS)));
static GstStaticPadTemplate src_template = GST_STATIC_PAD_TEMPLATE(
    "src", GST_PAD_SRC, GST_PAD_ALWAYS, GST_STATIC_CAPS(GST_VIDEO_CAPS_MAKE(OVERLAY_FORMATS)));

static bool *layer_flag(Settings &s, guint prop_id) {
  switch (prop_id) {
    case PROP_SHOW_TRACK:
      return &s.layers.track;
    case PROP_SHOW_GAIT:
      return &s.layers.gait;
    case PROP_SHOW_BLOBS:
      return &s.layers.blobs;
    case PROP_SHOW_MASK:
      return &s.layers.mask;
    case PROP_SHOW_HEATMAP:
      return &s.layers.heatmap;
    case PROP_SHOW_SPECTRUM:
      return &s.layers.spectrum;
    case PROP_SHOW_TRUTH:
      return &s.layers.truth;
    case PROP_SHOW_LABELS:
      return &s.layers.labels;
    default:
      return nullptr;
  }
}

static void gst_diver_overlay_set_property(GObject *object, guint prop_id, const GValue *value,
                                           GParamSpec *pspec) {
  GstDiverOverlay *self = GST_DIVER_OVERLAY(object);
  GST_OBJECT_LOCK(self);
  if (bool *flag = layer_flag(self->settings, prop_id))
    *flag = g_value_get_boolean(value);
  else if (prop_id == PROP_LINE_WIDTH)
    self->settings.line_width = g_value_get_uint(value);
  else
    G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec);
  GST_OBJECT_UNLOCK(self);
}

static void gst_diver_overlay_get_property(GObject *object, guint prop_id, GValue *value,
                                           GParamSpec *pspec) {
  GstDiverOverlay *self = GST_DIVER_OVERLAY(object);
  GST_OBJECT_LOCK(self);
  if (bool *flag = layer_flag(self->settings, prop_id))
    g_value_set_boolean(value, *flag);
  else if (prop_id == PROP_LINE_WIDTH)
    g_value_set_uint(value, self->settings.line_width);
  else
    G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec);
  GST_OBJECT_UNLOCK(self);
}

static divertrack::CanvasTarget canvas_target(GstVideoFrame *frame) {
  divertrack::CanvasTarget t;
  t.width = GST_VIDEO_FRAME_WIDTH(frame);
  t.height = GST_VIDEO_FRAME_HEIGHT(frame);
  const GstVideoFormat format = GST_VIDEO_FRAME_FORMAT(frame);
  if (GST_VIDEO_FORMAT_INFO_IS_RGB(frame->info.finfo)) {
    t.layout = divertrack::CanvasLayout::kPackedRgb;
    t.planes[0] = static_cast<uint8_t *>(GST_VIDEO_FRAME_PLANE_DATA(frame, 0));
    t.strides[0] = GST_VIDEO_FRAME_PLANE_STRIDE(frame, 0);
    t.pixel_step = GST_VIDEO_FRAME_COMP_PSTRIDE(frame, 0);
    t.r_offset = GST_VIDEO_FRAME_COMP_POFFSET(frame, 0);
    t.g_offset = GST_VIDEO_FRAME_COMP_POFFSET(frame, 1);
    t.b_offset = GST_VIDEO_FRAME_COMP_POFFSET(frame, 2);
  } else if (format == GST_VIDEO_FORMAT_NV12 || format == GST_VIDEO_FORMAT_NV21) {
    t.layout = divertrack::CanvasLayout::kYuv420SemiPlanar;
    t.planes[0] = static_cast<uint8_t *>(GST_VIDEO_FRAME_PLANE_DATA(frame, 0));
    t.strides[0] = GST_VIDEO_FRAME_PLANE_STRIDE(frame, 0);
    t.planes[1] = static_cast<uint8_t *>(GST_VIDEO_FRAME_PLANE_DATA(frame, 1));
    t.strides[1] = GST_VIDEO_FRAME_PLANE_STRIDE(frame, 1);
    t.chroma_swapped = format == GST_VIDEO_FORMAT_NV21;
  } else {
    // I420 and YV12: the component accessors already resolve YV12's plane order.
    t.layout = divertrack::CanvasLayout::kYuv420Planar;
    for (int c = 0; c < 3; ++c) {
      t.planes[c] = static_cast<uint8_t *>(GST_VIDEO_FRAME_COMP_DATA(frame, c));
      t.strides[c] = GST_VIDEO_FRAME_COMP_STRIDE(frame, c);
    }
  }
  return t;
}

static GstFlowReturn gst_diver_overlay_transform_frame_ip(GstVideoFilter *filter,
                                                          GstVideoFrame *frame) {
  GstDiverOverlay *self = GST_DIVER_OVERLAY(filter);
  GST_OBJECT_LOCK(self);
  const Settings s = self->settings;
  GST_OBJECT_UNLOCK(self);

  GstDiverMeta *meta = gst_buffer_get_diver_meta(frame->buffer);
  if (!meta)
    return GST_FLOW_OK;
  divertrack::ReadDiverMeta(meta, self->scene);
  divertrack::Canvas canvas(canvas_target(frame));
  divertrack::PaintOverlay(canvas, *self->scene, s.layers, int(s.line_width));
  return GST_FLOW_OK;
}

// Nothing to draw on a buffer without GstDiverMeta, or with every layer off: pass it through
// untouched, so it is not made writable (a full pixel copy behind a tee). The pattern of
// upstream's videobalance; set_passthrough takes the object lock, so ours is released first.
static void gst_diver_overlay_before_transform(GstBaseTransform *trans, GstBuffer *buf) {
  GstDiverOverlay *self = GST_DIVER_OVERLAY(trans);
  GST_OBJECT_LOCK(self);
  const divertrack::OverlayLayers l = self->settings.layers;
  GST_OBJECT_UNLOCK(self);
  const bool any_layer =
      l.track || l.gait || l.blobs || l.mask || l.heatmap || l.spectrum || l.truth;
  gst_base_transform_set_passthrough(trans, !any_layer || !gst_buffer_get_diver_meta(buf));
}

static void gst_diver_overlay_finalize(GObject *object) {
  GstDiverOverlay *self = GST_DIVER_OVERLAY(object);
  delete self->scene;
  self->scene = nullptr;
  G_OBJECT_CLASS(parent_class)->finalize(object);
}

static void gst_diver_overlay_class_init(GstDiverOverlayClass *klass) {
  GObjectClass *gobject_class = G_OBJECT_CLASS(klass);
  GstElementClass *element_class = GST_ELEMENT_CLASS(klass);
  GstVideoFilterClass *filter_class = GST_VIDEO_FILTER_CLASS(klass);

  gobject_class->set_property = gst_diver_overlay_set_property;
  gobject_class->get_property = gst_diver_overlay_get_property;
  gobject_class->finalize = gst_diver_overlay_finalize;

  const auto flags =
      GParamFlags(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_PLAYING);
  const divertrack::OverlayLayers defaults;
  struct {
    guint id;
    const char *name, *nick, *blurb;
    bool value;
  } layers[] = {
      {PROP_SHOW_TRACK, "show-track", "Show track",
       "Draw the diver track: a circle at the centre, the box, id, state and confidence",
       defaults.track},
      {PROP_SHOW_GAIT, "show-gait", "Show gait",
       "Draw the gait candidates with score and frequency", defaults.gait},
      {PROP_SHOW_BLOBS, "show-blobs", "Show blobs", "Draw the colour blobs and their centroids",
       defaults.blobs},
      {PROP_SHOW_MASK, "show-mask", "Show mask",
       "Tint the pixels of the flipper colour (needs colorblob export-mask=true)", defaults.mask},
      {PROP_SHOW_HEATMAP, "show-heatmap", "Show heat map",
       "Draw the gait score grid as a heat map (needs fouriergait export-grid=true)",
       defaults.heatmap},
      {PROP_SHOW_SPECTRUM, "show-spectrum", "Show spectrum",
       "Draw the best cell's amplitude spectrum as an inset (needs fouriergait "
       "export-spectrum=true)",
       defaults.spectrum},
      {PROP_SHOW_TRUTH, "show-truth", "Show truth",
       "Draw the ground-truth diver and fins boxes (from divertestsrc)", defaults.truth},
      {PROP_SHOW_LABELS, "show-labels", "Show labels", "Write text labels next to the shapes",
       defaults.labels},
  };
  for (const auto &l : layers)
    g_object_class_install_property(gobject_class, l.id,
                                    g_param_spec_boolean(l.name, l.nick, l.blurb, l.value, flags));
  g_object_class_install_property(
      gobject_class, PROP_LINE_WIDTH,
      g_param_spec_uint("line-width", "Line width",
                        "Line width in pixels (0 = scaled with the frame: 2 px at 720x480)", 0, 64,
                        0, flags));

  gst_element_class_set_static_metadata(
      element_class, "Diver overlay", "Filter/Effect/Video",
      "Draws the diver track, gait candidates, colour blobs, heat map and spectrum inset from "
      "GstDiverMeta",
      "gst-divertrack developers");
  gst_element_class_add_static_pad_template(element_class, &sink_template);
  gst_element_class_add_static_pad_template(element_class, &src_template);
  filter_class->transform_frame_ip = GST_DEBUG_FUNCPTR(gst_diver_overlay_transform_frame_ip);
  GstBaseTransformClass *trans_class = GST_BASE_TRANSFORM_CLASS(klass);
  trans_class->before_transform = GST_DEBUG_FUNCPTR(gst_diver_overlay_before_transform);
  trans_class->transform_ip_on_passthrough = FALSE;

  GST_DEBUG_CATEGORY_INIT(gst_diver_overlay_debug, "diveroverlay", 0, "Diver overlay");
}

static void gst_diver_overlay_init(GstDiverOverlay *self) {
  new (&self->settings) Settings();
  self->scene = new divertrack::DiverFrame();
}
