// colorblob: finds regions of the flipper colour (an HSV box after underwater white balance)
// and attaches them to the buffer's GstDiverMeta as blobs. Pixels pass through untouched:
// the buffer is mapped READ and only its metadata is written.
#include "colorblob.h"

#include <gst/video/video.h>

#include <vector>

#include "colour/blob_extractor.h"
#include "colour/color_segmenter.h"
#include "colour/fin_colour_model.h"
#include "colour/hsv_calibration.h"
#include "colour/veil_estimate.h"
#include "colour/water_learning.h"
#include "colour/water_model.h"
#include "diverframe.h"
#include "elementmessage.h"
#include "frameaccess.h"
#include "gstdivermeta.h"

GST_DEBUG_CATEGORY_STATIC(gst_color_blob_debug);
#define GST_CAT_DEFAULT gst_color_blob_debug

using divertrack::ColorPreset;
using divertrack::HsvBox;
using divertrack::WhiteBalance;

namespace {

constexpr ColorPreset kDefaultPreset = ColorPreset::kYellow;
constexpr WhiteBalance kDefaultWhiteBalance = WhiteBalance::kGrayWorld;
constexpr guint kDefaultOpen = 3;
constexpr guint kDefaultClose = 3;
constexpr gdouble kDefaultMinArea = 0.0005;
constexpr gdouble kDefaultMaxArea = 0.5;
constexpr gdouble kDefaultMinFill = 0.25;
constexpr guint kDefaultMaxBlobs = 8;
constexpr gdouble kDefaultPercentile = 0.05;
constexpr gboolean kDefaultExportMask = FALSE;
constexpr gboolean kDefaultPostMessages = TRUE;
constexpr gboolean kDefaultWaterModel = TRUE;
// calibrate compares the region with the rest of the frame, every second block of it (a
// quarter of the frame is plenty for a histogram and halves the cost of a 1080p request).
constexpr int kCalibrationSurroundStep = 2;
constexpr guint kMaxMorphology = 31;

// What the properties set. Read and written under the object lock; copied once per frame.
struct Settings {
  ColorPreset preset = kDefaultPreset;
  HsvBox box = divertrack::PresetBox(kDefaultPreset);
  WhiteBalance white_balance = kDefaultWhiteBalance;
  gdouble white_balance_strength = divertrack::kDefaultGrayWorldStrength;
  guint open = kDefaultOpen;
  guint close = kDefaultClose;
  gdouble min_area = kDefaultMinArea;
  gdouble max_area = kDefaultMaxArea;
  gdouble min_fill = kDefaultMinFill;
  guint max_blobs = kDefaultMaxBlobs;
  gdouble calibration_percentile = kDefaultPercentile;
  gboolean export_mask = kDefaultExportMask;
  gboolean post_messages = kDefaultPostMessages;
  gboolean water_model = kDefaultWaterModel;
  gdouble max_extent = divertrack::MaxFinExtent();
  gdouble min_transmission = divertrack::PresetMinTransmission(kDefaultPreset);
  // The box came from calibrate: State's fin colour model refines it. Setting a preset or a
  // threshold makes the box the user's own again.
  bool fins_learnt = false;
  // A calibrate request waiting for the next frame (frame pixels).
  bool calibrate_pending = false;
  gint cal_x = 0, cal_y = 0, cal_w = 0, cal_h = 0;
};

// What the caps and the stream create. Rebuilt on caps, reset on flush and stream start.
struct State {
  divertrack::ColorSegmenter segmenter;
  divertrack::BlobExtractor extractor;
  std::vector<divertrack::Blob> blobs;
  divertrack::DiverFrame frame;  // the blobs section as the meta gets it
  std::vector<divertrack::Hsv> samples, surround;
  divertrack::FinColourModel fin_model;
  divertrack::WaterModel water;
  divertrack::VeilingLightEstimate veil;
  bool water_active = false;
  std::vector<divertrack::Box> fin_boxes;  // the accepted blobs, kept out of the water
  // The last settings that passed validation: used while the current ones do not.
  HsvBox box = divertrack::PresetBox(kDefaultPreset);
  double min_area = kDefaultMinArea, max_area = kDefaultMaxArea;
  bool warned_box = false;
  bool warned_area = false;
};

// The water's colours and its veiling light, learnt afresh.
void forget_water(State *state) {
  state->water.Reset();
  state->veil.Reset();
}

}  // namespace

struct _GstColorBlob {
  GstDiverAnalyser parent;
  Settings settings;
  State *state;
};

