// libFuzzer target over the analysis chain of src/, the way the elements drive it: one frame
// of any raw format, size, row padding and pixel bytes, animated over a few dozen frames with
// any timestamps, through fouriergait's tracker (cell sampler, gait detector), colorblob's
// segmenter, calibration and blob extractor, diverfuse's tracker, divercontrolsink's servo
// controller and diveroverlay's painter, with every setting anywhere in the range its
// element's property allows (including contradictory ones the elements pass through).
// The outputs are checked against what the elements and their meta rely on.
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "colour/blob_extractor.h"
#include "colour/color_segmenter.h"
#include "colour/hsv_calibration.h"
#include "common/frame_rate_estimator.h"
#include "control/servo_controller.h"
#include "fusion/diver_tracker.h"
#include "fuzz_check.h"
#include "fuzz_frame.h"
#include "fuzz_input.h"
#include "gait/fourier_tracker.h"
#include "overlay/overlay_painter.h"

namespace {

using namespace divertrack;
using fuzz::FuzzInput;

// Frames are kept small so that one input runs in milliseconds; size-dependent code paths
// (odd sizes, one row or column, cells that do not fit) are all reachable below 96 pixels.
constexpr int kMaxWidth = 96, kMaxHeight = 96;
constexpr int kMaxFrames = 48;
// Longest window the generated settings give, in frames: longer ones never fill in
// kMaxFrames and only cost memory (the detector clamps at 4096 whatever it is asked).
constexpr double kMaxWindowFrames = 64;

int CellPixels(FuzzInput &in, int frame_extent) {
  switch (in.Byte() % 4) {
    case 0:
      return 0;  // cell-fraction decides
    case 1:
      return in.IntIn(0, std::numeric_limits<int>::max());
    default:
      return in.IntIn(0, frame_extent + 4);
  }
}

struct Settings {
  CellLayout layout;
  GaitParams gait;
  CrossingParams crossing;
  GaitSelection selection;
  HsvBox box;
  WhiteBalance white_balance = WhiteBalance::kGrayWorld;
  double white_balance_strength = kDefaultGrayWorldStrength;
  BlobParams blobs;
  CalibrationParams calibration;
  int cal_x = 0, cal_y = 0, cal_w = 0, cal_h = 0;
  int calibrate_frame = -1;
  DiverTrackerParams track;
  ServoConfig servo;
  OverlayLayers layers;
  int line_width = 0;
};

Settings ReadSettings(FuzzInput &in) {
  Settings s;
  // fouriergait (property ranges; the element keeps min-frequency < max-frequency)
  s.layout.cell_width = CellPixels(in, kMaxWidth);
  s.layout.cell_height = CellPixels(in, kMaxHeight);
  s.layout.cell_fraction = in.DoubleIn(0.01, 1.0);
  s.layout.overlap = in.DoubleIn(0.0, 0.9);
  s.gait.sample_rate = in.LogIn(0.01, 1e9);  // caps rate, or measured from any timestamps
  s.gait.window_seconds = in.DoubleIn(0.1, 30.0);
  s.gait.window_seconds = std::min(s.gait.window_seconds, kMaxWindowFrames / s.gait.sample_rate);
  s.gait.decay_seconds = in.DoubleIn(0.0, 60.0);
  s.gait.min_frequency = in.DoubleIn(0.01, 100.0);
  s.gait.max_frequency = in.DoubleIn(0.02, 200.0);
  if (s.gait.min_frequency >= s.gait.max_frequency)
    std::swap(s.gait.min_frequency, s.gait.max_frequency);
  if (s.gait.min_frequency == s.gait.max_frequency)
    s.gait.max_frequency = s.gait.min_frequency + 0.01;
  s.gait.common_mode_rejection = in.Bool();
  s.gait.detrend = in.Bool();
  s.selection.threshold = in.DoubleIn(0.0, 1.0);
  s.selection.max_candidates = in.IntIn(0, 8);
  s.selection.min_amplitude = in.DoubleIn(0.0, 255.0);
  s.selection.interval =
      in.Byte() % 2 ? in.IntIn(1, 4) : in.IntIn(1, std::numeric_limits<int>::max());
  // colorblob: any box the properties hold; the element only uses a valid one
  s.box.hue_min = in.IntIn(0, 179);
  s.box.hue_max = in.IntIn(0, 179);
  s.box.sat_min = in.IntIn(0, 255);
  s.box.sat_max = in.IntIn(0, 255);
  s.box.val_min = in.IntIn(0, 255);
  s.box.val_max = in.IntIn(0, 255);
  if (!s.box.valid())
    s.box = PresetBox(ColorPreset(in.Byte() % int(ColorPreset::kCustom)));
  // Gray world changes the gains, so the 128 KiB colour table is rebuilt, nearly every frame:
  // a quarter of the inputs is enough to cover it and keeps the fuzzer fast.
  s.white_balance = in.Byte() % 4 == 0 ? WhiteBalance::kGrayWorld : WhiteBalance::kNone;
  s.white_balance_strength = in.DoubleIn(0.0, 1.0);
  s.blobs.open_size = in.IntIn(0, 31);
  s.blobs.close_size = in.IntIn(0, 31);
  s.blobs.min_area = in.DoubleIn(0.0, 1.0);
  s.blobs.max_area = in.DoubleIn(0.0, 1.0);
  if (s.blobs.min_area > s.blobs.max_area)
    std::swap(s.blobs.min_area, s.blobs.max_area);
  s.blobs.min_fill = in.DoubleIn(0.0, 1.0);
  s.blobs.max_blobs = in.IntIn(0, 16);
  // the calibrate action: any region with a positive size, on one frame
  s.calibration.percentile = in.DoubleIn(0.0, 0.49);
  s.calibrate_frame = in.IntIn(-1, 3);
  s.cal_x = in.Bool() ? in.IntIn(-8, kMaxWidth) : int(in.U32());
  s.cal_y = in.Bool() ? in.IntIn(-8, kMaxHeight) : int(in.U32());
  s.cal_w = in.Bool() ? in.IntIn(1, kMaxWidth) : in.IntIn(1, std::numeric_limits<int>::max());
  s.cal_h = in.Bool() ? in.IntIn(1, kMaxHeight) : in.IntIn(1, std::numeric_limits<int>::max());
  // diverfuse
  s.track.mode = FusionMode(in.Byte() % 3);
  s.track.coast_time = in.DoubleIn(0.0, 60.0);
  s.track.gate = in.DoubleIn(0.5, 20.0);
  s.track.gait_memory = in.DoubleIn(0.0, 30.0);
  s.track.confirm_hits = in.Byte() % 2 ? in.IntIn(1, 4) : in.IntIn(1, 1000);
  s.track.min_blob_area = in.DoubleIn(0.0, 1.0);
  // divercontrolsink
  for (PidGains *g : {&s.servo.yaw, &s.servo.pitch, &s.servo.surge}) {
    g->kp = in.DoubleIn(0.0, 100.0);
    g->ki = in.DoubleIn(0.0, 100.0);
    g->kd = in.DoubleIn(0.0, 100.0);
    g->max_output = in.DoubleIn(0.0, 1.0);
  }
  s.servo.dead_band = in.DoubleIn(0.0, 0.5);
  s.servo.target_size = in.DoubleIn(0.01, 1.0);
  // diveroverlay
  const uint8_t layers = in.Byte();
  s.layers = {bool(layers & 1),  bool(layers & 2),  bool(layers & 4),  bool(layers & 8),
              bool(layers & 16), bool(layers & 32), bool(layers & 64), bool(layers & 128)};
  s.line_width = in.IntIn(0, 20);
  // fouriergait's crossing stage (read last: older corpus entries keep their meaning)
  s.crossing.enabled = in.Bool();
  s.crossing.window_seconds = in.DoubleIn(0.5, 30.0);
  if (in.Bool())
    s.crossing.window_seconds =
        std::min(s.crossing.window_seconds, kMaxWindowFrames / s.gait.sample_rate);
  return s;
}

// Buffer timestamps as the elements see them (NaN: no PTS), in one of several patterns.
class Clock {
 public:
  explicit Clock(FuzzInput &in)
      : pattern_(in.Byte() % 5), rate_(in.LogIn(0.01, 1e9)), jitter_(in.DoubleIn(0.0, 0.5)) {}

