#include "gait/crossing/crossing_detector.h"

#include <algorithm>
#include <cmath>

namespace divertrack {

namespace {

// Frames a silhouette may go unseen (merged with snow, lost in a turn) before it is dropped.
constexpr double kMaxMissSeconds = 0.2;
// Grid step of the frequency search, Hz: a 3 s window resolves about 0.3 Hz, and the best
// grid point is refined by a parabola.
constexpr double kSearchStep = 0.1;
// Degree of the polynomial trend removed from the outline's height over the window: a 3 s
// window then keeps what changes faster than about 0.5 Hz.
constexpr int kTrendDegree = 3;
// Outline samples per second at least: at 15 Hz the beat's harmonics fold back and the
// side-on diver was found on half as many frames (divertestsrc lateral, seed 2).
constexpr double kMinOutlineRate = 24.0;
// Window lengths in frames: fewer cannot hold a beat, more only cost memory.
constexpr double kMinWindow = 8, kMaxWindow = 4096;
// The score is the beat's power against the rest of the outline's changes, as a presence:
// a beat this strong relative to the rest scores one half.
constexpr double kHalfScoreRatio = 0.25;

// x -= <x, q> q: removes x's component along the unit vector q.
void ProjectOut(double *x, const double *q, int n) {
  double dot = 0.0;
  for (int k = 0; k < n; ++k)
    dot += x[k] * q[k];
  for (int k = 0; k < n; ++k)
    x[k] -= dot * q[k];
}

}  // namespace

CrossingDetector::CrossingDetector(int frame_width, int frame_height, double sample_rate,
                                   double min_frequency, double max_frequency,
                                   const CrossingParams &params)
    : frame_width_(frame_width), params_(params) {
  if (!params.enabled || !(sample_rate > 0.0) || !(params.window_seconds > 0.0))
    return;
  // The outline is sampled at kMinOutlineRate or more: every frame of 30 fps video, every
  // second or more of faster video (the stage reads every pixel; the beat is a few Hz).
  stride_ = static_cast<int>(std::clamp(sample_rate / kMinOutlineRate, 1.0, 1e6));
  sample_rate /= stride_;
  sample_rate_ = sample_rate;
  // As long as GaitDetector's longest window at most: longer only costs memory.
  const double frames = params.window_seconds * sample_rate;
  if (!(frames >= kMinWindow && frames <= kMaxWindow))
    return;
  extractor_ = SilhouetteExtractor(frame_width, frame_height);
  if (extractor_.empty())
    return;
  const int window = static_cast<int>(std::lround(frames));
  window_ = window;
  search_.sample_rate = sample_rate;
  // Seen side-on, both legs reach out twice per kick: the outline beats at twice the kick.
  search_.min_hz = 2.0 * min_frequency;
  search_.max_hz = max_frequency;
  search_.step_hz = kSearchStep;
  const int misses = std::max(1, static_cast<int>(std::lround(kMaxMissSeconds * sample_rate)));
  tracks_ = SilhouetteTracks(window_, misses, 2 * extractor_.block());
  fit_ = SinusoidFit(window_);
  weights_.assign(window_, 1.0);
  // Orthonormal polynomials up to kTrendDegree (Gram-Schmidt on powers of the centred time):
  // the first two are the line an edge travels along; all of them are the outline's slow
  // changes (a diver nearing, turning), removed before its beat is fitted.
  basis_.assign(static_cast<size_t>(kTrendDegree + 1) * window_, 0.0);
  const double mid = 0.5 * (window_ - 1);
  for (int d = 0; d <= kTrendDegree; ++d) {
    double *q = &basis_[static_cast<size_t>(d) * window_];
    for (int k = 0; k < window_; ++k)
      q[k] = std::pow((k - mid) / std::max(mid, 1.0), d);
    for (int e = 0; e < d; ++e)
      ProjectOut(q, &basis_[static_cast<size_t>(e) * window_], window_);
    double norm = 0.0;
    for (int k = 0; k < window_; ++k)
      norm += q[k] * q[k];
    norm = std::sqrt(norm);
    for (int k = 0; k < window_; ++k)
      q[k] /= norm;
  }
  residual_.assign(window_, 0.0);
  swimmers_.reserve(SilhouetteTracks::kMaxTracks);
}

void CrossingDetector::Reset() {
  tracks_.Reset();
  frames_ = 0;
  swimmers_.clear();
}

void CrossingDetector::Push(const LumaSource &frame) {
  if (empty() || frames_++ % stride_ != 0)
    return;
  tracks_.Update(extractor_.Extract(frame));
}

CrossingDetector::Line CrossingDetector::FitLine(const double *x) const {
  // basis_ is orthonormal: the coefficients are dot products.
  const double *q0 = basis_.data(), *q1 = basis_.data() + window_;
  double c0 = 0.0, c1 = 0.0;
  for (int k = 0; k < window_; ++k) {
    c0 += x[k] * q0[k];
    c1 += x[k] * q1[k];
  }
  Line line;
  for (int k = 0; k < window_; ++k) {
    const double d = x[k] - c0 * q0[k] - c1 * q1[k];
    line.rms += d * d;
  }
  line.rms = std::sqrt(line.rms / window_);
  line.slope = c1 * (q1[1] - q1[0]) * sample_rate_;
  return line;
}

CrossingDetector::Edges CrossingDetector::FitEdges(const SilhouetteTrack &t) const {
  return {FitLine(t.History(t.left)), FitLine(t.History(t.right)),
          static_cast<double>(std::max(1, t.box.height))};
}

bool CrossingDetector::Coherent(const Edges &e) {
  // A plant splitting from its neighbours, or caustics, jump by more than their height; a
  // diver's trailing edge carries the fins and swings by up to the outline's height.
  return e.left.rms <= e.height && e.right.rms <= e.height;
}

bool CrossingDetector::Travels(const Edges &e) const {
  // Both edges must move the same way: a rock that a passing fish merges with, or a
  // silhouette cut by the frame border, moves by one edge. The leading edge (a head) must
  // move steadily.
  const double min_speed = params_.min_speed * frame_width_;
  if (e.left.slope * e.right.slope <= 0.0 || std::fabs(e.left.slope) < min_speed ||
      std::fabs(e.right.slope) < min_speed)
    return false;
  const Line &leading = e.left.slope < 0.0 ? e.left : e.right;
  return leading.rms <= params_.max_wobble * e.height && Coherent(e);
}

void CrossingDetector::Update() {
  swimmers_.clear();
  if (empty())
    return;
  for (SilhouetteTrack &t : tracks_.mutable_tracks()) {
    if (!t.active || t.misses > 0 || t.samples < window_)
      continue;
    // A swimmer seen side-on is longer along its travel than it is tall (caustics and rocks
    // need not be) and, to be worth following, not a speck (a fish). Once seen crossing, a
    // silhouette stays a swimmer while its outline beats and its edges stay coherent, so that
    // it is not dropped while it turns (a plant never crossed; a rock the camera carried past
    // for a moment turns into a plant's flickering outline, which is not coherent).
    const Edges edges = FitEdges(t);
    const bool crossing = t.box.width > t.box.height &&
                          t.box.width >= params_.min_width * frame_width_ && Travels(edges);
    if (!crossing && !(t.swimmer && Coherent(edges)))
      continue;
    const double *h = t.History(t.spread);
    std::copy(h, h + window_, residual_.begin());
    for (int d = 0; d <= kTrendDegree; ++d)
      ProjectOut(residual_.data(), &basis_[static_cast<size_t>(d) * window_], window_);
    double total = 0.0;
    for (int k = 0; k < window_; ++k)
      total += residual_[k] * residual_[k];
    if (!(total > 1e-9))
      continue;
    double explained = 0.0;
    const double frequency = fit_.BestFrequency(residual_.data(), weights_.data(), basis_.data(),
                                                kTrendDegree + 1, search_, &explained);
    const double share = std::min(explained / total, 1.0 - 1e-9);
    if (share < params_.min_share)
      continue;
    t.swimmer = true;
    const double ratio = share / (1.0 - share);
    const double score = ratio / (ratio + kHalfScoreRatio);
    GaitCandidate c;
    c.box = t.box;
    c.score = score;
    c.frequency = frequency;
    c.energy = explained / window_;
    c.kind = GaitKind::kCrossing;
    swimmers_.push_back(c);
  }
}

void CrossingDetector::Detect(const CellGrid &grid, std::vector<GaitCandidate> *candidates) const {
  for (GaitCandidate c : swimmers_) {
    if (!grid.empty()) {
      const double cx = c.box.cx() - grid.origin_x() - 0.5 * grid.cell_width();
      const double cy = c.box.cy() - grid.origin_y() - 0.5 * grid.cell_height();
      c.column = std::clamp(static_cast<int>(std::lround(cx / std::max(1, grid.step_x()))), 0,
                            grid.columns() - 1);
      c.row = std::clamp(static_cast<int>(std::lround(cy / std::max(1, grid.step_y()))), 0,
                         grid.rows() - 1);
    }
    candidates->push_back(c);
  }
}

}  // namespace divertrack
