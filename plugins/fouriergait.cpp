// fouriergait: finds periodic (kicking) motion in the luma of each frame and attaches the
// candidates to the buffer's GstDiverMeta. Pixels pass through untouched: the buffer is
// mapped READ and only its metadata is written.
#include "fouriergait.h"

#include <gst/video/video.h>

#include <cmath>
#include <limits>
#include <new>
#include <vector>

#include "common/frame_rate_estimator.h"
#include "diverframe.h"
#include "elementmessage.h"
#include "frameaccess.h"
#include "gait/fourier_tracker.h"
#include "gstdivermeta.h"
#include "timestamporder.h"

GST_DEBUG_CATEGORY_STATIC(gst_fourier_gait_debug);
#define GST_CAT_DEFAULT gst_fourier_gait_debug

namespace {

constexpr int kDefaultCellWidth = 0;
constexpr int kDefaultCellHeight = 0;
constexpr double kDefaultCellFraction = 0.25;
constexpr double kDefaultOverlap = 0.5;
constexpr double kDefaultWindow = 1.0;
constexpr double kDefaultDecay = 1.0;
constexpr double kDefaultMinFrequency = 0.5;
constexpr double kDefaultMaxFrequency = 3.0;
constexpr gboolean kDefaultCommonModeRejection = TRUE;
constexpr gboolean kDefaultDetrend = TRUE;
constexpr guint kDefaultInterval = 1;
constexpr double kDefaultThreshold = 0.25;
constexpr double kDefaultMinAmplitude = 0.25;
constexpr guint kDefaultMaxCandidates = 5;
constexpr gboolean kDefaultExportGrid = FALSE;
constexpr gboolean kDefaultPostMessages = TRUE;
constexpr gboolean kDefaultPostSpectrum = FALSE;
constexpr gboolean kDefaultExportSpectrum = FALSE;
constexpr gboolean kDefaultCrossing = TRUE;
constexpr double kDefaultCrossingWindow = 3.0;
// Used only when neither the caps nor the timestamps give a rate.
constexpr double kFallbackFrameRate = 30.0;
// A variable-rate stream is re-planned when its measured rate moves by more than this.
constexpr double kRateTolerance = 0.2;

// What the properties set. Read and written under the object lock; copied once per frame.
struct Settings {
  gint cell_width = kDefaultCellWidth;
  gint cell_height = kDefaultCellHeight;
  gdouble cell_fraction = kDefaultCellFraction;
  gdouble overlap = kDefaultOverlap;
  gdouble window = kDefaultWindow;
  gdouble decay = kDefaultDecay;
  gdouble min_frequency = kDefaultMinFrequency;
  gdouble max_frequency = kDefaultMaxFrequency;
  gboolean common_mode_rejection = kDefaultCommonModeRejection;
  gboolean detrend = kDefaultDetrend;
  guint interval = kDefaultInterval;
  gdouble threshold = kDefaultThreshold;
  gdouble min_amplitude = kDefaultMinAmplitude;
  guint max_candidates = kDefaultMaxCandidates;
  gboolean export_grid = kDefaultExportGrid;
  gboolean post_messages = kDefaultPostMessages;
  gboolean post_spectrum = kDefaultPostSpectrum;
  gboolean export_spectrum = kDefaultExportSpectrum;
  gboolean crossing = kDefaultCrossing;
  gdouble crossing_window = kDefaultCrossingWindow;
};

// What the caps and the stream create. Rebuilt on caps, reset on flush, gap and discont.
struct State {
  divertrack::FourierTracker tracker;
  divertrack::FrameRateEstimator rate_estimator;
  double caps_rate = 0.0;  // 0 for variable-rate caps
  TimestampOrder timestamps;
  double band_min = kDefaultMinFrequency, band_max = kDefaultMaxFrequency;  // last valid band
  bool warned_no_cells = false;
  bool warned_budget = false;
  bool planned_on_measured_rate = false;  // the tracker's rate came from the timestamps
  bool warned_band = false;
  bool warned_no_rate = false;
  std::vector<float> spectrum;   // the best cell's spectrum as the meta stores it
  divertrack::DiverFrame frame;  // the gait section as the meta gets it
};

}  // namespace

struct _GstFourierGait {
  GstDiverAnalyser parent;
  Settings settings;
  State *state;
};