enum {
  PROP_0,
  PROP_PRESET,
  PROP_HUE_MIN,
  PROP_HUE_MAX,
  PROP_SATURATION_MIN,
  PROP_SATURATION_MAX,
  PROP_VALUE_MIN,
  PROP_VALUE_MAX,
  PROP_WHITE_BALANCE,
  PROP_WHITE_BALANCE_STRENGTH,
  PROP_OPEN,
  PROP_CLOSE,
  PROP_MIN_AREA,
  PROP_MAX_AREA,
  PROP_MIN_FILL,
  PROP_MAX_BLOBS,
  PROP_CALIBRATION_PERCENTILE,
  PROP_EXPORT_MASK,
  PROP_POST_MESSAGES,
  PROP_WATER_MODEL,
  PROP_MAX_EXTENT,
  PROP_MIN_TRANSMISSION,
  N_PROPERTIES
};

enum { SIGNAL_CALIBRATE, N_SIGNALS };

static GParamSpec *properties[N_PROPERTIES];
static guint signals[N_SIGNALS];

GType gst_color_blob_preset_get_type(void) {
  static gsize id = 0;
  static const GEnumValue values[] = {
      {int(ColorPreset::kYellow), "Yellow fins", "yellow"},
      {int(ColorPreset::kOrange), "Orange fins", "orange"},
      {int(ColorPreset::kRed), "Red fins (hue wraps around 0)", "red"},
      {int(ColorPreset::kBlue), "Blue fins", "blue"},
      {int(ColorPreset::kBlack), "Black fins", "black"},
      {int(ColorPreset::kWhite), "White fins", "white"},
      {int(ColorPreset::kCustom), "The hue/saturation/value properties (set or calibrated)",
       "custom"},
      {0, nullptr, nullptr}};
  if (g_once_init_enter(&id))
    g_once_init_leave(&id, g_enum_register_static("GstColorBlobPreset", values));
  return GType(id);
}

GType gst_color_blob_white_balance_get_type(void) {
  static gsize id = 0;
  static const GEnumValue values[] = {
      {int(WhiteBalance::kNone), "None: threshold the colours as they are", "none"},
      {int(WhiteBalance::kGrayWorld), "Gray world: make the frame's mean colour neutral",
       "gray-world"},
      {0, nullptr, nullptr}};
  if (g_once_init_enter(&id))
    g_once_init_leave(&id, g_enum_register_static("GstColorBlobWhiteBalance", values));
  return GType(id);
}

#define gst_color_blob_parent_class parent_class
G_DEFINE_TYPE(GstColorBlob, gst_color_blob, GST_TYPE_DIVER_ANALYSER);
GST_ELEMENT_REGISTER_DEFINE(colorblob, "colorblob", GST_RANK_NONE, GST_TYPE_COLOR_BLOB);

static GstStaticPadTemplate sink_template =
    GST_STATIC_PAD_TEMPLATE("sink", GST_PAD_SINK, GST_PAD_ALWAYS,
                            GST_STATIC_CAPS(GST_VIDEO_CAPS_MAKE(DIVERTRACK_COLOR_FORMATS)));
static GstStaticPadTemplate src_template =
    GST_STATIC_PAD_TEMPLATE("src", GST_PAD_SRC, GST_PAD_ALWAYS,
                            GST_STATIC_CAPS(GST_VIDEO_CAPS_MAKE(DIVERTRACK_COLOR_FORMATS)));

