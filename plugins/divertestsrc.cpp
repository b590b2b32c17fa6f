// divertestsrc: renders divertrack::DiveScene frames and attaches their ground truth as the
// truth section of GstDiverMeta. Timestamps, live mode, seeking and allocation follow
// videotestsrc (gst-plugins-base 1.22).
//
// Property precedence: setting `scenario` loads that scenario's bundle into the scene
// properties (diver, lateral, turning, glide, exit, distance, distance-swing, backdrop, depth,
// turbidity and the distractor switches); properties set after it override single values.
// seed, kick-frequency and kick-jitter are never touched by `scenario`; fin-color only by the
// scenarios whose condition it is (caustic-pool, near-hue).
//
// With `vehicle`, the camera rides a simulated vehicle (src/scene/vehicle_model.h) that applies
// the `diver-control` events divercontrolsink sends upstream (src/scene/command_link.h: in a
// file-based run each frame waits for the command of `vehicle-latency` frames before, so the
// loop is the same for the same seed; live, the newest command is taken).
#include "divertestsrc.h"

#include <gst/video/video.h>

#include <new>

#include <chrono>
#include <cmath>

#include <string>

#include "control/command_datagram.h"
#include "control/udp_receiver.h"
#include "diverframe.h"
#include "gstdivercontrol.h"
#include "gstdivermeta.h"
#include "scene/command_link.h"
#include "scene/dive_scene.h"
#include "scene/vehicle_model.h"

GST_DEBUG_CATEGORY_STATIC(gst_diver_test_src_debug);
#define GST_CAT_DEFAULT gst_diver_test_src_debug

namespace {

constexpr int kDefaultWidth = 720, kDefaultHeight = 480;
constexpr int kDefaultFpsN = 30000, kDefaultFpsD = 1001;
constexpr divertrack::Scenario kDefaultScenario = divertrack::Scenario::kOpenWater;

// What the properties set. Read and written under the object lock; copied once per frame.
struct Settings {
  divertrack::Scenario scenario = kDefaultScenario;
  divertrack::SceneConfig scene = divertrack::ScenarioConfig(kDefaultScenario);
  gboolean vehicle = FALSE;
  divertrack::VehicleParams vehicle_params;
  double vehicle_yaw_deg = 0.0;  // the vehicle's heading at the start, from the diver's line
  guint command_timeout_ms = 1000;
  // Commands from another process (UDP, JSON or MAVLink MANUAL_CONTROL); port 0: none. Read
  // in start() only.
  gint command_port = 0;
  std::string command_address = "127.0.0.1";
};

constexpr double kDegree = M_PI / 180.0;

// What the caps and the stream create. Rebuilt on caps, reset in start/stop and on seek.
struct State {
  GstVideoInfo info;
  bool have_info = false;
  divertrack::DiveScene scene;
  divertrack::ImageOut out;
  gint64 n_frames = 0;      // frames since the last caps or seek
  gint64 accum_frames = 0;  // frames before the last caps change
  GstClockTime running_time = 0;
  GstClockTime accum_rtime = 0;
  bool warned_nyquist = false;
  // The simulated vehicle, (re)started on the first frame after start or a seek.
  divertrack::VehicleModel vehicle;
  bool vehicle_started = false;
  bool warned_starved = false;
  divertrack::UdpReceiver commands;  // open while command-port is set
  bool warned_datagram = false;
  // The loop's k: frames from the frame a command was computed on to the frame it first moves
  // the vehicle (the latest measured; -1 before any). Under the object lock.
  gint command_delay = -1;
  gint64 last_command_frame = -1;  // the frame the newest applied command was computed on
};

}  // namespace

struct _GstDiverTestSrc {
  GstPushSrc parent;
  Settings settings;
  State *state;
  // Written by the thread an upstream event comes on, read by the streaming thread: outlives
  // the State that stop() replaces.
  divertrack::CommandLink *link;
};

enum {
  PROP_0,
  PROP_SEED,
  PROP_SCENARIO,
  PROP_KICK_FREQUENCY,
  PROP_KICK_JITTER,
  PROP_FIN_COLOR,
  PROP_DIVER,
  PROP_LATERAL,
  PROP_TURNING,
  PROP_GLIDE,
  PROP_EXIT,
  PROP_ROUTE,
  PROP_BUDDY,
  PROP_DISTANCE,
  PROP_DISTANCE_SWING,
  PROP_BACKDROP,
  PROP_DEPTH,
  PROP_TURBIDITY,
  PROP_CORAL,
  PROP_PLANT,
  PROP_PLANT_FREQUENCY,
  PROP_PLANT_COLOR,
  PROP_KELP,
  PROP_FISH,
  PROP_FISH_COLOR,
  PROP_SURGE,
  PROP_SURGE_FREQUENCY,
  PROP_FLICKER,
  PROP_SNOW,
  PROP_CAUSTICS,
  PROP_CAUSTIC_STYLE,
  PROP_SHIMMER,
  PROP_NOISE,
  PROP_BLOCKING,
  PROP_IS_LIVE,
  PROP_VEHICLE,
  PROP_VEHICLE_LATENCY,
  PROP_VEHICLE_YAW,
  PROP_VEHICLE_MAX_YAW_RATE,
  PROP_VEHICLE_YAW_TIME_CONSTANT,
  PROP_VEHICLE_MAX_YAW_ACCELERATION,
  PROP_VEHICLE_MAX_SPEED,
  PROP_VEHICLE_ACCELERATION,
  PROP_VEHICLE_MAX_HEAVE_SPEED,
  PROP_VEHICLE_HEAVE_ACCELERATION,
  PROP_COMMAND_TIMEOUT,
  PROP_COMMAND_PORT,
  PROP_COMMAND_ADDRESS,
  PROP_COMMAND_DELAY,
};

#define gst_diver_test_src_parent_class parent_class
G_DEFINE_TYPE(GstDiverTestSrc, gst_diver_test_src, GST_TYPE_PUSH_SRC);
GST_ELEMENT_REGISTER_DEFINE(divertestsrc, "divertestsrc", GST_RANK_NONE, GST_TYPE_DIVER_TEST_SRC);

#define DIVERTESTSRC_FORMATS "{ I420, NV12, YV12, RGB, BGR, RGBx, BGRx, xRGB, xBGR, GRAY8 }"

static GstStaticPadTemplate src_template = GST_STATIC_PAD_TEMPLATE(
    "src", GST_PAD_SRC, GST_PAD_ALWAYS,
    GST_STATIC_CAPS("video/x-raw, format = (string) " DIVERTESTSRC_FORMATS
                    ", width = (int) [ 16, 32767 ], height = (int) [ 16, 32767 ], "
                    "framerate = (fraction) [ 1/1000, 1000/1 ]"));

// Registers an enum type on first use, thread-safely.
static GType RegisterEnumOnce(GType *type, const char *name, const GEnumValue *values) {
  if (g_once_init_enter(type))
    g_once_init_leave(type, g_enum_register_static(name, values));
  return *type;
}

GType gst_diver_test_src_scenario_get_type(void) {
  static const GEnumValue values[] = {
      {int(divertrack::Scenario::kOpenWater), "Open water, diver swimming away", "open-water"},
      {int(divertrack::Scenario::kPool), "Clear pool over tiles, strong caustics", "pool"},
      {int(divertrack::Scenario::kReef), "Reef: fin-coloured sponges, swaying plant, turning",
       "reef"},
      {int(divertrack::Scenario::kSurge), "Camera surge, flicker, plant", "surge"},
      {int(divertrack::Scenario::kGlide), "Kicking pauses for seconds", "glide"},
      {int(divertrack::Scenario::kLateral), "Diver crossing side-on", "lateral"},
      {int(divertrack::Scenario::kExit), "Diver leaves the view and comes back", "exit"},
      {int(divertrack::Scenario::kEmpty), "No diver, every distractor", "empty"},
      {int(divertrack::Scenario::kCausticPool),
       "Shallow sunny pool: sharp caustic network, glinting surface, navy fins (water's hue)",
       "caustic-pool"},
      {int(divertrack::Scenario::kNearHue),
       "Navy fins in blue open water: the fins' hue within a few degrees of the water's",
       "near-hue"},
      {int(divertrack::Scenario::kReefEmpty),
       "No diver: fin-coloured kelp bed swaying in the surge, yellow fish, fin-coloured coral, "
       "sharp caustics",
       "reef-empty"},
      {0, nullptr, nullptr}};
  static GType type = 0;
  return RegisterEnumOnce(&type, "GstDiverTestSrcScenario", values);
}

