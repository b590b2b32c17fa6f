// libFuzzer target over the analysis chain of src/, the way the elements drive it: one frame
// of any raw format, size, row padding and pixel bytes, animated over a few dozen frames with
// any timestamps, through fouriergait's tracker (cell sampler, gait detector), colorblob's
// segmenter, calibration and blob extractor, diverfuse's tracker, divercontrolsink's servo
// controller and diveroverlay's painter, with every setting anywhere in the range its
// element's property allows (including contradictory ones the elements pass through).
// Between the stages the results travel in a GstDiverMeta through the elements' own glue
// (plugins/diverframe.h: the section writers, the meta reader, diverfuse's evidence and
// divercontrolsink's record), as in a pipeline. The outputs are checked against what the
// elements and their meta rely on.
#include <gst/gst.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "colour/blob_extractor.h"
#include "colour/color_segmenter.h"
#include "colour/hsv_calibration.h"
#include "common/frame_rate_estimator.h"
#include "control/servo_controller.h"
#include "control/track_record.h"
#include "diverframe.h"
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
    const Box &r = b.box;
    FUZZ_CHECK(r.width > 0 && r.height > 0 && b.area > 0);
    FUZZ_CHECK(r.x >= 0 && r.y >= 0 && r.x + r.width <= width && r.y + r.height <= height);
    FUZZ_CHECK(b.cx >= r.x && b.cx <= r.x + r.width && b.cy >= r.y && b.cy <= r.y + r.height);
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

// The meta carried what the analysers found (up to its capacities), kinds included, and the
// fusion was given all of it.
void CheckCarried(const DiverFrame &read, const std::vector<GaitCandidate> *gait,
                  const std::vector<Blob> *blobs, const FrameEvidence &evidence) {
  FUZZ_CHECK(read.has_gait == (gait != nullptr) && evidence.gait_analysed == read.has_gait);
  if (gait) {
    const size_t n = std::min<size_t>(gait->size(), GST_DIVER_META_MAX_GAIT_CANDIDATES);
    FUZZ_CHECK(read.gait.size() == n && size_t(evidence.gait_count) == n);
    for (size_t i = 0; i < n; ++i) {
      const GaitCandidate &c = (*gait)[i];
      FUZZ_CHECK(read.gait[i].kind == c.kind && read.gait[i].score == c.score);
      FUZZ_CHECK(evidence.gait[i].crossing == (c.kind == GaitKind::kCrossing));
      FUZZ_CHECK(read.gait[i].frequency == c.frequency &&
                 evidence.gait[i].frequency == c.frequency);
    }
  }
  FUZZ_CHECK(read.has_blobs == (blobs != nullptr) && evidence.blobs_analysed == read.has_blobs);
  if (blobs) {
    const size_t n = std::min<size_t>(blobs->size(), GST_DIVER_META_MAX_BLOBS);
    FUZZ_CHECK(read.blobs.size() == n && size_t(evidence.blob_count) == n);
    for (size_t i = 0; i < n; ++i)
      FUZZ_CHECK(read.blobs[i].box.x == (*blobs)[i].box.x &&
                 evidence.blobs[i].cx == (*blobs)[i].cx);
  }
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
  // GStreamer for the meta's types only: no registry, and crashes left to the fuzzer.
  static const bool gst_ready = [] {
    g_setenv("GST_REGISTRY_DISABLE", "yes", TRUE);
    gst_segtrap_set_enabled(FALSE);
    return gst_init_check(nullptr, nullptr, nullptr);
  }();
  FUZZ_CHECK(gst_ready);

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
  DiverFrame found;  // each analyser's section before it goes into the meta
  DiverFrame read;   // what the next element reads from the meta
  TrackRecord record;
  TrackRecordWriter writer;
  int delta_before = 0;

  for (int k = 0; k < frames; ++k) {
    const int delta = int(std::lround(amplitude * std::sin(2 * M_PI * k / period)));
    frame.Modulate(patch_x, patch_y, patch_w, patch_h, delta - delta_before);
    delta_before = delta;
    const double t = clock.Next(in, k);
    rate.Add(t);
    FUZZ_CHECK(rate.rate() >= 0.0 && std::isfinite(rate.rate()));
    GstBuffer *buffer = gst_buffer_new();
    GstDiverMeta *meta = gst_buffer_add_diver_meta(buffer);
    FUZZ_CHECK(meta);

    // fouriergait, every export on
    bool analysed = false;
    if (gait_configured && gait.Process(frame.Luma(), t, s.selection)) {
      analysed = true;
      CheckGait(gait.cells(), gait.grid(), s.selection);
      FillGaitSection(gait, true, true, &spectrum, &found);
      WriteGaitSection(meta, found);
    }

    // colorblob, with its mask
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
      FillBlobSection(blobs, &extractor.cleaned(), &found);
      WriteBlobSection(meta, found);
    }

    // diverfuse: the PTS when there is one, else frames at a nominal rate
    ReadDiverMeta(meta, &read);
    const double time = std::isfinite(t) ? t : k / 30.0;
    const FrameEvidence evidence = GatherEvidence(read, time, w, h, &gait_evidence, &blob_evidence);
    CheckCarried(read, analysed ? &gait.candidates() : nullptr,
                 frame.has_color() ? &blobs : nullptr, evidence);
    const TrackOutput &track = tracker.Update(evidence, s.track);
    CheckTrack(track);
    WriteTrack(meta, track);
    // divertestsrc's section, made up: the track's box and the largest blob's
    FrameTruth truth;
    truth.visible = true;
    truth.diver = track.box;
    truth.fins = blobs.empty() ? Box{} : blobs[0].box;
    WriteTruth(meta, truth);

    // divercontrolsink
    FillRecord(buffer, uint64_t(k), w, h, &record);
    FUZZ_CHECK(record.analysis.has_track && record.analysis.track.state == track.state);
    FUZZ_CHECK(record.has_diver() == track.valid());
    if (record.has_diver()) {
      const ServoTarget target{
          track.cx, track.cy, double(track.box.width), double(track.box.height), w, h};
      const ServoCommand command = servo.Update(target, t, s.servo);
      CheckCommand(command, s.servo);
      record.command = {command.yaw, command.pitch, command.surge, command.valid};
    } else {
      FUZZ_CHECK(!servo.Neutral().valid);
      record.command = RecordCommand();
    }
    const std::string &line = writer.Write(record);
    FUZZ_CHECK(!line.empty() && line.back() == '\n');

    // diveroverlay
    if (frame.has_color()) {
      ReadDiverMeta(meta, &read);
      Canvas canvas(frame.Canvas());
      PaintOverlay(canvas, read, s.layers, s.line_width);
    }
    gst_buffer_unref(buffer);
  }
  return 0;
}
