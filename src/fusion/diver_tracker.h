// Fuses gait and colour evidence into one diver track over time (paper, Sec. III-B and V):
// regions both trackers agree on win; gait evidence weights the colour blobs; colour keeps
// the diver while the kicking pauses; a swimmer crossing the view starts a track alone where
// colour sees nothing; a constant-velocity filter with gating keeps one stray candidate
// from moving the track; where the cues rarely agree in the stream (CueAgreement), their
// meeting is taken for a coincidence and starts no track; a blob that passes through a kick
// cell within one period of its kick (a cruising fish) is not what kicked there.
#pragma once

#include <vector>

#include "common/box.h"
#include "common/diver_frame.h"
#include "fusion/blob_dynamics.h"
#include "fusion/cue_agreement.h"
#include "fusion/evidence.h"
#include "fusion/track_filter.h"

namespace divertrack {

enum class FusionMode { kFused, kGaitOnly, kColorOnly };

struct DiverTrackerParams {
  FusionMode mode = FusionMode::kFused;
  double coast_time = 2.0;        // seconds a track survives without evidence
  double gate = 4.0;              // association gate, in standard deviations of the prediction
  double gait_memory = 1.0;       // seconds a gait detection keeps weighting the blobs
  int confirm_hits = 3;           // consistent detections that start a track
  double min_blob_area = 0.0005;  // fraction of the frame: blobs below weigh nothing
};

class DiverTracker {
 public:
  DiverTracker();
  void Reset();  // forgets the track and the evidence (flush, discontinuity)
  const TrackOutput &Update(const FrameEvidence &frame, const DiverTrackerParams &params);
  const TrackOutput &output() const { return out_; }

 private:
  struct Measurement {
    double cx, cy, w, h;
    double strength;  // 0..1: how much this measurement says "diver here"
    TrackSource source;
    bool can_start;         // may start a track (in fused mode one cue alone does not, but for a
                            // crossing swimmer where colour sees nothing)
    double min_span = 0.0;  // seconds it must have been seen for before it starts one
  };
  struct RememberedGait {
    GaitEvidence gait;
    double time;
  };
  struct Tentative {
    bool active = false;
    double cx = 0, cy = 0, w = 0, h = 0, first_time = 0, last_time = 0, strength = 0;
    int hits = 0;
    TrackSource source = TrackSource::kFused;
  };

  void Remember(const FrameEvidence &f, const DiverTrackerParams &p);
  // Counts this frame into agreement_: whether gait evidence among the strongest holds a blob
  // that counts (from holds_colour_, once BuildMeasurements has filled it). sees_colour: the
  // frame has a blob that counts at all.
  void MeasureAgreement(const FrameEvidence &f, bool sees_colour);
  void BuildMeasurements(const FrameEvidence &f, const DiverTrackerParams &p);
  // Whether a swimmer's silhouette (a remembered crossing) is seen, and none holds the
  // track's predicted centre: a coast there would steer off the swimmer.
  bool SwimmerSeenElsewhere() const;
  // Whether another measurement of m's kind, beyond one diver's reach, is nearly as strong.
  bool Ambiguous(const Measurement &m, const FrameEvidence &f) const;
  // Feeds the tentative (a not yet confirmed track): true when it is confirmed, after
  // hits_needed hits and the measurement's min_span.
  bool Nominate(Tentative &t, const Measurement &m, double time, double reach, int hits_needed);
  void StartTrack(const Tentative &t, const FrameEvidence &f);
  void Publish(const FrameEvidence &f);

  // The latest analysed frame's gait candidates, at most kMaxRememberedGaits (the best first).
  static constexpr int kMaxRememberedGaits = 32;
  std::vector<RememberedGait> memory_;
  std::vector<Measurement> measurements_;
  std::vector<double> support_, quality_;  // per blob: gait support, size quality
  std::vector<int> cluster_;               // per blob: the fused measurement it joined
  std::vector<double> liveliness_;         // per blob: how fin-like its area changes are
  std::vector<double> speed_;              // per blob: smoothed speed, pixels per second
  // Per memory_ entry, in fused mode: its region, grown by a quarter, holds a blob that counts.
  std::vector<char> holds_colour_;
  BlobDynamics dynamics_;
  CueAgreement agreement_;  // how often the cues agree in this stream (fused mode)
  TrackFilter filter_;
  bool have_track_ = false, ever_tracked_ = false;
  bool ambiguous_ = false;  // the track's last hit was ambiguous: no output until one is not
  double last_time_ = 0.0, last_hit_time_ = 0.0;
  double last_primary_time_ = -1e9;  // last hit by evidence that may start a track
  double primary_support_ = 0.0;     // smoothed strength of those hits
  Tentative tentative_;              // a candidate track while searching
  Tentative challenger_;             // a better-supported candidate elsewhere while tracking
  unsigned next_id_ = 1;
  TrackOutput out_;
};

}  // namespace divertrack