static void gst_color_blob_set_property(GObject *object, guint prop_id, const GValue *value,
                                        GParamSpec *pspec) {
  GstColorBlob *self = GST_COLOR_BLOB(object);
  Settings &s = self->settings;
  bool box_changed = false, preset_changed = false;
  GST_OBJECT_LOCK(self);
  // Setting a threshold means the user's own box: the preset becomes custom.
  auto set_bound = [&](int *field) {
    *field = int(g_value_get_uint(value));
    preset_changed = s.preset != ColorPreset::kCustom;
    s.preset = ColorPreset::kCustom;
    s.fins_learnt = false;
  };
  switch (prop_id) {
    case PROP_PRESET:
      s.preset = ColorPreset(g_value_get_enum(value));
      s.fins_learnt = false;
      // A named preset loads its box; custom keeps the current thresholds.
      if (s.preset != ColorPreset::kCustom) {
        s.box = divertrack::PresetBox(s.preset);
        s.min_transmission = divertrack::PresetMinTransmission(s.preset);
        box_changed = true;
      }
      break;
    case PROP_HUE_MIN:
      set_bound(&s.box.hue_min);
      break;
    case PROP_HUE_MAX:
      set_bound(&s.box.hue_max);
      break;
    case PROP_SATURATION_MIN:
      set_bound(&s.box.sat_min);
      break;
    case PROP_SATURATION_MAX:
      set_bound(&s.box.sat_max);
      break;
    case PROP_VALUE_MIN:
      set_bound(&s.box.val_min);
      break;
    case PROP_VALUE_MAX:
      set_bound(&s.box.val_max);
      break;
    case PROP_WHITE_BALANCE_STRENGTH:
      s.white_balance_strength = g_value_get_double(value);
      break;
    case PROP_WHITE_BALANCE:
      s.white_balance = WhiteBalance(g_value_get_enum(value));
      break;
    case PROP_OPEN:
      s.open = g_value_get_uint(value);
      break;
    case PROP_CLOSE:
      s.close = g_value_get_uint(value);
      break;
    case PROP_MIN_AREA:
      s.min_area = g_value_get_double(value);
      break;
    case PROP_MAX_AREA:
      s.max_area = g_value_get_double(value);
      break;
    case PROP_MIN_FILL:
      s.min_fill = g_value_get_double(value);
      break;
    case PROP_MAX_BLOBS:
      s.max_blobs = g_value_get_uint(value);
      break;
    case PROP_CALIBRATION_PERCENTILE:
      s.calibration_percentile = g_value_get_double(value);
      break;
    case PROP_EXPORT_MASK:
      s.export_mask = g_value_get_boolean(value);
      break;
    case PROP_POST_MESSAGES:
      s.post_messages = g_value_get_boolean(value);
      break;
    case PROP_WATER_MODEL:
      s.water_model = g_value_get_boolean(value);
      break;
    case PROP_MAX_EXTENT:
      s.max_extent = g_value_get_double(value);
      break;
    case PROP_MIN_TRANSMISSION:
      s.min_transmission = g_value_get_double(value);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK(self);
  // Notified with the lock released: handlers may read properties.
  if (preset_changed)
    g_object_notify_by_pspec(object, properties[PROP_PRESET]);
  if (box_changed) {
    for (int p = PROP_HUE_MIN; p <= PROP_VALUE_MAX; ++p)
      g_object_notify_by_pspec(object, properties[p]);
    g_object_notify_by_pspec(object, properties[PROP_MIN_TRANSMISSION]);
  }
}

static void gst_color_blob_get_property(GObject *object, guint prop_id, GValue *value,
                                        GParamSpec *pspec) {
  GstColorBlob *self = GST_COLOR_BLOB(object);
  const Settings &s = self->settings;
  GST_OBJECT_LOCK(self);
  switch (prop_id) {
    case PROP_PRESET:
      g_value_set_enum(value, int(s.preset));
      break;
    case PROP_HUE_MIN:
      g_value_set_uint(value, guint(s.box.hue_min));
      break;
    case PROP_HUE_MAX:
      g_value_set_uint(value, guint(s.box.hue_max));
      break;
    case PROP_SATURATION_MIN:
      g_value_set_uint(value, guint(s.box.sat_min));
      break;
    case PROP_SATURATION_MAX:
      g_value_set_uint(value, guint(s.box.sat_max));
      break;
    case PROP_VALUE_MIN:
      g_value_set_uint(value, guint(s.box.val_min));
      break;
    case PROP_VALUE_MAX:
      g_value_set_uint(value, guint(s.box.val_max));
      break;
    case PROP_WHITE_BALANCE_STRENGTH:
      g_value_set_double(value, s.white_balance_strength);
      break;
    case PROP_WHITE_BALANCE:
      g_value_set_enum(value, int(s.white_balance));
      break;
    case PROP_OPEN:
      g_value_set_uint(value, s.open);
      break;
    case PROP_CLOSE:
      g_value_set_uint(value, s.close);
      break;
    case PROP_MIN_AREA:
      g_value_set_double(value, s.min_area);
      break;
    case PROP_MAX_AREA:
      g_value_set_double(value, s.max_area);
      break;
    case PROP_MIN_FILL:
      g_value_set_double(value, s.min_fill);
      break;
    case PROP_MAX_BLOBS:
      g_value_set_uint(value, s.max_blobs);
      break;
    case PROP_CALIBRATION_PERCENTILE:
      g_value_set_double(value, s.calibration_percentile);
      break;
    case PROP_EXPORT_MASK:
      g_value_set_boolean(value, s.export_mask);
      break;
    case PROP_POST_MESSAGES:
      g_value_set_boolean(value, s.post_messages);
      break;
    case PROP_WATER_MODEL:
      g_value_set_boolean(value, s.water_model);
      break;
    case PROP_MAX_EXTENT:
      g_value_set_double(value, s.max_extent);
      break;
    case PROP_MIN_TRANSMISSION:
      g_value_set_double(value, s.min_transmission);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK(self);
}

// The calibrate action: remembered under the lock, carried out on the next frame in the
// streaming thread (the only place a frame is at hand).
static gboolean gst_color_blob_calibrate(GstColorBlob *self, gint x, gint y, gint w, gint h) {
  if (w <= 0 || h <= 0) {
    GST_WARNING_OBJECT(self, "calibrate: empty region %dx%d ignored", w, h);
    return FALSE;
  }
  // Clipped to the frame when its size is known (the caps are read from the pad: this runs in
  // the application's thread); before caps the frame clips it.
  GstCaps *caps = gst_pad_get_current_caps(GST_BASE_TRANSFORM_SINK_PAD(self));
  GstVideoInfo info;
  const bool sized = caps && gst_video_info_from_caps(&info, caps);
  if (caps)
    gst_caps_unref(caps);
  if (sized &&
      divertrack::ClipRegion(x, y, w, h, GST_VIDEO_INFO_WIDTH(&info), GST_VIDEO_INFO_HEIGHT(&info))
          .empty()) {
    GST_WARNING_OBJECT(self, "calibrate: region %dx%d at %d,%d is outside the %dx%d frame", w, h, x,
                       y, GST_VIDEO_INFO_WIDTH(&info), GST_VIDEO_INFO_HEIGHT(&info));
    return FALSE;
  }
  GST_OBJECT_LOCK(self);
  Settings &s = self->settings;
  s.calibrate_pending = true;
  s.cal_x = x;
  s.cal_y = y;
  s.cal_w = w;
  s.cal_h = h;
  GST_OBJECT_UNLOCK(self);
  GST_INFO_OBJECT(self, "calibration on %dx%d at %d,%d requested for the next frame", w, h, x, y);
  return TRUE;
}

static void gst_color_blob_set_info(GstDiverAnalyser *analyser, const GstVideoInfo *,
                                    const GstVideoInfo *info) {
  State *state = GST_COLOR_BLOB(analyser)->state;
  // Scratch sized once per caps: the per-frame path does not allocate the mask.
  state->segmenter.Configure(GST_VIDEO_INFO_WIDTH(info), GST_VIDEO_INFO_HEIGHT(info));
  state->segmenter.Reset();
  state->blobs.reserve(GST_DIVER_META_MAX_BLOBS);
  state->fin_boxes.reserve(GST_DIVER_META_MAX_BLOBS);
  forget_water(state);
}

// A new scene may have another cast and other water: take the next frame's gains as they
// come and learn the water afresh.
static void gst_color_blob_reset(GstDiverAnalyser *analyser) {
  State *state = GST_COLOR_BLOB(analyser)->state;
  state->segmenter.Reset();
  forget_water(state);
}

static gboolean gst_color_blob_stop(GstBaseTransform *trans) {
  State *state = GST_COLOR_BLOB(trans)->state;
  // Release the frame-sized scratch (tables and masks).
  state->segmenter = divertrack::ColorSegmenter();
  state->extractor = divertrack::BlobExtractor();
  return GST_BASE_TRANSFORM_CLASS(parent_class)->stop(trans);
}

// Takes the current thresholds and areas if valid, else warns once and keeps the last valid.
static void validate_settings(GstColorBlob *self, State *state, const Settings &s) {
  const std::string problem = s.box.Problem();
  if (problem.empty()) {
    // Fins the old box missed were sampled as background: learn the water afresh.
    if (s.box != state->box)
      forget_water(state);
    state->box = s.box;
    state->warned_box = false;
  } else if (!state->warned_box) {
    state->warned_box = true;
    const HsvBox &b = state->box;
    GST_ELEMENT_WARNING(self, LIBRARY, SETTINGS, ("Invalid colour thresholds"),
                        ("%s: keeping hue %d-%d, saturation %d-%d, value %d-%d", problem.c_str(),
                         b.hue_min, b.hue_max, b.sat_min, b.sat_max, b.val_min, b.val_max));
  }
  if (s.min_area <= s.max_area) {
    state->min_area = s.min_area;
    state->max_area = s.max_area;
    state->warned_area = false;
  } else if (!state->warned_area) {
    state->warned_area = true;
    GST_ELEMENT_WARNING(self, LIBRARY, SETTINGS, ("Invalid blob area range"),
                        ("min-area %g is above max-area %g: keeping %g-%g", s.min_area, s.max_area,
                         state->min_area, state->max_area));
  }
}

// Learns the fins' colours from the requested region against the rest of the frame (the box
// from the region alone when it covers the frame); on success they become the custom preset.
// The rest of the frame and not a ring close around the region: a region drawn inside a fin
// would have a ring of fin.
static bool run_calibration(GstColorBlob *self, State *state, const Settings &s,
                            const divertrack::ColorSource &src, HsvBox *learnt, bool *fins_learnt) {
  state->samples.clear();
  state->surround.clear();
  state->segmenter.SampleRegion(src, s.cal_x, s.cal_y, s.cal_w, s.cal_h, &state->samples);
  state->segmenter.SampleOutside(src, s.cal_x, s.cal_y, s.cal_w, s.cal_h, kCalibrationSurroundStep,
                                 &state->surround);
  divertrack::FinColourParams params;
  params.envelope.percentile = s.calibration_percentile;
  const bool against_surround = !state->surround.empty();
  const bool ok = against_surround
                      ? state->fin_model.Learn(state->samples, state->surround, params, learnt)
                      : divertrack::LearnHsvBox(state->samples, params.envelope, learnt);
  if (!ok) {
    GST_ELEMENT_WARNING(self, STREAM, FAILED, ("Calibration failed"),
                        ("region %dx%d at %d,%d holds %zu samples in the %dx%d frame (at least "
                         "%d are needed), of which too few are likelier there than in the %zu "
                         "around it: thresholds unchanged",
                         s.cal_w, s.cal_h, s.cal_x, s.cal_y, state->samples.size(), src.width,
                         src.height, divertrack::kMinCalibrationSamples, state->surround.size()));
    return false;
  }
  GST_OBJECT_LOCK(self);
  self->settings.box = *learnt;
  self->settings.preset = ColorPreset::kCustom;
  self->settings.fins_learnt = against_surround;
  GST_OBJECT_UNLOCK(self);
  *fins_learnt = against_surround;
  // Fins the old thresholds missed were sampled as background: learn the water afresh.
  forget_water(state);
  state->box = *learnt;
  state->warned_box = false;
  GST_INFO_OBJECT(self,
                  "calibrated: hue %d-%d, saturation %d-%d, value %d-%d, %d colour bins against "
                  "%zu samples around it",
                  learnt->hue_min, learnt->hue_max, learnt->sat_min, learnt->sat_max,
                  learnt->val_min, learnt->val_max,
                  against_surround ? state->fin_model.accepted_bins() : 0, state->surround.size());
  return true;
}

// The background of this frame, away from the blobs taken as fins, into the water model.
static void update_water(State *state) {
  divertrack::LearnWater(state->segmenter, state->blobs, &state->fin_boxes, &state->water);
}

static void add_blob_meta(GstBuffer *buf, const Settings &s, State *state) {
  divertrack::FillBlobSection(state->blobs, s.export_mask ? &state->extractor.cleaned() : nullptr,
                              &state->frame);
  divertrack::WriteBlobSection(gst_buffer_get_or_add_diver_meta(buf), state->frame);
}

static GstMessage *blob_message(GstColorBlob *self, GstBuffer *buf, const State *state) {
  GstStructure *st =
      DivertrackMessageStructure("colorblob", &GST_BASE_TRANSFORM(self)->segment, buf);
  gst_structure_set(st, "blobs", G_TYPE_UINT, guint(state->blobs.size()), nullptr);
  if (!state->blobs.empty()) {
    const divertrack::Blob &b = state->blobs.front();
    gst_structure_set(st, "x", G_TYPE_INT, b.box.x, "y", G_TYPE_INT, b.box.y, "w", G_TYPE_INT,
                      b.box.width, "h", G_TYPE_INT, b.box.height, "cx", G_TYPE_DOUBLE, b.cx, "cy",
                      G_TYPE_DOUBLE, b.cy, "area", G_TYPE_UINT, guint(b.area), nullptr);
  }
  const divertrack::ChannelGains &g = state->segmenter.gains();
  gst_structure_set(st, "red-gain", G_TYPE_DOUBLE, g.r, "green-gain", G_TYPE_DOUBLE, g.g,
                    "blue-gain", G_TYPE_DOUBLE, g.b, nullptr);
  return gst_message_new_element(GST_OBJECT(self), st);
}

static GstMessage *calibrated_message(GstColorBlob *self, GstBuffer *buf, const HsvBox &b) {
  GstStructure *st =
      DivertrackMessageStructure("colorblob-calibrated", &GST_BASE_TRANSFORM(self)->segment, buf);
  gst_structure_set(st, "hue-min", G_TYPE_UINT, guint(b.hue_min), "hue-max", G_TYPE_UINT,
                    guint(b.hue_max), "saturation-min", G_TYPE_UINT, guint(b.sat_min),
                    "saturation-max", G_TYPE_UINT, guint(b.sat_max), "value-min", G_TYPE_UINT,
                    guint(b.val_min), "value-max", G_TYPE_UINT, guint(b.val_max), nullptr);
  return gst_message_new_element(GST_OBJECT(self), st);
}

static GstFlowReturn gst_color_blob_analyse(GstDiverAnalyser *analyser, GstBuffer *buf,
                                            const GstVideoFrame *frame) {
  GstColorBlob *self = GST_COLOR_BLOB(analyser);
  State *state = self->state;

  GST_OBJECT_LOCK(self);
  const Settings s = self->settings;
  self->settings.calibrate_pending = false;  // taken by this frame
  GST_OBJECT_UNLOCK(self);

  validate_settings(self, state, s);

  const divertrack::ColorSource src = ColorSourceFromFrame(frame);
  state->segmenter.UpdateWhiteBalance(src, s.white_balance, s.white_balance_strength);
  HsvBox learnt;
  bool fins_learnt = s.fins_learnt;
  const bool calibrated =
      s.calibrate_pending && run_calibration(self, state, s, src, &learnt, &fins_learnt);
  if (!s.water_model && state->water_active)
    forget_water(state);
  state->water_active = s.water_model;
  state->segmenter.SetWaterColours(state->water.water());
  state->segmenter.Classify(src, state->box, fins_learnt ? &state->fin_model : nullptr,
                            s.water_model ? state->veil.light() : divertrack::VeilingLight(),
                            s.min_transmission);
  divertrack::BlobParams params;
  params.open_size = int(s.open);
  params.close_size = int(s.close);
  params.min_area = state->min_area;
  params.max_area = state->max_area;
  params.min_fill = s.min_fill;
  params.max_blobs = int(MIN(s.max_blobs, guint(GST_DIVER_META_MAX_BLOBS)));
  params.max_extent = s.max_extent;
  state->extractor.Extract(state->segmenter.mask(), src, params, &state->blobs);
  if (s.water_model) {
    update_water(state);
    if (s.min_transmission < 1.0)
      state->veil.Update(state->segmenter, state->water);
  }

  add_blob_meta(buf, s, state);
  GST_LOG_OBJECT(self, "%zu blobs", state->blobs.size());

  // Notifications and messages with no lock held: handlers may call back into us.
  if (calibrated) {
    g_object_notify_by_pspec(G_OBJECT(self), properties[PROP_PRESET]);
    for (int p = PROP_HUE_MIN; p <= PROP_VALUE_MAX; ++p)
      g_object_notify_by_pspec(G_OBJECT(self), properties[p]);
    gst_element_post_message(GST_ELEMENT(self), calibrated_message(self, buf, learnt));
  }
  if (s.post_messages)
    gst_element_post_message(GST_ELEMENT(self), blob_message(self, buf, state));
  return GST_FLOW_OK;
}

static void gst_color_blob_finalize(GObject *object) {
  GstColorBlob *self = GST_COLOR_BLOB(object);
  delete self->state;
  self->state = nullptr;
  G_OBJECT_CLASS(parent_class)->finalize(object);
}

static void gst_color_blob_class_init(GstColorBlobClass *klass) {
  GObjectClass *gobject_class = G_OBJECT_CLASS(klass);
  GstElementClass *element_class = GST_ELEMENT_CLASS(klass);
  GstBaseTransformClass *trans_class = GST_BASE_TRANSFORM_CLASS(klass);
  GstDiverAnalyserClass *analyser_class = GST_DIVER_ANALYSER_CLASS(klass);

  gobject_class->set_property = gst_color_blob_set_property;
  gobject_class->get_property = gst_color_blob_get_property;
  gobject_class->finalize = gst_color_blob_finalize;

  const auto flags =
      GParamFlags(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_PLAYING);
  const HsvBox d = divertrack::PresetBox(kDefaultPreset);
  properties[PROP_PRESET] = g_param_spec_enum(
      "preset", "Preset",
      "Fin colour: loads its HSV box into the threshold properties (custom: as set)",
      GST_TYPE_COLOR_BLOB_PRESET, int(kDefaultPreset), flags);
  properties[PROP_HUE_MIN] = g_param_spec_uint(
      "hue-min", "Hue minimum",
      "Lowest hue in OpenCV units (degrees / 2); above hue-max the range wraps around 0 (reds)", 0,
      179, guint(d.hue_min), flags);
  properties[PROP_HUE_MAX] =
      g_param_spec_uint("hue-max", "Hue maximum", "Highest hue in OpenCV units (degrees / 2)", 0,
                        179, guint(d.hue_max), flags);
  properties[PROP_SATURATION_MIN] =
      g_param_spec_uint("saturation-min", "Saturation minimum",
                        "Lowest saturation (0-255), after white balance; must not exceed "
                        "saturation-max",
                        0, 255, guint(d.sat_min), flags);
  properties[PROP_SATURATION_MAX] =
      g_param_spec_uint("saturation-max", "Saturation maximum", "Highest saturation (0-255)", 0,
                        255, guint(d.sat_max), flags);
  properties[PROP_VALUE_MIN] = g_param_spec_uint(
      "value-min", "Value minimum",
      "Lowest value (brightness, 0-255), after white balance; must not exceed value-max", 0, 255,
      guint(d.val_min), flags);
  properties[PROP_VALUE_MAX] = g_param_spec_uint(
      "value-max", "Value maximum", "Highest value (0-255)", 0, 255, guint(d.val_max), flags);
  properties[PROP_WHITE_BALANCE] = g_param_spec_enum(
      "white-balance", "White balance",
      "Colour compensation before thresholding (water absorbs red first: every clip has a "
      "cast)",
      GST_TYPE_COLOR_BLOB_WHITE_BALANCE, int(kDefaultWhiteBalance), flags);
  properties[PROP_WHITE_BALANCE_STRENGTH] = g_param_spec_double(
      "white-balance-strength", "White balance strength",
      "How far gray-world corrects, as an exponent of its gains (0 = none, 1 = full). Open "
      "water is mostly veiling light, not a grey world: full correction turns yellow fins "
      "orange",
      0.0, 1.0, divertrack::kDefaultGrayWorldStrength, flags);
  properties[PROP_OPEN] = g_param_spec_uint(
      "open", "Opening size",
      "Side of the square opening element in mask pixels, removing specks (0 or 1 = off)", 0,
      kMaxMorphology, kDefaultOpen, flags);
  properties[PROP_CLOSE] = g_param_spec_uint(
      "close", "Closing size",
      "Side of the square closing element in mask pixels, filling pinholes (0 or 1 = off)", 0,
      kMaxMorphology, kDefaultClose, flags);
  properties[PROP_MIN_AREA] = g_param_spec_double("min-area", "Minimum area",
                                                  "Smallest blob as a fraction of the frame area",
                                                  0.0, 1.0, kDefaultMinArea, flags);
  properties[PROP_MAX_AREA] = g_param_spec_double(
      "max-area", "Maximum area",
      "Largest blob as a fraction of the frame area (must not be below min-area)", 0.0, 1.0,
      kDefaultMaxArea, flags);
  properties[PROP_MIN_FILL] = g_param_spec_double(
      "min-fill", "Minimum fill",
      "Smallest ratio of a blob's area to its bounding box (an ellipse fills 0.785)", 0.0, 1.0,
      kDefaultMinFill, flags);
  properties[PROP_MAX_BLOBS] = g_param_spec_uint("max-blobs", "Maximum blobs",
                                                 "Most blobs reported per frame, largest first", 0,
                                                 GST_DIVER_META_MAX_BLOBS, kDefaultMaxBlobs, flags);
  properties[PROP_CALIBRATION_PERCENTILE] = g_param_spec_double(
      "calibration-percentile", "Calibration percentile",
      "calibrate learns each range from this quantile to its complement (0.05: 5th to 95th "
      "percentile), then widens it a little",
      0.0, 0.49, kDefaultPercentile, flags);
  properties[PROP_EXPORT_MASK] = g_param_spec_boolean(
      "export-mask", "Export mask",
      "Attach the cleaned colour mask (half resolution, 0/255) to the meta for diveroverlay",
      kDefaultExportMask, flags);
  properties[PROP_POST_MESSAGES] = g_param_spec_boolean(
      "post-messages", "Post messages", "Post a 'colorblob' element message for each frame",
      kDefaultPostMessages, flags);
  properties[PROP_WATER_MODEL] = g_param_spec_boolean(
      "water-model", "Water model",
      "Learn this scene's water colours as the stream goes (the background, the blobs' "
      "surroundings weighed down, forgotten over ~30 frames, relearnt after a flush) and take "
      "pixels of those colours out of the mask: a blob of water colour is not a fin",
      kDefaultWaterModel, flags);
  properties[PROP_MAX_EXTENT] = g_param_spec_double(
      "max-extent", "Maximum extent",
      "Longest side of a blob's box as a fraction of the frame's width (0 = no limit). The "
      "default is what 0.6 m fins span 1 m away with a 50 degree field of view: nothing "
      "larger is a fin",
      0.0, 10.0, divertrack::MaxFinExtent(), flags);
  properties[PROP_MIN_TRANSMISSION] = g_param_spec_double(
      "min-transmission", "Minimum transmission",
      "How much water a fin's colour is recovered through. A fin at distance is seen as "
      "t * J + (1 - t) * B, B the water's veiling light (learnt by water-model, the colour of "
      "its largest share of the background) and t the water's transmission: a colour is a "
      "fin colour when J = (seen - (1 - t) B) / t is in the box for some t from 1 down to "
      "this. A black fin at 5 m looks like darkened water, an orange one drifts towards the "
      "water's hue. 1 tests colours as seen; needs water-model. A preset loads its own: 0.5 "
      "for black (dark fins stay dark through the veil), 0.75 for orange (pulled back from "
      "ochre; lower, sand passes for orange), 1 for yellow, red and blue (through the veil "
      "olive plants read yellow, pink coral red)",
      divertrack::kMinTransmissionLimit, 1.0, divertrack::PresetMinTransmission(kDefaultPreset),
      flags);
  g_object_class_install_properties(gobject_class, N_PROPERTIES, properties);

  /**
   * GstColorBlob::calibrate:
   * @colorblob: the element
   * @x: left of the region, frame pixels
   * @y: top of the region
   * @w: width of the region
   * @h: height of the region
   *
   * Learns the fins' colours from the region of the next frame against the rest of that
   * frame (hue x saturation x value histograms after white balance; the colours at least
   * three times likelier in the region than outside it) and selects the custom preset; the HSV box
   * around the region's pixels of those colours (robust percentiles) is the envelope; the learnt
   * values are then readable as the hue/saturation/value properties (notify is emitted) and a
   * `colorblob-calibrated` element message is posted.
   *
   * Returns: TRUE when the request was accepted (a region with some of it inside the frame)
   */
  signals[SIGNAL_CALIBRATE] = g_signal_new_class_handler(
      "calibrate", G_TYPE_FROM_CLASS(klass), GSignalFlags(G_SIGNAL_RUN_LAST | G_SIGNAL_ACTION),
      G_CALLBACK(gst_color_blob_calibrate), nullptr, nullptr, nullptr, G_TYPE_BOOLEAN, 4,
      G_TYPE_INT, G_TYPE_INT, G_TYPE_INT, G_TYPE_INT);

  gst_element_class_set_static_metadata(
      element_class, "Colour blob tracker", "Filter/Analyzer/Video",
      "Finds regions of the flipper colour (HSV thresholds after underwater white balance) "
      "and attaches them as GstDiverMeta blobs",
      "gst-divertrack developers");
  gst_element_class_add_static_pad_template(element_class, &sink_template);
  gst_element_class_add_static_pad_template(element_class, &src_template);

  trans_class->stop = GST_DEBUG_FUNCPTR(gst_color_blob_stop);
  analyser_class->set_info = GST_DEBUG_FUNCPTR(gst_color_blob_set_info);
  analyser_class->reset = GST_DEBUG_FUNCPTR(gst_color_blob_reset);
  analyser_class->analyse = GST_DEBUG_FUNCPTR(gst_color_blob_analyse);

  gst_type_mark_as_plugin_api(GST_TYPE_COLOR_BLOB_PRESET, GstPluginAPIFlags(0));
  gst_type_mark_as_plugin_api(GST_TYPE_COLOR_BLOB_WHITE_BALANCE, GstPluginAPIFlags(0));
  GST_DEBUG_CATEGORY_INIT(gst_color_blob_debug, "colorblob", 0, "Colour blob tracker");
  analyser_class->debug_category = gst_color_blob_debug;
}

static void gst_color_blob_init(GstColorBlob *self) {
  new (&self->settings) Settings();
  self->state = new State();
}
