// diverfuse: reads the gait and blobs sections of GstDiverMeta, keeps one diver track over
// time, and writes the track section, a GstVideoRegionOfInterestMeta "diver" and a
// diver-location message on every buffer that holds a frame as its caps say. It reads no
// pixels.
#include "diverfuse.h"

#include <gst/video/video.h>

#include <vector>

#include "diverframe.h"
#include "elementmessage.h"
#include "fusion/diver_track_set.h"
#include "gstdivermeta.h"
#include "timestamporder.h"

GST_DEBUG_CATEGORY_STATIC(gst_diver_fuse_debug);
#define GST_CAT_DEFAULT gst_diver_fuse_debug

using divertrack::FusionMode;

namespace {

constexpr FusionMode kDefaultMode = FusionMode::kFused;
constexpr gdouble kDefaultCoastTime = 2.0;
constexpr gdouble kDefaultGate = 4.0;
constexpr gdouble kDefaultGaitMemory = 1.0;
constexpr guint kDefaultConfirmHits = 3;
constexpr gdouble kDefaultMinBlobArea = 0.0005;
constexpr gboolean kDefaultPostMessages = TRUE;
constexpr guint kDefaultMaxDivers = 1;
constexpr const char *kDefaultRoiType = "diver";
// Frame time when buffers carry no timestamp and the caps no rate.
constexpr double kFallbackFrameRate = 30.0;

struct Settings {
  FusionMode mode = kDefaultMode;
  gdouble coast_time = kDefaultCoastTime;
  gdouble gate = kDefaultGate;
  gdouble gait_memory = kDefaultGaitMemory;
  guint confirm_hits = kDefaultConfirmHits;
  gdouble min_blob_area = kDefaultMinBlobArea;
  gboolean post_messages = kDefaultPostMessages;
  guint max_divers = kDefaultMaxDivers;
  GQuark roi_type = 0;  // interned at init: copying it per frame allocates nothing
};

struct State {
  divertrack::DiverTrackSet tracks;
  divertrack::DiverFrame frame;  // what the meta said about this buffer
  std::vector<divertrack::GaitEvidence> gait;
  std::vector<divertrack::BlobEvidence> blobs;
  guint64 frames = 0;  // since the last reset, for streams without timestamps
  TimestampOrder timestamps;
};

}  // namespace

struct _GstDiverFuse {
  GstDiverAnalyser parent;
  Settings settings;
  State *state;
};

enum {
  PROP_0,
  PROP_MODE,
  PROP_COAST_TIME,
  PROP_GATE,
  PROP_GAIT_MEMORY,
  PROP_CONFIRM_HITS,
  PROP_MIN_BLOB_AREA,
  PROP_ROI_TYPE,
  PROP_POST_MESSAGES,
  PROP_MAX_DIVERS,
};

GType gst_diver_fuse_mode_get_type(void) {
  static gsize id = 0;
  static const GEnumValue values[] = {
      {int(FusionMode::kFused),
       "Gait and colour: regions both agree on, each cue weighting "
       "and bridging the other; a crossing swimmer alone where colour sees nothing; where the "
       "cues rarely agree in the stream (the strongest kick seldom on a blob), no track "
       "starts",
       "fused"},
      {int(FusionMode::kGaitOnly), "Gait only (the paper's standalone Fourier tracker)",
       "gait-only"},
      {int(FusionMode::kColorOnly), "Colour blobs only", "color-only"},
      {0, nullptr, nullptr}};
  if (g_once_init_enter(&id))
    g_once_init_leave(&id, g_enum_register_static("GstDiverFuseMode", values));
  return GType(id);
}

#define gst_diver_fuse_parent_class parent_class
G_DEFINE_TYPE(GstDiverFuse, gst_diver_fuse, GST_TYPE_DIVER_ANALYSER);
GST_ELEMENT_REGISTER_DEFINE(diverfuse, "diverfuse", GST_RANK_NONE, GST_TYPE_DIVER_FUSE);

static GstStaticPadTemplate sink_template =
    GST_STATIC_PAD_TEMPLATE("sink", GST_PAD_SINK, GST_PAD_ALWAYS,
                            GST_STATIC_CAPS(GST_VIDEO_CAPS_MAKE(GST_VIDEO_FORMATS_ALL)));
static GstStaticPadTemplate src_template =
    GST_STATIC_PAD_TEMPLATE("src", GST_PAD_SRC, GST_PAD_ALWAYS,
                            GST_STATIC_CAPS(GST_VIDEO_CAPS_MAKE(GST_VIDEO_FORMATS_ALL)));