enum {
  PROP_0,
  PROP_CELL_WIDTH,
  PROP_CELL_HEIGHT,
  PROP_CELL_FRACTION,
  PROP_OVERLAP,
  PROP_WINDOW,
  PROP_DECAY,
  PROP_MIN_FREQUENCY,
  PROP_MAX_FREQUENCY,
  PROP_COMMON_MODE_REJECTION,
  PROP_DETREND,
  PROP_INTERVAL,
  PROP_THRESHOLD,
  PROP_MIN_AMPLITUDE,
  PROP_MAX_CANDIDATES,
  PROP_EXPORT_GRID,
  PROP_POST_MESSAGES,
  PROP_POST_SPECTRUM,
  PROP_EXPORT_SPECTRUM,
  PROP_CROSSING,
  PROP_CROSSING_WINDOW,
};

#define gst_fourier_gait_parent_class parent_class
G_DEFINE_TYPE(GstFourierGait, gst_fourier_gait, GST_TYPE_DIVER_ANALYSER);
GST_ELEMENT_REGISTER_DEFINE(fouriergait, "fouriergait", GST_RANK_NONE, GST_TYPE_FOURIER_GAIT);

static GstStaticPadTemplate sink_template =
    GST_STATIC_PAD_TEMPLATE("sink", GST_PAD_SINK, GST_PAD_ALWAYS,
                            GST_STATIC_CAPS(GST_VIDEO_CAPS_MAKE(DIVERTRACK_LUMA_FORMATS)));
static GstStaticPadTemplate src_template =
    GST_STATIC_PAD_TEMPLATE("src", GST_PAD_SRC, GST_PAD_ALWAYS,
                            GST_STATIC_CAPS(GST_VIDEO_CAPS_MAKE(DIVERTRACK_LUMA_FORMATS)));

static void reset_state(State *state) {
  state->tracker.Reset();
  state->rate_estimator.Reset();
  state->timestamps.Restart();
}