  double Next(FuzzInput &in, int frame) {
    const double regular = frame / rate_;
    switch (pattern_) {
      case 0:
        return regular;
      case 1:
        return std::numeric_limits<double>::quiet_NaN();
      case 2:  // jitter, now and then a gap or a step back
        return regular +
               jitter_ * (in.DoubleIn(-1.0, 1.0) + (in.Byte() % 16 == 0 ? 50 : 0)) / rate_;
      case 3:  // anywhere a GstClockTime can be, in seconds
        return in.Byte() % 8 == 0 ? std::numeric_limits<double>::quiet_NaN()
                                  : double(in.U64() >> 1) / 1e9;
      default:  // repeated timestamps
        return (frame / 2) / rate_;
    }
  }

 private:
  int pattern_;
  double rate_, jitter_;
};

void CheckGait(const GaitResult &r, const CellGrid &grid, const GaitSelection &selection) {
  FUZZ_CHECK(int(r.score.size()) == grid.size());
  FUZZ_CHECK(int(r.candidates.size()) <= std::max(0, selection.max_candidates));
  FUZZ_CHECK(r.best_cell >= -1 && r.best_cell < grid.size());
  for (float v : r.score)
    FUZZ_CHECK(v >= 0.0f && v <= 1.0f);
  for (const GaitCandidate &c : r.candidates) {
    FUZZ_CHECK(c.score >= selection.threshold && c.score <= 1.0);
    FUZZ_CHECK(std::isfinite(c.frequency) && c.frequency >= 0.0);
    FUZZ_CHECK(std::isfinite(c.energy) && c.energy >= 0.0);
    FUZZ_CHECK(c.column >= 0 && c.column < grid.columns() && c.row >= 0 && c.row < grid.rows());
    FUZZ_CHECK(!c.box.empty());
  }
  FUZZ_CHECK(r.best_spectrum.size() == r.spectrum_frequency.size());
  for (double a : r.best_spectrum)
    FUZZ_CHECK(std::isfinite(a) && a >= 0.0);
}

void CheckBlobs(const std::vector<Blob> &blobs, int width, int height, const BlobParams &p) {
  FUZZ_CHECK(int(blobs.size()) <= std::max(0, p.max_blobs));
  for (size_t i = 0; i < blobs.size(); ++i) {
    const Blob &b = blobs[i];
    FUZZ_CHECK(b.width > 0 && b.height > 0 && b.area > 0);
    FUZZ_CHECK(b.x >= 0 && b.y >= 0 && b.x + b.width <= width && b.y + b.height <= height);
    FUZZ_CHECK(b.cx >= b.x && b.cx <= b.x + b.width && b.cy >= b.y && b.cy <= b.y + b.height);
    FUZZ_CHECK(b.fill > 0.0 && b.fill <= 1.0);
    if (i > 0)
      FUZZ_CHECK(blobs[i - 1].area >= b.area);
  }
}

void CheckTrack(const TrackOutput &o) {
  FUZZ_CHECK(o.confidence >= 0.0 && o.confidence <= 1.0);
  FUZZ_CHECK(std::isfinite(o.cx) && std::isfinite(o.cy));
  FUZZ_CHECK(std::isfinite(o.vx) && std::isfinite(o.vy));
  if (o.valid())
    FUZZ_CHECK(o.id > 0);
}

// Commands are whole steps of kCommandStep (1e-4), which binary doubles hold only to ~1e-17.
void CheckCommand(const ServoCommand &c, const ServoConfig &config) {
  constexpr double kRounding = 1e-12;
  FUZZ_CHECK(std::fabs(c.yaw) <= config.yaw.max_output + kRounding);
  FUZZ_CHECK(std::fabs(c.pitch) <= config.pitch.max_output + kRounding);
  FUZZ_CHECK(std::fabs(c.surge) <= config.surge.max_output + kRounding);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  FuzzInput in(data, size);
  const Settings s = ReadSettings(in);
  Clock clock(in);
  // Mostly short runs (a window is at least 4 frames), sometimes long ones: a colour table
  // rebuild per frame makes long runs slow, and the fuzzer should try many inputs.
  const int frames = in.Byte() % 4 ? in.IntIn(1, 10) : in.IntIn(1, kMaxFrames);
  // A patch whose brightness oscillates: what makes the gait detector find something.
  const int patch_x = in.IntIn(-4, kMaxWidth), patch_y = in.IntIn(-4, kMaxHeight);
  const int patch_w = in.IntIn(0, kMaxWidth), patch_h = in.IntIn(0, kMaxHeight);
  const int amplitude = in.IntIn(0, 255), period = in.IntIn(1, 32);
  fuzz::FuzzFrame frame(in, kMaxWidth, kMaxHeight);
  const int w = frame.width(), h = frame.height();

  FourierTracker gait;
  const bool gait_configured = gait.Configure(w, h, s.layout, s.gait, s.crossing);
  FrameRateEstimator rate;
  ColorSegmenter segmenter;
  segmenter.Configure(w, h);
  BlobExtractor extractor;
  DiverTracker tracker;
  ServoController servo;
  HsvBox box = s.box;
  std::vector<Blob> blobs;
  std::vector<Hsv> samples;
  std::vector<GaitEvidence> gait_evidence;
  std::vector<BlobEvidence> blob_evidence;
  std::vector<float> spectrum;
  OverlayScene scene;
  int delta_before = 0;

  for (int k = 0; k < frames; ++k) {
    const int delta = int(std::lround(amplitude * std::sin(2 * M_PI * k / period)));
    frame.Modulate(patch_x, patch_y, patch_w, patch_h, delta - delta_before);
    delta_before = delta;
    const double t = clock.Next(in, k);
    rate.Add(t);
    FUZZ_CHECK(rate.rate() >= 0.0 && std::isfinite(rate.rate()));

    // fouriergait
    gait_evidence.clear();
    bool analysed = false;
    if (gait_configured && gait.Process(frame.Luma(), t, s.selection)) {
      analysed = true;
      CheckGait(gait.result(), gait.grid(), s.selection);
      for (const GaitCandidate &c : gait.candidates())
        gait_evidence.push_back({c.box, c.score});
    }

    // colorblob
    blob_evidence.clear();
    blobs.clear();
    if (frame.has_color()) {
      const ColorSource src = frame.Color();
      FUZZ_CHECK(src.valid());
      segmenter.UpdateWhiteBalance(src, s.white_balance, s.white_balance_strength);
      if (k == s.calibrate_frame) {
        samples.clear();
        segmenter.SampleRegion(src, s.cal_x, s.cal_y, s.cal_w, s.cal_h, &samples);
        HsvBox learnt;
        if (LearnHsvBox(samples, s.calibration, &learnt)) {
          FUZZ_CHECK(learnt.valid());
          box = learnt;
        }
      }
      segmenter.Classify(src, box);
      FUZZ_CHECK(segmenter.mask().rows == BlockRows(h) && segmenter.mask().cols == BlockColumns(w));
      extractor.Extract(segmenter.mask(), src, s.blobs, &blobs);
      CheckBlobs(blobs, w, h, s.blobs);
      for (const Blob &b : blobs)
        blob_evidence.push_back({{b.x, b.y, b.width, b.height}, b.cx, b.cy, double(b.area)});
    }

    // diverfuse: the PTS when there is one, else frames at a nominal rate
    FrameEvidence evidence;
    evidence.time = std::isfinite(t) ? t : k / 30.0;
    evidence.width = w;
    evidence.height = h;
    evidence.gait_analysed = analysed;
    evidence.gait = gait_evidence.data();
    evidence.gait_count = int(gait_evidence.size());
    evidence.blobs_analysed = frame.has_color();
    evidence.blobs = blob_evidence.data();
    evidence.blob_count = int(blob_evidence.size());
    const TrackOutput &track = tracker.Update(evidence, s.track);
    CheckTrack(track);

    // divercontrolsink
    if (track.valid()) {
      const ServoTarget target{
          track.cx, track.cy, double(track.box.width), double(track.box.height), w, h};
      CheckCommand(servo.Update(target, t, s.servo), s.servo);
    } else {
      FUZZ_CHECK(!servo.Neutral().valid);
    }

    // diveroverlay
    if (!frame.has_color())
      continue;
    scene.Clear();
    scene.track.present = true;
    scene.track.box = track.box;
    scene.track.cx = track.cx;
    scene.track.cy = track.cy;
    scene.track.confidence = track.confidence;
    scene.track.id = track.id;
    scene.track.state = track.state == TrackState::kCoasting ? "coasting" : "tracking";
    for (const GaitEvidence &g : gait_evidence)
      scene.gait.push_back({g.box, g.score, 1.0});
    for (const Blob &b : blobs) {
      scene.blobs.push_back({b.x, b.y, b.width, b.height});
      scene.blob_centroids.emplace_back(b.cx, b.cy);
    }
    if (analysed) {
      const CellGrid &g = gait.grid();
      scene.grid_columns = g.columns();
      scene.grid_rows = g.rows();
      scene.grid_origin_x = g.origin_x();
      scene.grid_origin_y = g.origin_y();
      scene.grid_step_x = g.step_x();
      scene.grid_step_y = g.step_y();
      scene.grid_cell_width = g.cell_width();
      scene.grid_cell_height = g.cell_height();
      scene.grid_scores = gait.result().score.data();
      const GaitResult &r = gait.result();
      spectrum.assign(r.best_spectrum.begin(), r.best_spectrum.end());
      scene.spectrum = spectrum.data();
      scene.spectrum_bins = int(spectrum.size());
      scene.spectrum_bin_hz = r.spectrum_frequency.size() > 1 ? r.spectrum_frequency[1] : 0.0;
    }
    scene.mask = segmenter.mask().data;
    scene.mask_width = segmenter.mask().cols;
    scene.mask_height = segmenter.mask().rows;
    scene.mask_stride = long(segmenter.mask().step);
    scene.truth_present = true;
    scene.truth_visible = true;
    scene.truth_diver = track.box;
    scene.truth_fins =
        blobs.empty() ? Box{} : Box{blobs[0].x, blobs[0].y, blobs[0].width, blobs[0].height};
    Canvas canvas(frame.Canvas());
    PaintOverlay(canvas, scene, s.layers, s.line_width);
  }
  return 0;
}