GType gst_diver_test_src_fin_color_get_type(void) {
  static const GEnumValue values[] = {
      {int(divertrack::FinColor::kYellow), "Yellow (#F2D21E)", "yellow"},
      {int(divertrack::FinColor::kOrange), "Orange (#F0641E)", "orange"},
      {int(divertrack::FinColor::kBlue), "Blue (#1E50C8)", "blue"},
      {int(divertrack::FinColor::kBlack), "Black (#1C1C1E)", "black"},
      {int(divertrack::FinColor::kWhite), "White (#EBEBE6)", "white"},
      {int(divertrack::FinColor::kNavy), "Navy (#145C6E): takes the hue of blue water", "navy"},
      {int(divertrack::FinColor::kTeal), "Teal (#148C82): takes the hue of greener water", "teal"},
      {0, nullptr, nullptr}};
  static GType type = 0;
  return RegisterEnumOnce(&type, "GstDiverTestSrcFinColor", values);
}

GType gst_diver_test_src_backdrop_get_type(void) {
  static const GEnumValue values[] = {
      {int(divertrack::Backdrop::kOpenWater), "Blue water over a sandy floor", "open-water"},
      {int(divertrack::Backdrop::kPool), "Tiled pool with lane lines", "pool"},
      {int(divertrack::Backdrop::kReef), "Reef rubble, rocks and corals", "reef"},
      {0, nullptr, nullptr}};
  static GType type = 0;
  return RegisterEnumOnce(&type, "GstDiverTestSrcBackdrop", values);
}

GType gst_diver_test_src_caustic_style_get_type(void) {
  static const GEnumValue values[] = {
      {int(divertrack::CausticStyle::kSoft), "Broad soft ripples that only brighten", "soft"},
      {int(divertrack::CausticStyle::kSharp),
       "The sun focused by the surface waves: thin bright lines in 0.3-1 m cells on the floor, "
       "dark between them",
       "sharp"},
      {0, nullptr, nullptr}};
  static GType type = 0;
  return RegisterEnumOnce(&type, "GstDiverTestSrcCausticStyle", values);
}

GType gst_diver_test_src_plant_color_get_type(void) {
  static const GEnumValue values[] = {
      {int(divertrack::PlantColor::kOlive), "Olive, brown or green by seed", "olive"},
      {int(divertrack::PlantColor::kFin), "The fin colour", "fin"},
      {0, nullptr, nullptr}};
  static GType type = 0;
  return RegisterEnumOnce(&type, "GstDiverTestSrcPlantColor", values);
}

GType gst_diver_test_src_fish_color_get_type(void) {
  static const GEnumValue values[] = {
      {int(divertrack::FishColor::kMixed), "Silver, grey, blue-grey, dark or yellowish by seed",
       "mixed"},
      {int(divertrack::FishColor::kYellow), "All yellow, the paint of yellow fins", "yellow"},
      {0, nullptr, nullptr}};
  static GType type = 0;
  return RegisterEnumOnce(&type, "GstDiverTestSrcFishColor", values);
}