static void gst_diver_fuse_set_property(GObject *object, guint prop_id, const GValue *value,
                                        GParamSpec *pspec) {
  GstDiverFuse *self = GST_DIVER_FUSE(object);
  Settings &s = self->settings;
  GST_OBJECT_LOCK(self);
  switch (prop_id) {
    case PROP_MODE:
      s.mode = FusionMode(g_value_get_enum(value));
      break;
    case PROP_COAST_TIME:
      s.coast_time = g_value_get_double(value);
      break;
    case PROP_GATE:
      s.gate = g_value_get_double(value);
      break;
    case PROP_GAIT_MEMORY:
      s.gait_memory = g_value_get_double(value);
      break;
    case PROP_CONFIRM_HITS:
      s.confirm_hits = g_value_get_uint(value);
      break;
    case PROP_MIN_BLOB_AREA:
      s.min_blob_area = g_value_get_double(value);
      break;
    case PROP_ROI_TYPE: {
      const char *type = g_value_get_string(value);
      s.roi_type = g_quark_from_string(type && *type ? type : kDefaultRoiType);
      break;
    }
    case PROP_POST_MESSAGES:
      s.post_messages = g_value_get_boolean(value);
      break;
    case PROP_MAX_DIVERS:
      s.max_divers = g_value_get_uint(value);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK(self);
}

static void gst_diver_fuse_get_property(GObject *object, guint prop_id, GValue *value,
                                        GParamSpec *pspec) {
  GstDiverFuse *self = GST_DIVER_FUSE(object);
  const Settings &s = self->settings;
  GST_OBJECT_LOCK(self);
  switch (prop_id) {
    case PROP_MODE:
      g_value_set_enum(value, int(s.mode));
      break;
    case PROP_COAST_TIME:
      g_value_set_double(value, s.coast_time);
      break;
    case PROP_GATE:
      g_value_set_double(value, s.gate);
      break;
    case PROP_GAIT_MEMORY:
      g_value_set_double(value, s.gait_memory);
      break;
    case PROP_CONFIRM_HITS:
      g_value_set_uint(value, s.confirm_hits);
      break;
    case PROP_MIN_BLOB_AREA:
      g_value_set_double(value, s.min_blob_area);
      break;
    case PROP_ROI_TYPE:
      g_value_set_string(value, g_quark_to_string(s.roi_type));
      break;
    case PROP_POST_MESSAGES:
      g_value_set_boolean(value, s.post_messages);
      break;
    case PROP_MAX_DIVERS:
      g_value_set_uint(value, s.max_divers);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK(self);
}

static void gst_diver_fuse_set_info(GstDiverAnalyser *analyser, const GstVideoInfo *previous,
                                    const GstVideoInfo *info) {
  // Positions in the old frame size mean nothing in the new one.
  if (!previous || info->width != previous->width || info->height != previous->height)
    gst_diver_analyser_request_reset(analyser);
}

static void gst_diver_fuse_reset(GstDiverAnalyser *analyser) {
  GstDiverFuse *self = GST_DIVER_FUSE(analyser);
  GST_DEBUG_OBJECT(self, "discontinuity: the track restarts");
  self->state->tracks.Reset();
  self->state->frames = 0;
  self->state->timestamps.Restart();
}

static gboolean gst_diver_fuse_start(GstBaseTransform *trans) {
  // A new run numbers its tracks from 1 again (a reset keeps counting).
  GST_DIVER_FUSE(trans)->state->tracks = divertrack::DiverTrackSet();
  return GST_BASE_TRANSFORM_CLASS(parent_class)->start(trans);
}

static void add_roi(GstBuffer *buf, const GstDiverTrack &t, GQuark roi_type) {
  GstVideoRegionOfInterestMeta *roi = gst_buffer_add_video_region_of_interest_meta_id(
      buf, roi_type, guint(t.box.x), guint(t.box.y), guint(t.box.w), guint(t.box.h));
  roi->id = gint(t.id);  // not assigned by GStreamer: the track id ties frames together
  // Convenience for ROI consumers; videoscale drops these params (GstDiverMeta keeps all).
  gst_video_region_of_interest_meta_add_param(
      roi, gst_structure_new("diver", "confidence", G_TYPE_DOUBLE, t.confidence, "state",
                             G_TYPE_STRING, gst_diver_track_state_get_nick(t.state), "source",
                             G_TYPE_STRING, gst_diver_track_source_get_nick(t.source), "id",
                             G_TYPE_UINT, t.id, nullptr));
}

static GstMessage *location_message(GstDiverFuse *self, GstBuffer *buf, const GstDiverTrack &t) {
  GstStructure *s =
      DivertrackMessageStructure("diver-location", &GST_BASE_TRANSFORM(self)->segment, buf);
  const bool valid =
      t.state == GST_DIVER_TRACK_STATE_TRACKING || t.state == GST_DIVER_TRACK_STATE_COASTING;
  gst_structure_set(s, "state", G_TYPE_STRING, gst_diver_track_state_get_nick(t.state), "valid",
                    G_TYPE_BOOLEAN, valid, "id", G_TYPE_UINT, t.id, "confidence", G_TYPE_DOUBLE,
                    t.confidence, nullptr);
  if (valid) {
    gst_structure_set(s, "x", G_TYPE_INT, t.box.x, "y", G_TYPE_INT, t.box.y, "w", G_TYPE_INT,
                      t.box.w, "h", G_TYPE_INT, t.box.h, "cx", G_TYPE_DOUBLE, t.cx, "cy",
                      G_TYPE_DOUBLE, t.cy, "vx", G_TYPE_DOUBLE, t.vx, "vy", G_TYPE_DOUBLE, t.vy,
                      "source", G_TYPE_STRING, gst_diver_track_source_get_nick(t.source), nullptr);
  }
  return gst_message_new_element(GST_OBJECT(self), s);
}

// The frame's pixels are not read: mapping it only proves the buffer is what the caps say.
static GstFlowReturn gst_diver_fuse_analyse(GstDiverAnalyser *analyser, GstBuffer *buf,
                                            const GstVideoFrame *) {
  GstDiverFuse *self = GST_DIVER_FUSE(analyser);
  State *state = self->state;
  const GstVideoInfo *info = gst_diver_analyser_get_info(analyser);

  GST_OBJECT_LOCK(self);
  const Settings s = self->settings;
  GST_OBJECT_UNLOCK(self);

  // Time of this frame: the PTS (a stray one held at the last in-order time, so that one bad
  // timestamp does not restart the track), else frames counted at the caps' rate.
  GstClockTime pts = GST_BUFFER_PTS(buf);
  if (state->timestamps.Check(pts) == TimestampOrder::Verdict::kStray)
    pts = state->timestamps.last();
  double t;
  if (GST_CLOCK_TIME_IS_VALID(pts)) {
    t = double(pts) / GST_SECOND;
  } else {
    const double fps =
        info->fps_n > 0 && info->fps_d > 0 ? double(info->fps_n) / info->fps_d : kFallbackFrameRate;
    t = state->frames / fps;
  }
  state->frames++;

  divertrack::DiverTrackerParams params;
  params.mode = s.mode;
  params.coast_time = s.coast_time;
  params.gate = s.gate;
  params.gait_memory = s.gait_memory;
  params.confirm_hits = int(s.confirm_hits);
  params.min_blob_area = s.min_blob_area;

  // The base class hands analyse a writable buffer (in place, not passthrough).
  GstDiverMeta *meta = gst_buffer_get_or_add_diver_meta(buf);
  divertrack::ReadDiverMeta(meta, &state->frame);
  const divertrack::FrameEvidence evidence =
      divertrack::GatherEvidence(state->frame, t, GST_VIDEO_INFO_WIDTH(info),
                                 GST_VIDEO_INFO_HEIGHT(info), &state->gait, &state->blobs);
  state->tracks.Update(evidence, params, int(s.max_divers));
  const divertrack::TrackOutput &out = state->tracks.primary();
  divertrack::WriteTrack(meta, out);
  for (const divertrack::TrackOutput &other : state->tracks.others())
    divertrack::AddTrack(meta, other);
  const GstDiverTrack track = *gst_diver_meta_get_track(meta);
  if (out.valid() && track.box.w > 0 && track.box.h > 0)
    add_roi(buf, track, s.roi_type);
  GST_LOG_OBJECT(self, "%s id %u at %.1f,%.1f confidence %.2f",
                 gst_diver_track_state_get_nick(track.state), track.id, track.cx, track.cy,
                 track.confidence);

  if (s.post_messages)
    gst_element_post_message(GST_ELEMENT(self), location_message(self, buf, track));
  return GST_FLOW_OK;
}

static void gst_diver_fuse_finalize(GObject *object) {
  GstDiverFuse *self = GST_DIVER_FUSE(object);
  delete self->state;
  self->state = nullptr;
  G_OBJECT_CLASS(parent_class)->finalize(object);
}

static void gst_diver_fuse_class_init(GstDiverFuseClass *klass) {
  GObjectClass *gobject_class = G_OBJECT_CLASS(klass);
  GstElementClass *element_class = GST_ELEMENT_CLASS(klass);
  GstBaseTransformClass *trans_class = GST_BASE_TRANSFORM_CLASS(klass);
  GstDiverAnalyserClass *analyser_class = GST_DIVER_ANALYSER_CLASS(klass);

  gobject_class->set_property = gst_diver_fuse_set_property;
  gobject_class->get_property = gst_diver_fuse_get_property;
  gobject_class->finalize = gst_diver_fuse_finalize;

  const auto flags =
      GParamFlags(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_PLAYING);
  g_object_class_install_property(
      gobject_class, PROP_MODE,
      g_param_spec_enum("mode", "Mode", "Which evidence makes the track", GST_TYPE_DIVER_FUSE_MODE,
                        int(kDefaultMode), flags));
  g_object_class_install_property(
      gobject_class, PROP_COAST_TIME,
      g_param_spec_double("coast-time", "Coast time",
                          "Seconds a track is predicted without evidence before it is lost (a "
                          "coast stops steering sooner: once the prediction is more likely off "
                          "the diver than on, leaves the frame, or a swimmer's silhouette is "
                          "seen elsewhere)",
                          0.0, 60.0, kDefaultCoastTime, flags));
  g_object_class_install_property(
      gobject_class, PROP_GATE,
      g_param_spec_double("gate", "Gate",
                          "Association gate in standard deviations of the predicted position", 0.5,
                          20.0, kDefaultGate, flags));
  g_object_class_install_property(
      gobject_class, PROP_GAIT_MEMORY,
      g_param_spec_double("gait-memory", "Gait memory",
                          "Seconds a gait detection keeps weighting the colour blobs (bridges "
                          "fouriergait interval > 1)",
                          0.0, 30.0, kDefaultGaitMemory, flags));
  g_object_class_install_property(gobject_class, PROP_CONFIRM_HITS,
                                  g_param_spec_uint("confirm-hits", "Confirm hits",
                                                    "Consistent detections needed to start a track",
                                                    1, 1000, kDefaultConfirmHits, flags));
  g_object_class_install_property(
      gobject_class, PROP_MIN_BLOB_AREA,
      g_param_spec_double("min-blob-area", "Minimum blob area",
                          "Blobs smaller than this fraction of the frame carry no weight", 0.0, 1.0,
                          kDefaultMinBlobArea, flags));
  g_object_class_install_property(
      gobject_class, PROP_ROI_TYPE,
      g_param_spec_string("roi-type", "ROI type",
                          "roi_type of the GstVideoRegionOfInterestMeta mirroring the track",
                          kDefaultRoiType, flags));
  g_object_class_install_property(
      gobject_class, PROP_POST_MESSAGES,
      g_param_spec_boolean("post-messages", "Post messages",
                           "Post a 'diver-location' element message for every buffer",
                           kDefaultPostMessages, flags));
  g_object_class_install_property(
      gobject_class, PROP_MAX_DIVERS,
      g_param_spec_uint(
          "max-divers", "Maximum divers",
          "How many divers are tracked at once, one track each with its own id (a buddy pair: "
          "2). The first diver acquired is the first track (the followed one) through its "
          "losses; the others follow it in the track section, and evidence on one diver's "
          "track never starts or feeds another's. 1: the followed diver alone",
          1, divertrack::DiverTrackSet::kMaxDivers, kDefaultMaxDivers, flags));

  gst_element_class_set_static_metadata(
      element_class, "Diver track fusion", "Filter/Analyzer/Video",
      "Fuses gait and colour evidence (GstDiverMeta) into diver tracks over time (one per "
      "diver, max-divers) and mirrors the followed one as a GstVideoRegionOfInterestMeta",
      "gst-divertrack developers");
  gst_element_class_add_static_pad_template(element_class, &sink_template);
  gst_element_class_add_static_pad_template(element_class, &src_template);

  trans_class->start = GST_DEBUG_FUNCPTR(gst_diver_fuse_start);
  analyser_class->set_info = GST_DEBUG_FUNCPTR(gst_diver_fuse_set_info);
  analyser_class->reset = GST_DEBUG_FUNCPTR(gst_diver_fuse_reset);
  analyser_class->analyse = GST_DEBUG_FUNCPTR(gst_diver_fuse_analyse);

  gst_type_mark_as_plugin_api(GST_TYPE_DIVER_FUSE_MODE, GstPluginAPIFlags(0));
  GST_DEBUG_CATEGORY_INIT(gst_diver_fuse_debug, "diverfuse", 0, "Diver track fusion");
  analyser_class->debug_category = gst_diver_fuse_debug;
}

static void gst_diver_fuse_init(GstDiverFuse *self) {
  new (&self->settings) Settings();
  self->settings.roi_type = g_quark_from_static_string(kDefaultRoiType);
  self->state = new State();
  self->state->gait.reserve(GST_DIVER_META_MAX_GAIT_CANDIDATES);
  self->state->blobs.reserve(GST_DIVER_META_MAX_BLOBS);
}
