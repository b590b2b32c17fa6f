#include "fusion/blob_dynamics.h"

#include <algorithm>
#include <cmath>

namespace divertrack {

namespace {

// A blob is followed from frame to frame if it is within this fraction of the frame
// diagonal of where it was (a fin moves well under that in a frame at 10 fps or more).
constexpr double kReach = 0.06;
// Its area statistics forget with this time constant, seconds: about one kick.
constexpr double kMemory = 0.6;
// Standard deviation of log(area) of a kicking fin (its area swings by +-30% or more). A
// newly seen blob starts at none: it has to show its changes before it counts as a fin,
// or a sponge appearing beside a swaying plant would start a track before it is watched.
constexpr double kFinSpread = 0.2;
// What a rigid blob shows from pixels flickering across the colour thresholds: no credit.
constexpr double kRigidSpread = 0.08;
// A diver swims at most about 1.5 m/s and a fin is 0.3-0.6 m long, so a fin's smoothed
// velocity stays under about 4 of its own lengths a second (the public clips' fins: 1.2 at
// the 95th percentile); a darting fish of 0.1-0.3 m at 2-5 m/s makes 10 or more.
constexpr double kMaxLengthsPerSecond = 4.0;
// Tracks not seen for this long are dropped.
constexpr double kForget = 0.5;
constexpr size_t kMaxTracks = 64;

}  // namespace

BlobDynamics::BlobDynamics() {
  tracks_.reserve(kMaxTracks);
  next_.reserve(kMaxTracks);
  taken_.reserve(kMaxTracks);
}

void BlobDynamics::Reset() {
  tracks_.clear();
}

void BlobDynamics::Update(const BlobEvidence *blobs, int count, double time, double frame_diagonal,
                          std::vector<double> *liveliness, std::vector<double> *speed) {
  liveliness->assign(count, 0.0);
  speed->assign(count, 0.0);
  taken_.assign(tracks_.size(), 0);
  next_.clear();
  const double reach = kReach * frame_diagonal;
  for (int b = 0; b < count; ++b) {
    const BlobEvidence &blob = blobs[b];
    const double log_area = std::log(std::max(1.0, blob.area));
    // The nearest free track within reach.
    int best = -1;
    double best_d = reach;
    for (size_t k = 0; k < tracks_.size(); ++k) {
      const double d = std::hypot(blob.cx - tracks_[k].cx, blob.cy - tracks_[k].cy);
      if (!taken_[k] && d < best_d) {
        best = int(k);
        best_d = d;
      }
    }
    Track t;
    if (best >= 0) {
      taken_[best] = 1;
      t = tracks_[best];
      const double a = 1.0 - std::exp(-std::max(1e-3, time - t.time) / kMemory);
      const double delta = log_area - t.mean;
      t.mean += a * delta;
      t.variance = (1.0 - a) * (t.variance + a * delta * delta);
      const double dt = std::max(1e-3, time - t.time);
      t.vx += a * ((blob.cx - t.cx) / dt - t.vx);
      t.vy += a * ((blob.cy - t.cy) / dt - t.vy);
    } else {
      t.mean = log_area;
      t.variance = 0.0;
      t.vx = t.vy = 0.0;
    }
    t.cx = blob.cx;
    t.cy = blob.cy;
    t.time = time;
    const double length = std::max(1, std::max(blob.box.width, blob.box.height));
    (*speed)[b] = std::hypot(t.vx, t.vy);
    const bool darting = (*speed)[b] > kMaxLengthsPerSecond * length;
    (*liveliness)[b] =
        darting ? 0.0
                : std::clamp((std::sqrt(t.variance) - kRigidSpread) / (kFinSpread - kRigidSpread),
                             0.0, 1.0);
    if (next_.size() < kMaxTracks)
      next_.push_back(t);
  }
  // Tracks not matched this frame are kept a little while (a fin edge-on disappears).
  for (size_t k = 0; k < tracks_.size() && next_.size() < kMaxTracks; ++k)
    if (!taken_[k] && time - tracks_[k].time < kForget && time >= tracks_[k].time)
      next_.push_back(tracks_[k]);
  tracks_.swap(next_);
}

}  // namespace divertrack