static void gst_fourier_gait_set_property(GObject *object, guint prop_id, const GValue *value,
                                          GParamSpec *pspec) {
  GstFourierGait *self = GST_FOURIER_GAIT(object);
  Settings &s = self->settings;
  GST_OBJECT_LOCK(self);
  switch (prop_id) {
    case PROP_CELL_WIDTH:
      s.cell_width = g_value_get_int(value);
      break;
    case PROP_CELL_HEIGHT:
      s.cell_height = g_value_get_int(value);
      break;
    case PROP_CELL_FRACTION:
      s.cell_fraction = g_value_get_double(value);
      break;
    case PROP_OVERLAP:
      s.overlap = g_value_get_double(value);
      break;
    case PROP_WINDOW:
      s.window = g_value_get_double(value);
      break;
    case PROP_DECAY:
      s.decay = g_value_get_double(value);
      break;
    case PROP_MIN_FREQUENCY:
      s.min_frequency = g_value_get_double(value);
      break;
    case PROP_MAX_FREQUENCY:
      s.max_frequency = g_value_get_double(value);
      break;
    case PROP_COMMON_MODE_REJECTION:
      s.common_mode_rejection = g_value_get_boolean(value);
      break;
    case PROP_DETREND:
      s.detrend = g_value_get_boolean(value);
      break;
    case PROP_INTERVAL:
      s.interval = g_value_get_uint(value);
      break;
    case PROP_THRESHOLD:
      s.threshold = g_value_get_double(value);
      break;
    case PROP_MIN_AMPLITUDE:
      s.min_amplitude = g_value_get_double(value);
      break;
    case PROP_MAX_CANDIDATES:
      s.max_candidates = g_value_get_uint(value);
      break;
    case PROP_EXPORT_GRID:
      s.export_grid = g_value_get_boolean(value);
      break;
    case PROP_POST_MESSAGES:
      s.post_messages = g_value_get_boolean(value);
      break;
    case PROP_POST_SPECTRUM:
      s.post_spectrum = g_value_get_boolean(value);
      break;
    case PROP_EXPORT_SPECTRUM:
      s.export_spectrum = g_value_get_boolean(value);
      break;
    case PROP_CROSSING:
      s.crossing = g_value_get_boolean(value);
      break;
    case PROP_CROSSING_WINDOW:
      s.crossing_window = g_value_get_double(value);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK(self);
}

static void gst_fourier_gait_get_property(GObject *object, guint prop_id, GValue *value,
                                          GParamSpec *pspec) {
  GstFourierGait *self = GST_FOURIER_GAIT(object);
  const Settings &s = self->settings;
  GST_OBJECT_LOCK(self);
  switch (prop_id) {
    case PROP_CELL_WIDTH:
      g_value_set_int(value, s.cell_width);
      break;
    case PROP_CELL_HEIGHT:
      g_value_set_int(value, s.cell_height);
      break;
    case PROP_CELL_FRACTION:
      g_value_set_double(value, s.cell_fraction);
      break;
    case PROP_OVERLAP:
      g_value_set_double(value, s.overlap);
      break;
    case PROP_WINDOW:
      g_value_set_double(value, s.window);
      break;
    case PROP_DECAY:
      g_value_set_double(value, s.decay);
      break;
    case PROP_MIN_FREQUENCY:
      g_value_set_double(value, s.min_frequency);
      break;
    case PROP_MAX_FREQUENCY:
      g_value_set_double(value, s.max_frequency);
      break;
    case PROP_COMMON_MODE_REJECTION:
      g_value_set_boolean(value, s.common_mode_rejection);
      break;
    case PROP_DETREND:
      g_value_set_boolean(value, s.detrend);
      break;
    case PROP_INTERVAL:
      g_value_set_uint(value, s.interval);
      break;
    case PROP_THRESHOLD:
      g_value_set_double(value, s.threshold);
      break;
    case PROP_MIN_AMPLITUDE:
      g_value_set_double(value, s.min_amplitude);
      break;
    case PROP_MAX_CANDIDATES:
      g_value_set_uint(value, s.max_candidates);
      break;
    case PROP_EXPORT_GRID:
      g_value_set_boolean(value, s.export_grid);
      break;
    case PROP_POST_MESSAGES:
      g_value_set_boolean(value, s.post_messages);
      break;
    case PROP_POST_SPECTRUM:
      g_value_set_boolean(value, s.post_spectrum);
      break;
    case PROP_EXPORT_SPECTRUM:
      g_value_set_boolean(value, s.export_spectrum);
      break;
    case PROP_CROSSING:
      g_value_set_boolean(value, s.crossing);
      break;
    case PROP_CROSSING_WINDOW:
      g_value_set_double(value, s.crossing_window);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK(self);
}

static void gst_fourier_gait_set_info(GstDiverAnalyser *analyser, const GstVideoInfo *,
                                      const GstVideoInfo *info) {
  GstFourierGait *self = GST_FOURIER_GAIT(analyser);
  State *state = self->state;
  state->caps_rate = (info->fps_n > 0 && info->fps_d > 0) ? double(info->fps_n) / info->fps_d : 0.0;
  // A new size or rate means a new lattice and new plans: build them on the next frame.
  state->tracker = divertrack::FourierTracker();
  state->warned_no_cells = false;
  reset_state(state);
  GST_DEBUG_OBJECT(self, "%dx%d, nominal rate %.3f", GST_VIDEO_INFO_WIDTH(info),
                   GST_VIDEO_INFO_HEIGHT(info), state->caps_rate);
}

static void gst_fourier_gait_reset(GstDiverAnalyser *analyser) {
  reset_state(GST_FOURIER_GAIT(analyser)->state);
}

static gboolean gst_fourier_gait_sink_event(GstBaseTransform *trans, GstEvent *event) {
  // The window must not span a gap either (the base resets on flushes and stream starts).
  if (GST_EVENT_TYPE(event) == GST_EVENT_GAP)
    gst_diver_analyser_request_reset(GST_DIVER_ANALYSER(trans));
  return GST_BASE_TRANSFORM_CLASS(parent_class)->sink_event(trans, event);
}

static gboolean gst_fourier_gait_stop(GstBaseTransform *trans) {
  GST_FOURIER_GAIT(trans)->state->tracker = divertrack::FourierTracker();  // frees plans, buffers
  return GST_BASE_TRANSFORM_CLASS(parent_class)->stop(trans);
}

// The sample rate the analysis runs at: the caps' rate, else one measured from timestamps.
static double analysis_rate(GstFourierGait *self, State *state, double time_seconds) {
  if (state->caps_rate > 0.0)
    return state->caps_rate;
  state->rate_estimator.Add(time_seconds);
  const double measured = state->rate_estimator.rate();
  if (measured > 0.0)
    return measured;
  if (!state->warned_no_rate && !std::isfinite(time_seconds)) {
    state->warned_no_rate = true;
    GST_ELEMENT_WARNING(self, STREAM, FORMAT, ("Cannot tell the frame rate"),
                        ("Variable-rate caps and buffers without timestamps: assuming %.0f fps",
                         kFallbackFrameRate));
  }
  return kFallbackFrameRate;
}

static void add_gait_meta(GstBuffer *buf, const Settings &s, State *state) {
  divertrack::FillGaitSection(state->tracker, s.export_grid, s.export_spectrum, &state->spectrum,
                              &state->frame);
  divertrack::WriteGaitSection(gst_buffer_get_or_add_diver_meta(buf), state->frame);
}

static GstMessage *gait_message(GstFourierGait *self, GstBuffer *buf, const Settings &s,
                                const divertrack::FourierTracker &tracker) {
  const divertrack::GaitResult &result = tracker.cells();
  GstStructure *st =
      DivertrackMessageStructure("fouriergait", &GST_BASE_TRANSFORM(self)->segment, buf);
  const std::vector<divertrack::GaitCandidate> &candidates = tracker.candidates();
  gst_structure_set(st, "candidates", G_TYPE_UINT, guint(candidates.size()), "sample-rate",
                    G_TYPE_DOUBLE, result.sample_rate, nullptr);
  if (!candidates.empty()) {
    const divertrack::GaitCandidate &best = candidates.front();
    gst_structure_set(st, "x", G_TYPE_INT, best.box.x, "y", G_TYPE_INT, best.box.y, "w", G_TYPE_INT,
                      best.box.width, "h", G_TYPE_INT, best.box.height, "score", G_TYPE_DOUBLE,
                      best.score, "frequency", G_TYPE_DOUBLE, best.frequency, "energy",
                      G_TYPE_DOUBLE, best.energy, "column", G_TYPE_UINT, guint(best.column), "row",
                      G_TYPE_UINT, guint(best.row), nullptr);
  }
  if (s.post_spectrum && result.best_cell >= 0) {
    const divertrack::CellBox cell = tracker.grid().cell(result.best_cell);
    gst_structure_set(st, "spectrum-cell-x", G_TYPE_INT, cell.x, "spectrum-cell-y", G_TYPE_INT,
                      cell.y, "spectrum-cell-score", G_TYPE_DOUBLE,
                      double(result.score[result.best_cell]), nullptr);
    DivertrackSetDoubleArray(st, "frequencies", result.spectrum_frequency.data(),
                             int(result.spectrum_frequency.size()));
    DivertrackSetDoubleArray(st, "spectrum", result.best_spectrum.data(),
                             int(result.best_spectrum.size()));
  }
  return gst_message_new_element(GST_OBJECT(self), st);
}

static GstFlowReturn gst_fourier_gait_analyse(GstDiverAnalyser *analyser, GstBuffer *buf,
                                              const GstVideoFrame *frame) {
  GstFourierGait *self = GST_FOURIER_GAIT(analyser);
  State *state = self->state;

  GST_OBJECT_LOCK(self);
  const Settings s = self->settings;
  GST_OBJECT_UNLOCK(self);

  // Keep the band valid whatever order its two bounds were set in.
  if (s.min_frequency < s.max_frequency) {
    state->band_min = s.min_frequency;
    state->band_max = s.max_frequency;
    state->warned_band = false;
  } else if (!state->warned_band) {
    state->warned_band = true;
    GST_ELEMENT_WARNING(self, LIBRARY, SETTINGS, ("Invalid kick band"),
                        ("min-frequency %.3f is not below max-frequency %.3f: keeping %.3f-%.3f Hz",
                         s.min_frequency, s.max_frequency, state->band_min, state->band_max));
  }

  const GstClockTime pts = GST_BUFFER_PTS(buf);
  const GstClockTime last_pts = state->timestamps.last();
  const TimestampOrder::Verdict order = state->timestamps.Check(pts);
  if (order == TimestampOrder::Verdict::kWentBack) {
    GST_DEBUG_OBJECT(self, "went back to %" GST_TIME_FORMAT ": window restarts",
                     GST_TIME_ARGS(pts));
    reset_state(state);
    state->timestamps.Restart(pts);
  } else if (order == TimestampOrder::Verdict::kStray) {
    GST_DEBUG_OBJECT(self, "%" GST_TIME_FORMAT " is before %" GST_TIME_FORMAT ": not analysed",
                     GST_TIME_ARGS(pts), GST_TIME_ARGS(last_pts));
    return GST_FLOW_OK;
  }
  const double t = GST_CLOCK_TIME_IS_VALID(pts) ? double(pts) / GST_SECOND
                                                : std::numeric_limits<double>::quiet_NaN();

  divertrack::CellLayout layout;
  layout.cell_width = s.cell_width;
  layout.cell_height = s.cell_height;
  layout.cell_fraction = s.cell_fraction;
  layout.overlap = s.overlap;
  divertrack::GaitParams params;
  params.sample_rate = analysis_rate(self, state, t);
  params.window_seconds = s.window;
  params.decay_seconds = s.decay;
  params.min_frequency = state->band_min;
  params.max_frequency = state->band_max;
  params.common_mode_rejection = s.common_mode_rejection;
  params.detrend = s.detrend;
  divertrack::CrossingParams crossing;
  crossing.enabled = s.crossing;
  crossing.window_seconds = s.crossing_window;
  // A measured rate is kept while it stays within tolerance, so jitter does not re-plan; a
  // plan on the fallback rate gives way to the first measurement.
  if (state->caps_rate == 0.0 && state->tracker.detector() && state->planned_on_measured_rate) {
    const double current = state->tracker.detector()->params().sample_rate;
    if (std::fabs(params.sample_rate - current) <= kRateTolerance * current)
      params.sample_rate = current;
  }

  const int width = GST_VIDEO_FRAME_WIDTH(frame), height = GST_VIDEO_FRAME_HEIGHT(frame);
  bool configured;
  try {
    configured = state->tracker.Configure(width, height, layout, params, crossing);
  } catch (const std::bad_alloc &) {
    state->tracker = divertrack::FourierTracker();
    GST_ELEMENT_ERROR(
        self, RESOURCE, FAILED, ("Out of memory for the gait analysis"),
        ("%dx%d frame, cells of %dx%d px (cell-fraction %.3f), overlap %.2f, "
         "window %.2f s",
         width, height, s.cell_width, s.cell_height, s.cell_fraction, s.overlap, s.window));
    return GST_FLOW_ERROR;
  }
  if (!configured) {
    if (!state->warned_no_cells) {
      state->warned_no_cells = true;
      GST_ELEMENT_WARNING(
          self, STREAM, FORMAT, ("Frame too small for the gait cells"),
          ("%dx%d frame: cells of %dx%d px (cell-fraction %.3f) must be at least "
           "%d px and fit in the frame; no gait analysis",
           width, height, s.cell_width, s.cell_height, s.cell_fraction, divertrack::kMinCellSize));
    }
    return GST_FLOW_OK;
  }
  state->warned_no_cells = false;
  state->planned_on_measured_rate = state->rate_estimator.rate() > 0.0;
  const divertrack::CellGrid &grid = state->tracker.grid();
  const int asked_width = divertrack::CellExtent(width, s.cell_width, s.cell_fraction);
  const int asked_height = divertrack::CellExtent(height, s.cell_height, s.cell_fraction);
  const bool budgeted = grid.cell_width() != asked_width || grid.cell_height() != asked_height;
  if (budgeted && !state->warned_budget)
    GST_ELEMENT_WARNING(
        self, RESOURCE, SETTINGS, ("Gait cells enlarged to fit the memory budget"),
        ("%dx%d frame: cells of %dx%d px (overlap %.2f) would need %zu MiB, over "
         "the %zu MiB budget: using %dx%d px",
         width, height, asked_width, asked_height, s.overlap,
         divertrack::CellMemoryBytes(
             divertrack::CellGrid(width, height, asked_width, asked_height, s.overlap), params) >>
             20,
         divertrack::kCellMemoryBudget >> 20, grid.cell_width(), grid.cell_height()));
  state->warned_budget = budgeted;

  divertrack::GaitSelection selection;
  selection.threshold = s.threshold;
  selection.max_candidates = int(MIN(s.max_candidates, guint(GST_DIVER_META_MAX_GAIT_CANDIDATES)));
  selection.min_amplitude = s.min_amplitude;
  selection.interval = int(s.interval);
  const bool analysed = state->tracker.Process(LumaSourceFromFrame(frame), t, selection);
  if (!analysed)
    return GST_FLOW_OK;

  add_gait_meta(buf, s, state);
  if (s.post_messages) {
    // Posted with no lock held: the application's bus handler may call back into us.
    gst_element_post_message(GST_ELEMENT(self), gait_message(self, buf, s, state->tracker));
  }
  return GST_FLOW_OK;
}

static void gst_fourier_gait_finalize(GObject *object) {
  GstFourierGait *self = GST_FOURIER_GAIT(object);
  delete self->state;
  self->state = nullptr;
  G_OBJECT_CLASS(parent_class)->finalize(object);
}

static void gst_fourier_gait_class_init(GstFourierGaitClass *klass) {
  GObjectClass *gobject_class = G_OBJECT_CLASS(klass);
  GstElementClass *element_class = GST_ELEMENT_CLASS(klass);
  GstBaseTransformClass *trans_class = GST_BASE_TRANSFORM_CLASS(klass);
  GstDiverAnalyserClass *analyser_class = GST_DIVER_ANALYSER_CLASS(klass);

  gobject_class->set_property = gst_fourier_gait_set_property;
  gobject_class->get_property = gst_fourier_gait_get_property;
  gobject_class->finalize = gst_fourier_gait_finalize;

  const auto flags =
      GParamFlags(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_PLAYING);
  g_object_class_install_property(
      gobject_class, PROP_CELL_WIDTH,
      g_param_spec_int("cell-width", "Cell width",
                       "Width of a sampling cell in pixels (0 = cell-fraction of the frame width)",
                       0, G_MAXINT, kDefaultCellWidth, flags));
  g_object_class_install_property(
      gobject_class, PROP_CELL_HEIGHT,
      g_param_spec_int(
          "cell-height", "Cell height",
          "Height of a sampling cell in pixels (0 = cell-fraction of the frame height)", 0,
          G_MAXINT, kDefaultCellHeight, flags));
  g_object_class_install_property(
      gobject_class, PROP_CELL_FRACTION,
      g_param_spec_double("cell-fraction", "Cell fraction",
                          "Cell size as a fraction of the frame, for dimensions set to 0 "
                          "(the paper: 0.25, 180x120 on 720x480)",
                          0.01, 1.0, kDefaultCellFraction, flags));
  g_object_class_install_property(
      gobject_class, PROP_OVERLAP,
      g_param_spec_double("overlap", "Overlap",
                          "Overlap of neighbouring cells as a fraction of a cell (the paper: 0.5)",
                          0.0, 0.9, kDefaultOverlap, flags));
  g_object_class_install_property(
      gobject_class, PROP_WINDOW,
      g_param_spec_double("window", "Window",
                          "Length of the temporal window in seconds (frequency resolution is "
                          "1/window Hz)",
                          0.1, 30.0, kDefaultWindow, flags));
  g_object_class_install_property(
      gobject_class, PROP_DECAY,
      g_param_spec_double("decay", "Decay",
                          "Time constant in seconds of the window's exponential weighting "
                          "(0 = flat)",
                          0.0, 60.0, kDefaultDecay, flags));
  g_object_class_install_property(
      gobject_class, PROP_MIN_FREQUENCY,
      g_param_spec_double("min-frequency", "Minimum frequency",
                          "Lower edge of the kick band in Hz (must be below max-frequency)", 0.01,
                          100.0, kDefaultMinFrequency, flags));
  g_object_class_install_property(
      gobject_class, PROP_MAX_FREQUENCY,
      g_param_spec_double("max-frequency", "Maximum frequency",
                          "Upper edge of the kick band in Hz (clipped at the Nyquist frequency)",
                          0.02, 200.0, kDefaultMaxFrequency, flags));
  g_object_class_install_property(
      gobject_class, PROP_COMMON_MODE_REJECTION,
      g_param_spec_boolean("common-mode-rejection", "Common-mode rejection",
                           "Remove the signal all cells share (lighting flicker, exposure) "
                           "before scoring",
                           kDefaultCommonModeRejection, flags));
  g_object_class_install_property(
      gobject_class, PROP_DETREND,
      g_param_spec_boolean("detrend", "Detrend",
                           "Remove each cell's linear drift within the window before the FFT",
                           kDefaultDetrend, flags));
  g_object_class_install_property(
      gobject_class, PROP_INTERVAL,
      g_param_spec_uint("interval", "Interval",
                        "Analyse every Nth frame once the window is full (1 = every frame; the "
                        "paper: one output per window)",
                        1, G_MAXINT, kDefaultInterval, flags));
  g_object_class_install_property(
      gobject_class, PROP_THRESHOLD,
      g_param_spec_double("threshold", "Threshold", "Minimum score (0..1) of a candidate", 0.0, 1.0,
                          kDefaultThreshold, flags));
  g_object_class_install_property(
      gobject_class, PROP_MIN_AMPLITUDE,
      g_param_spec_double("min-amplitude", "Minimum amplitude",
                          "Oscillation amplitude of a cell's mean, in grey levels, that scores "
                          "half presence",
                          0.0, 255.0, kDefaultMinAmplitude, flags));
  g_object_class_install_property(
      gobject_class, PROP_MAX_CANDIDATES,
      g_param_spec_uint("max-candidates", "Maximum candidates",
                        "Most candidates reported per frame, best first", 0,
                        GST_DIVER_META_MAX_GAIT_CANDIDATES, kDefaultMaxCandidates, flags));
  g_object_class_install_property(
      gobject_class, PROP_EXPORT_GRID,
      g_param_spec_boolean(
          "export-grid", "Export grid",
          "Attach every cell's score to the meta (for heat maps); the cells' geometry is "
          "attached either way",
          kDefaultExportGrid, flags));
  g_object_class_install_property(
      gobject_class, PROP_POST_MESSAGES,
      g_param_spec_boolean("post-messages", "Post messages",
                           "Post a 'fouriergait' element message for each analysed frame",
                           kDefaultPostMessages, flags));
  g_object_class_install_property(
      gobject_class, PROP_POST_SPECTRUM,
      g_param_spec_boolean("post-spectrum", "Post spectrum",
                           "Add the best cell's amplitude spectrum and its frequencies to the "
                           "message",
                           kDefaultPostSpectrum, flags));

  g_object_class_install_property(
      gobject_class, PROP_EXPORT_SPECTRUM,
      g_param_spec_boolean("export-spectrum", "Export spectrum",
                           "Attach the best cell's amplitude spectrum to the meta (for the "
                           "overlay's spectrum inset)",
                           kDefaultExportSpectrum, flags));

  g_object_class_install_property(
      gobject_class, PROP_CROSSING,
      g_param_spec_boolean(
          "crossing", "Crossing swimmers",
          "Also find swimmers crossing the view side-on: travelling silhouettes whose "
          "outline beats in the band",
          kDefaultCrossing, flags));
  g_object_class_install_property(
      gobject_class, PROP_CROSSING_WINDOW,
      g_param_spec_double("crossing-window", "Crossing window",
                          "Seconds a crossing silhouette is followed before its beat is "
                          "judged",
                          0.5, 30.0, kDefaultCrossingWindow, flags));

  gst_element_class_set_static_metadata(
      element_class, "Fourier gait tracker", "Filter/Analyzer/Video",
      "Finds periodic kicking motion (a diver's flippers) from local amplitude spectra of luma "
      "and attaches candidates as GstDiverMeta",
      "gst-divertrack developers");
  gst_element_class_add_static_pad_template(element_class, &sink_template);
  gst_element_class_add_static_pad_template(element_class, &src_template);

  trans_class->sink_event = GST_DEBUG_FUNCPTR(gst_fourier_gait_sink_event);
  trans_class->stop = GST_DEBUG_FUNCPTR(gst_fourier_gait_stop);
  analyser_class->set_info = GST_DEBUG_FUNCPTR(gst_fourier_gait_set_info);
  analyser_class->reset = GST_DEBUG_FUNCPTR(gst_fourier_gait_reset);
  analyser_class->analyse = GST_DEBUG_FUNCPTR(gst_fourier_gait_analyse);

  GST_DEBUG_CATEGORY_INIT(gst_fourier_gait_debug, "fouriergait", 0, "Fourier gait tracker");
  analyser_class->debug_category = gst_fourier_gait_debug;
}

static void gst_fourier_gait_init(GstFourierGait *self) {
  new (&self->settings) Settings();
  self->state = new State();
}