static void gst_diver_test_src_set_property(GObject *object, guint prop_id, const GValue *value,
                                            GParamSpec *pspec) {
  GstDiverTestSrc *self = GST_DIVER_TEST_SRC(object);
  if (prop_id == PROP_IS_LIVE) {
    // Takes the object lock itself.
    gst_base_src_set_live(GST_BASE_SRC(self), g_value_get_boolean(value));
    return;
  }
  divertrack::SceneConfig &c = self->settings.scene;
  GST_OBJECT_LOCK(self);
  switch (prop_id) {
    case PROP_SEED:
      c.seed = g_value_get_uint(value);
      break;
    case PROP_SCENARIO:
      self->settings.scenario = divertrack::Scenario(g_value_get_enum(value));
      divertrack::ApplyScenario(self->settings.scenario, &c);
      break;
    case PROP_KICK_FREQUENCY:
      c.kick_frequency = g_value_get_double(value);
      break;
    case PROP_KICK_JITTER:
      c.kick_jitter = g_value_get_double(value);
      break;
    case PROP_FIN_COLOR:
      c.fin_color = divertrack::FinColor(g_value_get_enum(value));
      break;
    case PROP_DIVER:
      c.diver = g_value_get_boolean(value);
      break;
    case PROP_LATERAL:
      c.lateral = g_value_get_boolean(value);
      break;
    case PROP_TURNING:
      c.turning = g_value_get_boolean(value);
      break;
    case PROP_GLIDE:
      c.glide = g_value_get_boolean(value);
      break;
    case PROP_EXIT:
      c.exit = g_value_get_boolean(value);
      break;
    case PROP_ROUTE:
      c.route = g_value_get_boolean(value);
      break;
    case PROP_BUDDY:
      c.buddy = g_value_get_boolean(value);
      break;
    case PROP_DISTANCE:
      c.distance = g_value_get_double(value);
      break;
    case PROP_DISTANCE_SWING:
      c.distance_swing = g_value_get_double(value);
      break;
    case PROP_BACKDROP:
      c.backdrop = divertrack::Backdrop(g_value_get_enum(value));
      break;
    case PROP_DEPTH:
      c.depth = g_value_get_double(value);
      break;
    case PROP_TURBIDITY:
      c.turbidity = g_value_get_double(value);
      break;
    case PROP_CORAL:
      c.coral = g_value_get_boolean(value);
      break;
    case PROP_PLANT:
      c.plant = g_value_get_boolean(value);
      break;
    case PROP_PLANT_FREQUENCY:
      c.plant_frequency = g_value_get_double(value);
      break;
    case PROP_PLANT_COLOR:
      c.plant_color = divertrack::PlantColor(g_value_get_enum(value));
      break;
    case PROP_KELP:
      c.kelp = g_value_get_boolean(value);
      break;
    case PROP_FISH:
      c.fish = g_value_get_boolean(value);
      break;
    case PROP_FISH_COLOR:
      c.fish_color = divertrack::FishColor(g_value_get_enum(value));
      break;
    case PROP_SURGE:
      c.surge = g_value_get_boolean(value);
      break;
    case PROP_SURGE_FREQUENCY:
      c.surge_frequency = g_value_get_double(value);
      break;
    case PROP_FLICKER:
      c.flicker = g_value_get_boolean(value);
      break;
    case PROP_SNOW:
      c.snow = g_value_get_boolean(value);
      break;
    case PROP_CAUSTICS:
      c.caustics = g_value_get_boolean(value);
      break;
    case PROP_CAUSTIC_STYLE:
      c.caustic_style = divertrack::CausticStyle(g_value_get_enum(value));
      break;
    case PROP_SHIMMER:
      c.shimmer = g_value_get_boolean(value);
      break;
    case PROP_NOISE:
      c.noise = g_value_get_boolean(value);
      break;
    case PROP_BLOCKING:
      c.blocking = g_value_get_boolean(value);
      break;
    case PROP_VEHICLE:
      self->settings.vehicle = g_value_get_boolean(value);
      break;
    case PROP_VEHICLE_LATENCY:
      self->settings.vehicle_params.latency_frames = int(g_value_get_uint(value));
      break;
    case PROP_VEHICLE_YAW:
      self->settings.vehicle_yaw_deg = g_value_get_double(value);
      break;
    case PROP_VEHICLE_MAX_YAW_RATE:
      self->settings.vehicle_params.max_yaw_rate = g_value_get_double(value) * kDegree;
      break;
    case PROP_VEHICLE_YAW_TIME_CONSTANT:
      self->settings.vehicle_params.yaw_time_constant = g_value_get_double(value);
      break;
    case PROP_VEHICLE_MAX_YAW_ACCELERATION:
      self->settings.vehicle_params.max_yaw_acceleration = g_value_get_double(value) * kDegree;
      break;
    case PROP_VEHICLE_MAX_SPEED:
      self->settings.vehicle_params.max_surge_speed = g_value_get_double(value);
      break;
    case PROP_VEHICLE_ACCELERATION:
      self->settings.vehicle_params.surge_acceleration = g_value_get_double(value);
      break;
    case PROP_VEHICLE_MAX_HEAVE_SPEED:
      self->settings.vehicle_params.max_heave_speed = g_value_get_double(value);
      break;
    case PROP_VEHICLE_HEAVE_ACCELERATION:
      self->settings.vehicle_params.heave_acceleration = g_value_get_double(value);
      break;
    case PROP_COMMAND_TIMEOUT:
      self->settings.command_timeout_ms = g_value_get_uint(value);
      break;
    case PROP_COMMAND_PORT:
      self->settings.command_port = g_value_get_int(value);
      break;
    case PROP_COMMAND_ADDRESS: {
      const gchar *a = g_value_get_string(value);
      self->settings.command_address = a ? a : "127.0.0.1";
      break;
    }
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK(self);
}

static void gst_diver_test_src_get_property(GObject *object, guint prop_id, GValue *value,
                                            GParamSpec *pspec) {
  GstDiverTestSrc *self = GST_DIVER_TEST_SRC(object);
  if (prop_id == PROP_IS_LIVE) {
    g_value_set_boolean(value, gst_base_src_is_live(GST_BASE_SRC(self)));
    return;
  }
  const divertrack::SceneConfig &c = self->settings.scene;
  GST_OBJECT_LOCK(self);
  switch (prop_id) {
    case PROP_SEED:
      g_value_set_uint(value, c.seed);
      break;
    case PROP_SCENARIO:
      g_value_set_enum(value, int(self->settings.scenario));
      break;
    case PROP_KICK_FREQUENCY:
      g_value_set_double(value, c.kick_frequency);
      break;
    case PROP_KICK_JITTER:
      g_value_set_double(value, c.kick_jitter);
      break;
    case PROP_FIN_COLOR:
      g_value_set_enum(value, int(c.fin_color));
      break;
    case PROP_DIVER:
      g_value_set_boolean(value, c.diver);
      break;
    case PROP_LATERAL:
      g_value_set_boolean(value, c.lateral);
      break;
    case PROP_TURNING:
      g_value_set_boolean(value, c.turning);
      break;
    case PROP_GLIDE:
      g_value_set_boolean(value, c.glide);
      break;
    case PROP_EXIT:
      g_value_set_boolean(value, c.exit);
      break;
    case PROP_ROUTE:
      g_value_set_boolean(value, c.route);
      break;
    case PROP_BUDDY:
      g_value_set_boolean(value, c.buddy);
      break;
    case PROP_DISTANCE:
      g_value_set_double(value, c.distance);
      break;
    case PROP_DISTANCE_SWING:
      g_value_set_double(value, c.distance_swing);
      break;
    case PROP_BACKDROP:
      g_value_set_enum(value, int(c.backdrop));
      break;
    case PROP_DEPTH:
      g_value_set_double(value, c.depth);
      break;
    case PROP_TURBIDITY:
      g_value_set_double(value, c.turbidity);
      break;
    case PROP_CORAL:
      g_value_set_boolean(value, c.coral);
      break;
    case PROP_PLANT:
      g_value_set_boolean(value, c.plant);
      break;
    case PROP_PLANT_FREQUENCY:
      g_value_set_double(value, c.plant_frequency);
      break;
    case PROP_PLANT_COLOR:
      g_value_set_enum(value, int(c.plant_color));
      break;
    case PROP_KELP:
      g_value_set_boolean(value, c.kelp);
      break;
    case PROP_FISH:
      g_value_set_boolean(value, c.fish);
      break;
    case PROP_FISH_COLOR:
      g_value_set_enum(value, int(c.fish_color));
      break;
    case PROP_SURGE:
      g_value_set_boolean(value, c.surge);
      break;
    case PROP_SURGE_FREQUENCY:
      g_value_set_double(value, c.surge_frequency);
      break;
    case PROP_FLICKER:
      g_value_set_boolean(value, c.flicker);
      break;
    case PROP_SNOW:
      g_value_set_boolean(value, c.snow);
      break;
    case PROP_CAUSTICS:
      g_value_set_boolean(value, c.caustics);
      break;
    case PROP_CAUSTIC_STYLE:
      g_value_set_enum(value, int(c.caustic_style));
      break;
    case PROP_SHIMMER:
      g_value_set_boolean(value, c.shimmer);
      break;
    case PROP_NOISE:
      g_value_set_boolean(value, c.noise);
      break;
    case PROP_BLOCKING:
      g_value_set_boolean(value, c.blocking);
      break;
    case PROP_VEHICLE:
      g_value_set_boolean(value, self->settings.vehicle);
      break;
    case PROP_VEHICLE_LATENCY:
      g_value_set_uint(value, guint(self->settings.vehicle_params.latency_frames));
      break;
    case PROP_VEHICLE_YAW:
      g_value_set_double(value, self->settings.vehicle_yaw_deg);
      break;
    case PROP_VEHICLE_MAX_YAW_RATE:
      g_value_set_double(value, self->settings.vehicle_params.max_yaw_rate / kDegree);
      break;
    case PROP_VEHICLE_YAW_TIME_CONSTANT:
      g_value_set_double(value, self->settings.vehicle_params.yaw_time_constant);
      break;
    case PROP_VEHICLE_MAX_YAW_ACCELERATION:
      g_value_set_double(value, self->settings.vehicle_params.max_yaw_acceleration / kDegree);
      break;
    case PROP_VEHICLE_MAX_SPEED:
      g_value_set_double(value, self->settings.vehicle_params.max_surge_speed);
      break;
    case PROP_VEHICLE_ACCELERATION:
      g_value_set_double(value, self->settings.vehicle_params.surge_acceleration);
      break;
    case PROP_VEHICLE_MAX_HEAVE_SPEED:
      g_value_set_double(value, self->settings.vehicle_params.max_heave_speed);
      break;
    case PROP_VEHICLE_HEAVE_ACCELERATION:
      g_value_set_double(value, self->settings.vehicle_params.heave_acceleration);
      break;
    case PROP_COMMAND_TIMEOUT:
      g_value_set_uint(value, self->settings.command_timeout_ms);
      break;
    case PROP_COMMAND_PORT:
      g_value_set_int(value, self->settings.command_port);
      break;
    case PROP_COMMAND_ADDRESS:
      g_value_set_string(value, self->settings.command_address.c_str());
      break;
    case PROP_COMMAND_DELAY:
      g_value_set_int(value, self->state->command_delay);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK(self);
}

static GstCaps *gst_diver_test_src_fixate(GstBaseSrc *bsrc, GstCaps *caps) {
  caps = gst_caps_make_writable(caps);
  caps = gst_caps_truncate(caps);
  GstStructure *s = gst_caps_get_structure(caps, 0);
  gst_structure_fixate_field_nearest_int(s, "width", kDefaultWidth);
  gst_structure_fixate_field_nearest_int(s, "height", kDefaultHeight);
  gst_structure_fixate_field_nearest_fraction(s, "framerate", kDefaultFpsN, kDefaultFpsD);
  gst_structure_fixate_field_string(s, "format", "I420");
  if (gst_structure_has_field(s, "pixel-aspect-ratio"))
    gst_structure_fixate_field_nearest_fraction(s, "pixel-aspect-ratio", 1, 1);
  if (gst_structure_has_field(s, "interlace-mode"))
    gst_structure_fixate_field_string(s, "interlace-mode", "progressive");
  return GST_BASE_SRC_CLASS(parent_class)->fixate(bsrc, caps);
}

static bool output_format(GstVideoFormat f, divertrack::PixelFormat *out) {
  using divertrack::PixelFormat;
  switch (f) {
    case GST_VIDEO_FORMAT_I420:
      *out = PixelFormat::kI420;
      return true;
    case GST_VIDEO_FORMAT_YV12:
      *out = PixelFormat::kYV12;
      return true;
    case GST_VIDEO_FORMAT_NV12:
      *out = PixelFormat::kNV12;
      return true;
    case GST_VIDEO_FORMAT_RGB:
      *out = PixelFormat::kRGB;
      return true;
    case GST_VIDEO_FORMAT_BGR:
      *out = PixelFormat::kBGR;
      return true;
    case GST_VIDEO_FORMAT_RGBx:
      *out = PixelFormat::kRGBx;
      return true;
    case GST_VIDEO_FORMAT_BGRx:
      *out = PixelFormat::kBGRx;
      return true;
    case GST_VIDEO_FORMAT_xRGB:
      *out = PixelFormat::kxRGB;
      return true;
    case GST_VIDEO_FORMAT_xBGR:
      *out = PixelFormat::kxBGR;
      return true;
    case GST_VIDEO_FORMAT_GRAY8:
      *out = PixelFormat::kGray8;
      return true;
    default:
      return false;
  }
}

static gboolean gst_diver_test_src_set_caps(GstBaseSrc *bsrc, GstCaps *caps) {
  GstDiverTestSrc *self = GST_DIVER_TEST_SRC(bsrc);
  GstVideoInfo info;
  if (!gst_video_info_from_caps(&info, caps)) {
    GST_DEBUG_OBJECT(self, "cannot parse caps %" GST_PTR_FORMAT, caps);
    return FALSE;
  }
  divertrack::PixelFormat format;
  if (!output_format(GST_VIDEO_INFO_FORMAT(&info), &format))
    return FALSE;
  State *state = self->state;
  GST_OBJECT_LOCK(self);
  state->info = info;
  state->have_info = true;
  state->out.format = format;
  state->out.width = GST_VIDEO_INFO_WIDTH(&info);
  state->out.height = GST_VIDEO_INFO_HEIGHT(&info);
  state->out.matrix = info.colorimetry.matrix == GST_VIDEO_COLOR_MATRIX_BT709
                          ? divertrack::YuvMatrix::kBt709
                          : divertrack::YuvMatrix::kBt601;
  // As videotestsrc: a new format starts a new run of frames, time keeps going.
  state->accum_rtime += state->running_time;
  state->accum_frames += state->n_frames;
  state->running_time = 0;
  state->n_frames = 0;
  state->warned_nyquist = false;
  GST_OBJECT_UNLOCK(self);
  GST_DEBUG_OBJECT(self, "%dx%d %s at %d/%d", info.width, info.height,
                   gst_video_format_to_string(GST_VIDEO_INFO_FORMAT(&info)), info.fps_n,
                   info.fps_d);
  return TRUE;
}

static gboolean gst_diver_test_src_decide_allocation(GstBaseSrc *bsrc, GstQuery *query) {
  GstDiverTestSrc *self = GST_DIVER_TEST_SRC(bsrc);
  GstBufferPool *pool = nullptr;
  guint size, min, max;
  gboolean update;
  const guint frame_size = guint(GST_VIDEO_INFO_SIZE(&self->state->info));
  if (gst_query_get_n_allocation_pools(query) > 0) {
    gst_query_parse_nth_allocation_pool(query, 0, &pool, &size, &min, &max);
    size = MAX(size, frame_size);
    update = TRUE;
  } else {
    size = frame_size;
    min = max = 0;
    update = FALSE;
  }
  if (pool == nullptr)
    pool = gst_video_buffer_pool_new();
  GstStructure *config = gst_buffer_pool_get_config(pool);
  GstCaps *caps = nullptr;
  gst_query_parse_allocation(query, &caps, nullptr);
  if (caps)
    gst_buffer_pool_config_set_params(config, caps, size, min, max);
  if (gst_query_find_allocation_meta(query, GST_VIDEO_META_API_TYPE, nullptr)) {
    gst_buffer_pool_config_add_option(config, GST_BUFFER_POOL_OPTION_VIDEO_META);
    if (gst_buffer_pool_has_option(pool, GST_BUFFER_POOL_OPTION_VIDEO_ALIGNMENT))
      gst_buffer_pool_config_add_option(config, GST_BUFFER_POOL_OPTION_VIDEO_ALIGNMENT);
  }
  gst_buffer_pool_set_config(pool, config);
  if (update)
    gst_query_set_nth_allocation_pool(query, 0, pool, size, min, max);
  else
    gst_query_add_allocation_pool(query, pool, size, min, max);
  gst_object_unref(pool);
  return GST_BASE_SRC_CLASS(parent_class)->decide_allocation(bsrc, query);
}

static gboolean gst_diver_test_src_query(GstBaseSrc *bsrc, GstQuery *query) {
  GstDiverTestSrc *self = GST_DIVER_TEST_SRC(bsrc);
  // self->state is replaced in stop(): dereference it only under the object lock, since
  // queries come from any thread.
  switch (GST_QUERY_TYPE(query)) {
    case GST_QUERY_CONVERT: {
      GstFormat src_fmt, dest_fmt;
      gint64 src_val, dest_val;
      gst_query_parse_convert(query, &src_fmt, &src_val, &dest_fmt, &dest_val);
      GST_OBJECT_LOCK(self);
      const gboolean res =
          gst_video_info_convert(&self->state->info, src_fmt, src_val, dest_fmt, &dest_val);
      GST_OBJECT_UNLOCK(self);
      gst_query_set_convert(query, src_fmt, src_val, dest_fmt, dest_val);
      return res;
    }
    case GST_QUERY_LATENCY: {
      GST_OBJECT_LOCK(self);
      const gint fps_n = self->state->info.fps_n, fps_d = self->state->info.fps_d;
      GST_OBJECT_UNLOCK(self);
      if (fps_n <= 0)
        return FALSE;
      // One frame: a live source has rendered the frame only by its end time.
      const GstClockTime latency = gst_util_uint64_scale(GST_SECOND, fps_d, fps_n);
      gst_query_set_latency(query, gst_base_src_is_live(bsrc), latency, GST_CLOCK_TIME_NONE);
      return TRUE;
    }
    case GST_QUERY_DURATION: {
      GstFormat format;
      gst_query_parse_duration(query, &format, nullptr);
      if (bsrc->num_buffers != -1 && format == GST_FORMAT_TIME) {
        GST_OBJECT_LOCK(self);
        const gint fps_n = self->state->info.fps_n, fps_d = self->state->info.fps_d;
        GST_OBJECT_UNLOCK(self);
        if (fps_n > 0) {
          gst_query_set_duration(
              query, GST_FORMAT_TIME,
              gst_util_uint64_scale_int_round(bsrc->num_buffers * GST_SECOND, fps_d, fps_n));
          return TRUE;
        }
      }
      break;
    }
    default:
      break;
  }
  return GST_BASE_SRC_CLASS(parent_class)->query(bsrc, query);
}

static void gst_diver_test_src_get_times(GstBaseSrc *bsrc, GstBuffer *buffer, GstClockTime *start,
                                         GstClockTime *end) {
  // Live: the base class waits for each buffer's running time on the clock.
  if (gst_base_src_is_live(bsrc)) {
    const GstClockTime ts = GST_BUFFER_PTS(buffer);
    if (GST_CLOCK_TIME_IS_VALID(ts)) {
      const GstClockTime dur = GST_BUFFER_DURATION(buffer);
      if (GST_CLOCK_TIME_IS_VALID(dur))
        *end = ts + dur;
      *start = ts;
    }
  } else {
    *start = GST_CLOCK_TIME_NONE;
    *end = GST_CLOCK_TIME_NONE;
  }
}

static gboolean gst_diver_test_src_is_seekable(GstBaseSrc *bsrc) {
  return TRUE;  // any frame can be rendered on its own
}

static gboolean gst_diver_test_src_do_seek(GstBaseSrc *bsrc, GstSegment *segment) {
  GstDiverTestSrc *self = GST_DIVER_TEST_SRC(bsrc);
  segment->time = segment->start;
  GST_OBJECT_LOCK(self);
  State *state = self->state;
  const gint fps_n = state->info.fps_n, fps_d = state->info.fps_d;
  if (fps_n > 0) {
    state->n_frames =
        gint64(gst_util_uint64_scale(segment->position, fps_n, guint64(fps_d) * GST_SECOND));
    state->running_time =
        gst_util_uint64_scale(guint64(state->n_frames), guint64(fps_d) * GST_SECOND, fps_n);
  } else {
    state->n_frames = 0;
    state->running_time = 0;
  }
  state->accum_frames = 0;
  state->accum_rtime = 0;
  state->vehicle_started = false;  // a new run of the loop from the start pose
  state->last_command_frame = -1;
  const gint64 first_frame = state->n_frames;
  GST_OBJECT_UNLOCK(self);
  self->link->Reset(first_frame);
  return TRUE;
}

// Every datagram waiting on command-port, decoded and handed to the link; one that is neither
// a JSON command nor a MAVLink MANUAL_CONTROL is a warning (once) and is dropped.
static void receive_commands(GstDiverTestSrc *self) {
  State *state = self->state;
  uint8_t datagram[2048];
  for (;;) {
    const long n = state->commands.Receive(datagram, sizeof datagram);
    if (n <= 0)
      break;
    divertrack::RecordCommand c;
    if (!divertrack::DecodeCommandDatagram(datagram, size_t(n), &c)) {
      GST_DEBUG_OBJECT(self, "dropped a %ld-byte datagram that is no command", n);
      if (!state->warned_datagram) {
        state->warned_datagram = true;
        GST_ELEMENT_WARNING(self, STREAM, DECODE, ("A datagram on command-port is no command"),
                            ("%ld bytes that are neither a JSON command ({\"yaw\", \"pitch\", "
                             "\"surge\"[, \"valid\"]}) nor a MAVLink MANUAL_CONTROL; dropped "
                             "(and any more like it)",
                             n));
      }
      continue;
    }
    divertrack::VehicleCommand v;
    v.yaw = c.yaw;
    v.heave = c.pitch;
    v.surge = c.surge;
    v.valid = c.valid;
    self->link->Deliver(v, -1);
  }
}

// One frame of the vehicle: the command the loop sent for it (waiting for it in a file-based
// run), applied for one frame time; the scene is then seen from where the vehicle is.
static GstFlowReturn move_vehicle(GstDiverTestSrc *self, gint64 frame_index,
                                  const divertrack::VehicleParams &params, double start_yaw,
                                  std::chrono::milliseconds timeout, double frame_seconds,
                                  double start_depth) {
  State *state = self->state;
  const bool live = gst_base_src_is_live(GST_BASE_SRC(self));
  if (!state->vehicle_started) {
    // In lockstep the link holds the commands back by the latency; live, the model does.
    divertrack::VehicleParams p = params;
    if (!live)
      p.latency_frames = 0;
    state->vehicle.Configure(p);
    divertrack::VehicleState start;
    start.heading = start_yaw;
    start.depth = start_depth;  // the scene's depth: the vehicle can rise to the surface
    state->vehicle.Reset(start);
    state->vehicle_started = true;
  }
  // Commands from another process, as they came (they carry no frame of ours).
  const bool remote = state->commands.is_open();
  if (remote)
    receive_commands(self);
  divertrack::VehicleCommand command;
  int64_t computed_on = -1;
  switch (self->link->Await(frame_index, params.latency_frames, !live && !remote, timeout, &command,
                            &computed_on)) {
    case divertrack::CommandLink::Wait::kFlushing:
      return GST_FLOW_FLUSHING;
    case divertrack::CommandLink::Wait::kTimedOut:
      if (!state->warned_starved) {
        state->warned_starved = true;
        GST_ELEMENT_WARNING(self, STREAM, FAILED, ("No vehicle commands"),
                            ("vehicle=true, but no diver-control event came within %d ms (is "
                             "there a divercontrolsink with upstream-events downstream?): the "
                             "vehicle goes on with the last command, without waiting",
                             int(timeout.count())));
      }
      break;
    case divertrack::CommandLink::Wait::kReady:
      break;
  }
  if (computed_on > state->last_command_frame) {
    // A command applied for the first time. In lockstep the link held it back by the latency;
    // live, the model holds it for latency_frames more Steps.
    state->last_command_frame = computed_on;
    const gint delay = gint(frame_index - computed_on) + (live ? params.latency_frames : 0);
    GST_OBJECT_LOCK(self);
    const bool changed = delay != state->command_delay;
    state->command_delay = delay;
    GST_OBJECT_UNLOCK(self);
    if (changed)
      GST_DEBUG_OBJECT(self, "command delay now %d frames (k)", delay);
  }
  state->vehicle.Command(command);
  state->vehicle.Step(frame_seconds);
  const divertrack::VehicleState &v = state->vehicle.state();
  // The vehicle's world (x east, y north, depth down) is the scene's (x right, z ahead, y
  // down) of the first frame's camera, which the vehicle carries.
  state->scene.SetCameraPose(divertrack::Vec3{v.x, v.depth - start_depth, v.y}, v.heading);
  GST_LOG_OBJECT(self,
                 "frame %" G_GINT64_FORMAT
                 " command yaw %.3f heave %.3f surge %.3f%s: x %.2f "
                 "y %.2f depth %.2f heading %.1f deg",
                 frame_index, command.yaw, command.heave, command.surge,
                 command.valid ? "" : " (not valid)", v.x, v.y, v.depth, v.heading / kDegree);
  return GST_FLOW_OK;
}

static GstFlowReturn gst_diver_test_src_fill(GstPushSrc *psrc, GstBuffer *buffer) {
  GstDiverTestSrc *self = GST_DIVER_TEST_SRC(psrc);
  State *state = self->state;

  GST_OBJECT_LOCK(self);
  if (!state->have_info) {
    GST_OBJECT_UNLOCK(self);
    return GST_FLOW_NOT_NEGOTIATED;
  }
  const divertrack::SceneConfig config = self->settings.scene;
  const bool vehicle = self->settings.vehicle;
  const divertrack::VehicleParams vehicle_params = self->settings.vehicle_params;
  const double vehicle_yaw = self->settings.vehicle_yaw_deg * kDegree;
  const std::chrono::milliseconds command_timeout(self->settings.command_timeout_ms);
  const GstClockTime pts = state->accum_rtime + state->running_time;
  const gint64 frame_index = state->accum_frames + state->n_frames;
  const gint fps_n = state->info.fps_n, fps_d = state->info.fps_d;
  GST_OBJECT_UNLOCK(self);

  const double nyquist = 0.5 * double(fps_n) / fps_d;
  if (!state->warned_nyquist &&
      (config.kick_frequency >= nyquist ||
       ((config.plant || config.kelp) && config.plant_frequency >= nyquist))) {
    state->warned_nyquist = true;
    GST_ELEMENT_WARNING(self, LIBRARY, SETTINGS, ("Scene frequency above the Nyquist frequency"),
                        ("kick-frequency %.3f Hz / plant-frequency %.3f Hz at %d/%d fps "
                         "(Nyquist %.3f Hz): the motion will alias",
                         config.kick_frequency, config.plant_frequency, fps_n, fps_d, nyquist));
  }

  // Rebuilds the static background only when a property or the size changed.
  if (!state->scene.Configure(config, state->out.width, state->out.height, fps_n, fps_d)) {
    GST_ELEMENT_ERROR(self, STREAM, FORMAT, ("Frame too small for a dive scene"),
                      ("%dx%d", state->out.width, state->out.height));
    return GST_FLOW_ERROR;
  }

  if (vehicle) {
    const GstFlowReturn ret = move_vehicle(self, frame_index, vehicle_params, vehicle_yaw,
                                           command_timeout, double(fps_d) / fps_n, config.depth);
    if (ret != GST_FLOW_OK)
      return ret;
  } else {
    state->scene.ClearCameraPose();
  }

  GstVideoFrame frame;
  if (!gst_video_frame_map(&frame, &state->info, buffer, GST_MAP_WRITE)) {
    GST_ELEMENT_ERROR(self, RESOURCE, WRITE, ("Cannot map the output buffer"),
                      ("gst_video_frame_map failed for %" GST_PTR_FORMAT, buffer));
    return GST_FLOW_ERROR;
  }
  divertrack::ImageOut out = state->out;
  for (guint i = 0; i < GST_VIDEO_FRAME_N_PLANES(&frame) && i < 3; ++i) {
    out.data[i] = static_cast<uint8_t *>(GST_VIDEO_FRAME_PLANE_DATA(&frame, i));
    out.stride[i] = GST_VIDEO_FRAME_PLANE_STRIDE(&frame, i);
  }
  const divertrack::SceneTruth truth = state->scene.Render(frame_index, out);
  gst_video_frame_unmap(&frame);

  divertrack::FrameTruth t;
  t.visible = truth.visible;
  t.kicking = truth.kicking;
  t.diver = truth.diver;
  t.fins = truth.fins;
  // The scene's world (x right, y down, z ahead of the first camera) as east, north, depth.
  t.has_poses = true;
  t.vehicle = vehicle;
  t.camera = {truth.camera.x, truth.camera.z, config.depth + truth.camera.y, truth.camera_yaw};
  if (config.diver)
    t.diver_pose = {truth.hips.x, truth.hips.z, config.depth + truth.hips.y, truth.heading};
  t.distance = truth.distance;
  t.has_buddy = truth.has_buddy;
  t.buddy_visible = truth.buddy_visible;
  t.buddy = truth.buddy;
  if (truth.has_buddy)
    t.buddy_pose = {truth.buddy_hips.x, truth.buddy_hips.z, config.depth + truth.buddy_hips.y,
                    truth.buddy_heading};
  divertrack::WriteTruth(gst_buffer_get_or_add_diver_meta(buffer), t);

  GST_BUFFER_PTS(buffer) = pts;
  GST_BUFFER_DTS(buffer) = GST_CLOCK_TIME_NONE;
  GST_BUFFER_OFFSET(buffer) = guint64(frame_index);
  GST_BUFFER_OFFSET_END(buffer) = guint64(frame_index) + 1;

  GST_OBJECT_LOCK(self);
  state->n_frames++;
  const GstClockTime next =
      gst_util_uint64_scale(guint64(state->n_frames), guint64(fps_d) * GST_SECOND, guint64(fps_n));
  GST_BUFFER_DURATION(buffer) = next - state->running_time;
  state->running_time = next;
  GST_OBJECT_UNLOCK(self);

  GST_LOG_OBJECT(self, "frame %" G_GINT64_FORMAT " pts %" GST_TIME_FORMAT " visible %d kicking %d",
                 frame_index, GST_TIME_ARGS(pts), truth.visible, truth.kicking);
  return GST_FLOW_OK;
}

// divercontrolsink's commands, for the vehicle (they come on the sink's thread).
static gboolean gst_diver_test_src_event(GstBaseSrc *bsrc, GstEvent *event) {
  GstDiverTestSrc *self = GST_DIVER_TEST_SRC(bsrc);
  gdouble yaw, pitch, surge;
  gboolean valid;
  GstClockTime pts;
  if (gst_diver_control_event_parse(event, &yaw, &pitch, &surge, &valid, &pts)) {
    divertrack::VehicleCommand c;
    c.yaw = yaw;
    c.heave = pitch;  // divercontrolsink's vertical command (ArduSub's heave throttle)
    c.surge = surge;
    c.valid = valid;
    self->link->DeliverForPts(c, GST_CLOCK_TIME_IS_VALID(pts), pts);
    return TRUE;
  }
  return GST_BASE_SRC_CLASS(parent_class)->event(bsrc, event);
}

// The vehicle's wait for a command counts down only while playing: a pause or a long preroll is
// not a missing command.
static GstStateChangeReturn gst_diver_test_src_change_state(GstElement *element,
                                                            GstStateChange transition) {
  GstDiverTestSrc *self = GST_DIVER_TEST_SRC(element);
  // Before the base class starts or pauses the streaming thread (a bin changes its sinks
  // first, so the control sink plays before this source does).
  if (transition == GST_STATE_CHANGE_READY_TO_PAUSED ||
      transition == GST_STATE_CHANGE_PLAYING_TO_PAUSED)
    self->link->SetPlaying(false);
  else if (transition == GST_STATE_CHANGE_PAUSED_TO_PLAYING)
    self->link->SetPlaying(true);
  return GST_ELEMENT_CLASS(parent_class)->change_state(element, transition);
}

static gboolean gst_diver_test_src_unlock(GstBaseSrc *bsrc) {
  GST_DIVER_TEST_SRC(bsrc)->link->SetFlushing(true);
  return TRUE;
}

static gboolean gst_diver_test_src_unlock_stop(GstBaseSrc *bsrc) {
  GST_DIVER_TEST_SRC(bsrc)->link->SetFlushing(false);
  return TRUE;
}

static gboolean gst_diver_test_src_start(GstBaseSrc *bsrc) {
  GstDiverTestSrc *self = GST_DIVER_TEST_SRC(bsrc);
  GST_OBJECT_LOCK(self);
  State *state = self->state;
  state->n_frames = state->accum_frames = 0;
  state->running_time = state->accum_rtime = 0;
  state->have_info = false;
  state->vehicle_started = false;
  state->command_delay = -1;
  state->last_command_frame = -1;
  gst_video_info_init(&state->info);
  const int port = self->settings.vehicle ? self->settings.command_port : 0;
  const std::string address = self->settings.command_address;
  GST_OBJECT_UNLOCK(self);
  self->link->Reset();
  if (port > 0 && !state->commands.Open(address, port)) {
    GST_ELEMENT_ERROR(self, RESOURCE, OPEN_READ, ("Cannot listen for vehicle commands"),
                      ("command-address %s, command-port %d: %s", address.c_str(), port,
                       state->commands.error().c_str()));
    return FALSE;
  }
  return TRUE;
}

static gboolean gst_diver_test_src_stop(GstBaseSrc *bsrc) {
  GstDiverTestSrc *self = GST_DIVER_TEST_SRC(bsrc);
  // Drop the rendered background and scratch images.
  GST_OBJECT_LOCK(self);
  delete self->state;
  self->state = new State();
  gst_video_info_init(&self->state->info);
  GST_OBJECT_UNLOCK(self);
  return TRUE;
}

static void gst_diver_test_src_finalize(GObject *object) {
  GstDiverTestSrc *self = GST_DIVER_TEST_SRC(object);
  delete self->state;
  self->state = nullptr;
  delete self->link;
  self->link = nullptr;
  self->settings.~Settings();
  G_OBJECT_CLASS(parent_class)->finalize(object);
}

static void gst_diver_test_src_class_init(GstDiverTestSrcClass *klass) {
  GObjectClass *gobject_class = G_OBJECT_CLASS(klass);
  GstElementClass *element_class = GST_ELEMENT_CLASS(klass);
  GstBaseSrcClass *base_class = GST_BASE_SRC_CLASS(klass);
  GstPushSrcClass *push_class = GST_PUSH_SRC_CLASS(klass);

  gobject_class->set_property = gst_diver_test_src_set_property;
  gobject_class->get_property = gst_diver_test_src_get_property;
  gobject_class->finalize = gst_diver_test_src_finalize;

  // Scene properties may change while playing: the next frame uses them (a change that
  // affects the background re-renders it once, a few tens of ms).
  const auto flags =
      GParamFlags(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_PLAYING);
  const divertrack::SceneConfig d = divertrack::ScenarioConfig(kDefaultScenario);

  g_object_class_install_property(
      gobject_class, PROP_SEED,
      g_param_spec_uint("seed", "Seed",
                        "Seed of the scene: the same seed, properties, size and rate give the "
                        "same frames",
                        0, G_MAXUINT, d.seed, flags));
  g_object_class_install_property(
      gobject_class, PROP_SCENARIO,
      g_param_spec_enum("scenario", "Scenario",
                        "Preset bundle of the scene properties; loads them when set (properties "
                        "set afterwards override it)",
                        GST_TYPE_DIVER_TEST_SRC_SCENARIO, int(kDefaultScenario), flags));
  g_object_class_install_property(
      gobject_class, PROP_KICK_FREQUENCY,
      g_param_spec_double("kick-frequency", "Kick frequency",
                          "Mean flutter-kick frequency of the fins in Hz", 0.1, 10.0,
                          d.kick_frequency, flags));
  g_object_class_install_property(
      gobject_class, PROP_KICK_JITTER,
      g_param_spec_double("kick-jitter", "Kick jitter",
                          "Slow relative wander of the kick frequency (the amplitude wanders "
                          "twice as much)",
                          0.0, 0.5, d.kick_jitter, flags));
  g_object_class_install_property(
      gobject_class, PROP_FIN_COLOR,
      g_param_spec_enum("fin-color", "Fin colour", "Colour of the fin blades (as painted)",
                        GST_TYPE_DIVER_TEST_SRC_FIN_COLOR, int(d.fin_color), flags));
  g_object_class_install_property(
      gobject_class, PROP_DIVER,
      g_param_spec_boolean("diver", "Diver", "A diver is in the scene", d.diver, flags));
  g_object_class_install_property(
      gobject_class, PROP_LATERAL,
      g_param_spec_boolean("lateral", "Lateral",
                           "The diver crosses the view side-on, turning at the edges", d.lateral,
                           flags));
  g_object_class_install_property(
      gobject_class, PROP_TURNING,
      g_param_spec_boolean("turning", "Turning",
                           "The diver's heading wanders up to 60 degrees from straight away",
                           d.turning, flags));
  g_object_class_install_property(
      gobject_class, PROP_GLIDE,
      g_param_spec_boolean("glide", "Glide",
                           "Kicking pauses for 2.5-5 s every 4-9 s (fins trail, no oscillation)",
                           d.glide, flags));
  g_object_class_install_property(
      gobject_class, PROP_EXIT,
      g_param_spec_boolean("exit", "Exit",
                           "The diver leaves the view for 2-5 s every 5-10 s and comes back",
                           d.exit, flags));
  g_object_class_install_property(
      gobject_class, PROP_ROUTE,
      g_param_spec_boolean(
          "route", "Route",
          "The diver swims a long route through the world, the same for the same seed: turns "
          "of up to 180 degrees, changes of depth and speed, pauses and glides, and turns round "
          "boulders that hide them for a while. For a camera that follows (vehicle=true); with "
          "a fixed camera the diver swims away. lateral, turning, glide, exit and "
          "distance-swing do not apply; scenario leaves it as it is",
          d.route, flags));
  g_object_class_install_property(
      gobject_class, PROP_BUDDY,
      g_param_spec_boolean(
          "buddy", "Buddy",
          "With route: a second diver, the first one's buddy, with the same fins, swims the "
          "route 1.2 m beside them and every 25-50 s crosses to the other side behind them "
          "(between them and a follower). The truth section's diver stays the first one; the "
          "buddy has its own box and pose there",
          d.buddy, flags));
  g_object_class_install_property(
      gobject_class, PROP_DISTANCE,
      g_param_spec_double("distance", "Distance",
                          "Mean distance from the camera to the diver's hips in metres", 2.0, 30.0,
                          d.distance, flags));
  g_object_class_install_property(
      gobject_class, PROP_DISTANCE_SWING,
      g_param_spec_double("distance-swing", "Distance swing",
                          "Amplitude in metres of the diver's slow approach and recede", 0.0, 20.0,
                          d.distance_swing, flags));
  g_object_class_install_property(
      gobject_class, PROP_BACKDROP,
      g_param_spec_enum("backdrop", "Backdrop", "Water body and floor behind the diver",
                        GST_TYPE_DIVER_TEST_SRC_BACKDROP, int(d.backdrop), flags));
  g_object_class_install_property(
      gobject_class, PROP_DEPTH,
      g_param_spec_double("depth", "Depth",
                          "Depth below the surface in metres: red is lost first, caustics "
                          "and flicker fade",
                          0.0, 60.0, d.depth, flags));
  g_object_class_install_property(
      gobject_class, PROP_TURBIDITY,
      g_param_spec_double("turbidity", "Turbidity",
                          "Particles in the water: contrast loss with distance and blur "
                          "(0 clear pool, 1 murky)",
                          0.0, 1.0, d.turbidity, flags));
  g_object_class_install_property(
      gobject_class, PROP_CORAL,
      g_param_spec_boolean("coral", "Coral",
                           "Static sponges and corals of the fin colour on the floor", d.coral,
                           flags));
  g_object_class_install_property(
      gobject_class, PROP_PLANT,
      g_param_spec_boolean("plant", "Plant", "A plant (olive/brown) swaying at plant-frequency",
                           d.plant, flags));
  g_object_class_install_property(
      gobject_class, PROP_PLANT_FREQUENCY,
      g_param_spec_double("plant-frequency", "Plant frequency",
                          "Sway frequency of the plant and the kelp in Hz (default inside the kick "
                          "band)",
                          0.05, 10.0, d.plant_frequency, flags));
  g_object_class_install_property(
      gobject_class, PROP_PLANT_COLOR,
      g_param_spec_enum("plant-color", "Plant colour", "Colour of the plant and the kelp",
                        GST_TYPE_DIVER_TEST_SRC_PLANT_COLOR, int(d.plant_color), flags));
  g_object_class_install_property(
      gobject_class, PROP_KELP,
      g_param_spec_boolean("kelp", "Kelp",
                           "A kelp bed: 5-7 stalks rooted across the floor, swaying together in "
                           "the surge at plant-frequency",
                           d.kelp, flags));
  g_object_class_install_property(
      gobject_class, PROP_FISH,
      g_param_spec_boolean("fish", "Fish", "Fish crossing at various distances", d.fish, flags));
  g_object_class_install_property(
      gobject_class, PROP_FISH_COLOR,
      g_param_spec_enum("fish-color", "Fish colour", "Colour of the fish",
                        GST_TYPE_DIVER_TEST_SRC_FISH_COLOR, int(d.fish_color), flags));
  g_object_class_install_property(
      gobject_class, PROP_SURGE,
      g_param_spec_boolean("surge", "Surge", "Camera surge: the whole view bobs at surge-frequency",
                           d.surge, flags));
  g_object_class_install_property(
      gobject_class, PROP_SURGE_FREQUENCY,
      g_param_spec_double("surge-frequency", "Surge frequency",
                          "Frequency of the camera surge in Hz (swell: 0.2-0.6)", 0.05, 2.0,
                          d.surge_frequency, flags));
  g_object_class_install_property(
      gobject_class, PROP_FLICKER,
      g_param_spec_boolean("flicker", "Flicker",
                           "Lighting flicker (sunlight through waves), 0.5-3 Hz", d.flicker,
                           flags));
  g_object_class_install_property(
      gobject_class, PROP_SNOW,
      g_param_spec_boolean("snow", "Marine snow", "Drifting particles", d.snow, flags));
  g_object_class_install_property(
      gobject_class, PROP_CAUSTICS,
      g_param_spec_boolean("caustics", "Caustics",
                           "Moving bright ripples on lit surfaces (fade with depth)", d.caustics,
                           flags));
  g_object_class_install_property(
      gobject_class, PROP_CAUSTIC_STYLE,
      g_param_spec_enum("caustic-style", "Caustic style", "How the caustics are made",
                        GST_TYPE_DIVER_TEST_SRC_CAUSTIC_STYLE, int(d.caustic_style), flags));
  g_object_class_install_property(
      gobject_class, PROP_SHIMMER,
      g_param_spec_boolean("shimmer", "Shimmer",
                           "The underside of the surface, glinting with the waves, where the "
                           "view reaches it through the water (shallow, clear water)",
                           d.shimmer, flags));
  g_object_class_install_property(
      gobject_class, PROP_NOISE,
      g_param_spec_boolean("noise", "Noise", "Sensor noise", d.noise, flags));
  g_object_class_install_property(
      gobject_class, PROP_BLOCKING,
      g_param_spec_boolean("blocking", "Blocking", "Codec-like 8x8 blocking artefacts", d.blocking,
                           flags));
  g_object_class_install_property(
      gobject_class, PROP_IS_LIVE,
      g_param_spec_boolean("is-live", "Is live",
                           "Act as a live source: buffers are pushed at their clock time", FALSE,
                           GParamFlags(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS)));

  // The vehicle: set before the stream starts (READY); its defaults are those of a small
  // diver-following vehicle (src/scene/vehicle_model.h).
  const auto ready =
      GParamFlags(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_READY);
  const divertrack::VehicleParams v;
  g_object_class_install_property(
      gobject_class, PROP_VEHICLE,
      g_param_spec_boolean("vehicle", "Vehicle",
                           "The camera rides a simulated vehicle that applies the diver-control "
                           "events divercontrolsink sends upstream (yaw, vertical, surge). Not "
                           "live, each frame waits for the command of vehicle-latency frames "
                           "before (the loop is the same for the same seed); live, the newest "
                           "command acts after vehicle-latency frames",
                           FALSE, ready));
  g_object_class_install_property(
      gobject_class, PROP_VEHICLE_LATENCY,
      g_param_spec_uint("vehicle-latency", "Vehicle latency",
                        "Frames between the frame a command was computed on and the frame it "
                        "first moves the vehicle for (tether, autopilot loop, thrusters)",
                        1, 60, guint(v.latency_frames), ready));
  g_object_class_install_property(
      gobject_class, PROP_VEHICLE_YAW,
      g_param_spec_double("vehicle-yaw", "Vehicle yaw",
                          "The vehicle's heading at the start, degrees right of the line to "
                          "the diver (the diver then appears on the left)",
                          -180.0, 180.0, 0.0, ready));
  g_object_class_install_property(
      gobject_class, PROP_VEHICLE_MAX_YAW_RATE,
      g_param_spec_double("vehicle-max-yaw-rate", "Vehicle max yaw rate",
                          "Turn rate at a yaw command of 1, degrees per second", 0.0, 720.0,
                          v.max_yaw_rate / kDegree, ready));
  g_object_class_install_property(
      gobject_class, PROP_VEHICLE_YAW_TIME_CONSTANT,
      g_param_spec_double("vehicle-yaw-time-constant", "Vehicle yaw time constant",
                          "Seconds for the turn rate to reach 63% of a new command (first-order "
                          "response; 0: at once)",
                          0.0, 10.0, v.yaw_time_constant, ready));
  g_object_class_install_property(
      gobject_class, PROP_VEHICLE_MAX_YAW_ACCELERATION,
      g_param_spec_double("vehicle-max-yaw-acceleration", "Vehicle max yaw acceleration",
                          "How fast the turn rate may change, degrees per second squared (the "
                          "thrusters' torque; 0: no limit)",
                          0.0, 36000.0, v.max_yaw_acceleration / kDegree, ready));
  g_object_class_install_property(
      gobject_class, PROP_VEHICLE_MAX_SPEED,
      g_param_spec_double("vehicle-max-speed", "Vehicle max speed",
                          "Forward speed at a surge command of 1, m/s (thrust against quadratic "
                          "drag: half thrust gives 0.71 of it)",
                          0.0, 10.0, v.max_surge_speed, ready));
  g_object_class_install_property(
      gobject_class, PROP_VEHICLE_ACCELERATION,
      g_param_spec_double("vehicle-acceleration", "Vehicle acceleration",
                          "Forward acceleration at full thrust from rest, m/s^2", 0.0, 20.0,
                          v.surge_acceleration, ready));
  g_object_class_install_property(
      gobject_class, PROP_VEHICLE_MAX_HEAVE_SPEED,
      g_param_spec_double("vehicle-max-heave-speed", "Vehicle max heave speed",
                          "Vertical speed at a vertical command of 1, m/s", 0.0, 10.0,
                          v.max_heave_speed, ready));
  g_object_class_install_property(
      gobject_class, PROP_VEHICLE_HEAVE_ACCELERATION,
      g_param_spec_double("vehicle-heave-acceleration", "Vehicle heave acceleration",
                          "Vertical acceleration at full thrust from rest, m/s^2", 0.0, 20.0,
                          v.heave_acceleration, ready));
  g_object_class_install_property(
      gobject_class, PROP_COMMAND_TIMEOUT,
      g_param_spec_uint("command-timeout", "Command timeout",
                        "Not live, how long a frame waits for its vehicle command (ms); when "
                        "none comes, a warning, and frames stop waiting until one does",
                        1, 600000, 1000, ready));
  g_object_class_install_property(
      gobject_class, PROP_COMMAND_PORT,
      g_param_spec_int("command-port", "Command port",
                       "With vehicle: also take commands from another process, as UDP datagrams "
                       "on this port (JSON, as divercontrolsink's records or {\"yaw\", "
                       "\"pitch\", \"surge\", \"valid\"}, or MAVLink MANUAL_CONTROL); the "
                       "newest is applied, without waiting. 0: none",
                       0, 65535, 0, ready));
  g_object_class_install_property(
      gobject_class, PROP_COMMAND_ADDRESS,
      g_param_spec_string("command-address", "Command address",
                          "The numeric address command-port listens on (0.0.0.0: any)", "127.0.0.1",
                          ready));
  g_object_class_install_property(
      gobject_class, PROP_COMMAND_DELAY,
      g_param_spec_int("command-delay", "Command delay",
                       "With vehicle, measured: how many frames after the frame a diver-control "
                       "command was computed on it first moves the vehicle (the loop's k: "
                       "vehicle-latency in a file-based run; live, the pipeline's own latency "
                       "on top). The latest command's; -1 before any",
                       -1, G_MAXINT, -1, GParamFlags(G_PARAM_READABLE | G_PARAM_STATIC_STRINGS)));

  gst_element_class_set_static_metadata(
      element_class, "Diver test source", "Source/Video",
      "Deterministic synthetic underwater scenes of a kicking scuba diver, with ground truth "
      "in GstDiverMeta",
      "gst-divertrack developers");
  gst_element_class_add_static_pad_template(element_class, &src_template);

  base_class->set_caps = GST_DEBUG_FUNCPTR(gst_diver_test_src_set_caps);
  base_class->fixate = GST_DEBUG_FUNCPTR(gst_diver_test_src_fixate);
  base_class->decide_allocation = GST_DEBUG_FUNCPTR(gst_diver_test_src_decide_allocation);
  base_class->query = GST_DEBUG_FUNCPTR(gst_diver_test_src_query);
  base_class->get_times = GST_DEBUG_FUNCPTR(gst_diver_test_src_get_times);
  base_class->is_seekable = GST_DEBUG_FUNCPTR(gst_diver_test_src_is_seekable);
  base_class->do_seek = GST_DEBUG_FUNCPTR(gst_diver_test_src_do_seek);
  base_class->start = GST_DEBUG_FUNCPTR(gst_diver_test_src_start);
  base_class->stop = GST_DEBUG_FUNCPTR(gst_diver_test_src_stop);
  element_class->change_state = GST_DEBUG_FUNCPTR(gst_diver_test_src_change_state);
  base_class->event = GST_DEBUG_FUNCPTR(gst_diver_test_src_event);
  base_class->unlock = GST_DEBUG_FUNCPTR(gst_diver_test_src_unlock);
  base_class->unlock_stop = GST_DEBUG_FUNCPTR(gst_diver_test_src_unlock_stop);
  push_class->fill = GST_DEBUG_FUNCPTR(gst_diver_test_src_fill);

  gst_type_mark_as_plugin_api(GST_TYPE_DIVER_TEST_SRC_SCENARIO, GstPluginAPIFlags(0));
  gst_type_mark_as_plugin_api(GST_TYPE_DIVER_TEST_SRC_FIN_COLOR, GstPluginAPIFlags(0));
  gst_type_mark_as_plugin_api(GST_TYPE_DIVER_TEST_SRC_BACKDROP, GstPluginAPIFlags(0));
  gst_type_mark_as_plugin_api(GST_TYPE_DIVER_TEST_SRC_CAUSTIC_STYLE, GstPluginAPIFlags(0));
  gst_type_mark_as_plugin_api(GST_TYPE_DIVER_TEST_SRC_PLANT_COLOR, GstPluginAPIFlags(0));
  gst_type_mark_as_plugin_api(GST_TYPE_DIVER_TEST_SRC_FISH_COLOR, GstPluginAPIFlags(0));

  GST_DEBUG_CATEGORY_INIT(gst_diver_test_src_debug, "divertestsrc", 0, "Diver test source");
}

// Each frame as it leaves: its index and pts as downstream sees them (a live GstBaseSrc shifts
// the pts it was given by the time the pipeline took to start), so that the pts a command
// carries back names the frame it was computed on.
static GstPadProbeReturn note_pushed_frame(GstPad *, GstPadProbeInfo *info, gpointer user_data) {
  auto *self = static_cast<GstDiverTestSrc *>(user_data);
  GstBuffer *buffer = GST_PAD_PROBE_INFO_BUFFER(info);
  if (GST_BUFFER_OFFSET_IS_VALID(buffer) && GST_BUFFER_PTS_IS_VALID(buffer))
    self->link->Rendered(gint64(GST_BUFFER_OFFSET(buffer)), GST_BUFFER_PTS(buffer));
  return GST_PAD_PROBE_OK;
}

static void gst_diver_test_src_init(GstDiverTestSrc *self) {
  new (&self->settings) Settings();
  self->state = new State();
  self->link = new divertrack::CommandLink();
  gst_video_info_init(&self->state->info);
  gst_base_src_set_format(GST_BASE_SRC(self), GST_FORMAT_TIME);
  gst_base_src_set_live(GST_BASE_SRC(self), FALSE);
  gst_pad_add_probe(GST_BASE_SRC_PAD(self), GST_PAD_PROBE_TYPE_BUFFER, note_pushed_frame, self,
                    nullptr);
}
