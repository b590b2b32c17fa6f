#include "fusion/diver_tracker.h"

#include <algorithm>
#include <cmath>

namespace divertrack {

namespace {

// Evidence of one cue carries less weight than the two agreeing.
constexpr double kGaitOnlyWeight = 0.6;
constexpr double kColorOnlyWeight = 0.45;
// Supported blobs within this fraction of the frame diagonal of the strongest one are
// taken as one diver's fins.
constexpr double kFinClusterReach = 0.2;
// A blob without gait support joins a cluster only if its area changes at least this much
// like a fin's (0..1, see BlobDynamics).
constexpr double kMinJoinLiveliness = 0.25;
// Fused evidence weaker than this never starts a track (a weak kick score meeting a small
// blob is a coincidence: a fish's tail, a flickering speck); it may still keep one alive.
constexpr double kMinFusedStartStrength = 0.4;
// A track hands over to a rival outside its gate when it has had no evidence of the kind
// that starts tracks for this long, or when the rival is this much stronger than the
// track's own recent support (both for twice confirm-hits frames).
constexpr double kHandOverTime = 1.0;
constexpr double kHandOverMargin = 1.3;
// In fused mode a crossing swimmer starts a track without colour only once it has been seen
// for this long, seconds: a diver's crossing lasts seconds, while the outline of a rock the
// camera carries along, or of a fish merging with a plant, holds for moments.
constexpr double kCrossingStartTime = 1.0;
// Confidence follows the evidence with this time constant, seconds.
constexpr double kConfidenceTime = 0.5;
// A tentative track must be hit again within this many seconds, and within this fraction
// of the frame diagonal, to keep counting.
constexpr double kTentativeTimeout = 0.6;
constexpr double kTentativeReach = 0.12;
// Between two hits of a tentative swimmer (at most kTentativeTimeout apart), its silhouette
// can change size by at most this factor in width or height: at 1 m/s from 2 m away it grows
// by under 1.5x in 0.6 s.
constexpr double kMaxSizeJump = 2.0;
// A coast stops being an output once the diver's centre is more likely outside the track's
// box around the prediction than inside it: from then on the robot would more often steer
// off the diver than onto it.
constexpr double kMinCoastInBoxProbability = 0.5;
// Below this share of agreeing frames (CueAgreement), the two cues see different things in
// this stream, and their meeting starts no track. Measured over whole streams: 0.70-0.99 on
// the diver scenes of divertestsrc and of the public footage, 0.09-0.52 where they meet by
// chance (a diver-free reef, fins the colour cannot see in murk).
constexpr double kMinCueAgreement = 0.55;
// The reject option: evidence is ambiguous when another measurement of the same kind, beyond
// one diver's reach (kFinClusterReach), is at least this strong relative to it. The cue
// then cannot tell which of them is the diver (a reef of fin-coloured coral, a kelp bed
// swaying in the kick band), and the tracker says `searching` rather than guess.
constexpr double kAmbiguityRatio = 0.8;

double Diagonal(const FrameEvidence &f) {
  return std::hypot(double(f.width), double(f.height));
}

// A fin blade is about 0.6 x 0.2 m, and two fins side by side are no longer than they are
// wide; seen from any side, foreshortened or cut by the foot pocket, one fin's or a pair's
// box is at most about 3 times as long as it is wide. A blob this much longer than wide is a
// kelp stalk, a rope or a sea whip of the fin colour.
constexpr double kMaxFinElongation = 5.0;

// 0..1: how large a blob is, saturating at a few thousandths of the frame; 0 for a blob no
// fin could make.
double BlobQuality(const BlobEvidence &blob, double frame_area, double min_fraction) {
  const double a = blob.area / std::max(1.0, frame_area);
  if (a < min_fraction)
    return 0.0;
  const double w = std::max(1, blob.box.width), h = std::max(1, blob.box.height);
  if (std::max(w, h) > kMaxFinElongation * std::min(w, h))
    return 0.0;
  return std::min(1.0, std::sqrt(a / (8.0 * min_fraction)));
}

// A cell's kick was measured where the cell is, over a kick period or more. A blob that
// travels through the cell (its smaller side and the blob's own length) within one period
// of that kick did not stay in it for the measurement: the cell saw it pass (a fish
// cruising through brightens and darkens a cell once, which reads as a slow kick), not
// oscillate. Fins kick about a body and stay in the cell while they do. A crossing
// swimmer's silhouette is followed as it travels: exempt.
bool PassesThrough(const GaitEvidence &g, const BlobEvidence &blob, double blob_speed) {
  const double through =
      std::min(g.box.width, g.box.height) + std::max(blob.box.width, blob.box.height);
  return !g.crossing && g.frequency > 0.0 && blob_speed > g.frequency * through;
}

bool InFrame(double x, double y, const FrameEvidence &f) {
  return x >= 0.0 && y >= 0.0 && x < f.width && y < f.height;
}

bool CutByEdge(const Box &b, const FrameEvidence &f) {
  return b.x <= 0 || b.y <= 0 || b.x + b.width >= f.width || b.y + b.height >= f.height;
}

}  // namespace

bool DiverTracker::SwimmerSeenElsewhere() const {
  bool elsewhere = false;
  for (const RememberedGait &g : memory_) {
    if (!g.gait.crossing)
      continue;
    if (g.gait.box.Grown(0.25).Contains(filter_.cx(), filter_.cy()))
      return false;
    elsewhere = true;
  }
  return elsewhere;
}

DiverTracker::DiverTracker() {
  memory_.reserve(kMaxRememberedGaits);
  measurements_.reserve(64);
  support_.reserve(64);
  quality_.reserve(64);
  cluster_.reserve(64);
  liveliness_.reserve(64);
  speed_.reserve(64);
  holds_colour_.reserve(kMaxRememberedGaits);
}

void DiverTracker::Reset() {
  memory_.clear();
  dynamics_.Reset();
  agreement_.Reset();  // a new scene: its cues are judged afresh
  have_track_ = false;
  tentative_ = Tentative();
  challenger_ = Tentative();
  last_primary_time_ = -1e9;
  primary_support_ = 0.0;
  out_.state = ever_tracked_ ? TrackState::kLost : TrackState::kSearching;
  out_.confidence = 0.0;
}

void DiverTracker::Remember(const FrameEvidence &f, const DiverTrackerParams &p) {
  if (f.gait_analysed) {
    memory_.clear();
    for (int i = 0; i < std::min(f.gait_count, kMaxRememberedGaits); ++i)
      memory_.push_back({f.gait[i], f.time});
  }
  memory_.erase(std::remove_if(memory_.begin(), memory_.end(),
                               [&](const RememberedGait &g) {
                                 return f.time - g.time > p.gait_memory || f.time < g.time;
                               }),
                memory_.end());
}

void DiverTracker::MeasureAgreement(const FrameEvidence &f, bool sees_colour) {
  if (!sees_colour)
    return;  // colour reported nothing: nothing to agree on
  // The strongest fresh kick cell, and the strongest that holds a blob. A swimmer's
  // silhouette holding a blob agrees too; one that holds none says nothing about the kicks.
  double top = 0.0, on_colour = 0.0;
  bool swimmer_on_colour = false;
  for (size_t k = 0; k < memory_.size(); ++k) {
    const GaitEvidence &g = memory_[k].gait;
    if (memory_[k].time != f.time)
      continue;
    if (g.crossing) {
      swimmer_on_colour = swimmer_on_colour || holds_colour_[k];
      continue;
    }
    top = std::max(top, g.score);
    if (holds_colour_[k])
      on_colour = std::max(on_colour, g.score);
  }
  if (top <= 0.0 && !swimmer_on_colour)
    return;  // gait reported nothing
  // They agree when a kick on colour is among the strongest (as the reject option counts a
  // rival nearly as strong as the best).
  agreement_.Update(f.time, swimmer_on_colour || (top > 0.0 && on_colour >= kAmbiguityRatio * top));
}

void DiverTracker::BuildMeasurements(const FrameEvidence &f, const DiverTrackerParams &p) {
  measurements_.clear();
  const double frame_area = double(f.width) * f.height;
  const int blobs = f.blobs_analysed ? f.blob_count : 0;
  const bool use_gait = p.mode != FusionMode::kColorOnly;
  const bool use_color = p.mode != FusionMode::kGaitOnly;
  const bool fusing = p.mode == FusionMode::kFused && f.blobs_analysed;

  // Gait support of each blob: the best remembered gait region (grown by a quarter) that
  // holds its centroid and that it does not pass through (PassesThrough), weighted by the
  // region's age and by how fin-like the blob's own changes are (a static sponge next to a
  // swaying plant is not the diver).
  support_.assign(blobs, 0.0);
  quality_.assign(blobs, 0.0);
  holds_colour_.assign(memory_.size(), 0);
  bool sees_colour = false;
  if (f.blobs_analysed)
    dynamics_.Update(f.blobs, blobs, f.time, Diagonal(f), &liveliness_, &speed_);
  for (int b = 0; b < blobs; ++b) {
    quality_[b] = BlobQuality(f.blobs[b], frame_area, p.min_blob_area);
    sees_colour = sees_colour || quality_[b] > 0.0;
    if (!fusing || quality_[b] <= 0.0)
      continue;
    for (size_t k = 0; k < memory_.size(); ++k) {
      const RememberedGait &g = memory_[k];
      if (!g.gait.box.Grown(0.25).Contains(f.blobs[b].cx, f.blobs[b].cy) ||
          PassesThrough(g.gait, f.blobs[b], speed_[b]))
        continue;
      holds_colour_[k] = 1;
      const double age_weight = 1.0 - (f.time - g.time) / std::max(1e-3, p.gait_memory);
      support_[b] = std::max(support_[b], g.gait.score * age_weight * liveliness_[b]);
    }
  }

  if (fusing && f.gait_analysed)
    MeasureAgreement(f, sees_colour);
  // In a stream where the cues rarely agree, their meeting is a coincidence: it keeps a
  // track but starts none (the reject option, for the stream).
  const bool coincidental = fusing && agreement_.rate() < kMinCueAgreement;

  // Fused: blobs near a gait-supported one are one diver's fins (two fins kick in
  // antiphase, so one fin alone swings the centre by half the kick); one measurement at
  // their area-weighted centroid.
  const double reach = kFinClusterReach * Diagonal(f);
  cluster_.assign(blobs, -1);
  for (;;) {
    int seed = -1;
    for (int b = 0; b < blobs; ++b)
      if (support_[b] > 0.0 && cluster_[b] < 0 &&
          (seed < 0 || support_[b] * f.blobs[b].area > support_[seed] * f.blobs[seed].area))
        seed = b;
    if (seed < 0)
      break;
    double wx = 0, wy = 0, wsum = 0, quality = 0, best_support = 0;
    Box fins;
    for (int b = 0; b < blobs; ++b) {
      // Blobs near a supported one join it even without support of their own: the gait
      // region is often centred on one fin's sweep and misses the other fin.
      if (quality_[b] <= 0.0 || (b != seed && liveliness_[b] < kMinJoinLiveliness) ||
          cluster_[b] >= 0 ||
          std::hypot(f.blobs[b].cx - f.blobs[seed].cx, f.blobs[b].cy - f.blobs[seed].cy) > reach)
        continue;
      cluster_[b] = seed;
      const BlobEvidence &blob = f.blobs[b];
      wx += blob.area * blob.cx;
      wy += blob.area * blob.cy;
      wsum += blob.area;
      quality = std::max(quality, quality_[b]);
      best_support = std::max(best_support, support_[b]);
      fins = fins.Union(blob.box);
    }
    const Box extent = fins.Grown(0.25);
    // Fins cut by the frame's edge keep a track but do not start one: a blob sliding across
    // the edge changes its area as a kicking fin does (a coral at the border of a surging
    // view), so its liveliness says nothing.
    measurements_.push_back({wx / wsum, wy / wsum, double(extent.width), double(extent.height),
                             std::min(1.0, best_support * (0.5 + 0.5 * quality)),
                             TrackSource::kFused,
                             !CutByEdge(f.blobs[seed].box, f) && !coincidental});
  }

  // Gait alone: only where no colour tracker ran (or in gait-only mode). Where colour was
  // looked for and did not agree, a kick is as likely a swaying plant or a caustic. A
  // crossing swimmer is more than a kick (a body-sized silhouette travelling steadily while
  // its outline beats), and colour often misses a side-on diver's fins, washed to the
  // water's colour at a distance (docs/lateral.md): where colour sees nothing at all, it is
  // taken alone, once it has persisted. Where colour does see something, it must agree
  // (the fused measurements above): a fin-coloured sponge inside a rock's silhouette is not
  // a diver.
  if (use_gait) {
    for (size_t k = 0; k < memory_.size(); ++k) {
      const RememberedGait &g = memory_[k];
      if (g.time != f.time || (fusing && !g.gait.crossing))
        continue;  // fresh detections only
      if (fusing && holds_colour_[k])
        continue;  // colour sees something there: it has to agree
      measurements_.push_back({g.gait.box.cx(), g.gait.box.cy(), double(g.gait.box.width),
                               double(g.gait.box.height), kGaitOnlyWeight * g.gait.score,
                               TrackSource::kGait, true, fusing ? kCrossingStartTime : 0.0});
    }
  }
  if (use_color) {
    for (int b = 0; b < blobs; ++b) {
      if (cluster_[b] >= 0 || quality_[b] <= 0.0)
        continue;
      // Colour alone is fooled by reefs: in fused mode it only keeps a track alive.
      const bool alone = p.mode == FusionMode::kColorOnly;
      const BlobEvidence &blob = f.blobs[b];
      const Box grown = blob.box.Grown(0.5);
      measurements_.push_back({blob.cx, blob.cy, double(grown.width), double(grown.height),
                               (alone ? 1.0 : kColorOnlyWeight) * quality_[b], TrackSource::kColor,
                               alone});
    }
  }
}

bool DiverTracker::Ambiguous(const Measurement &m, const FrameEvidence &f) const {
  const double reach = kFinClusterReach * Diagonal(f);
  for (const Measurement &o : measurements_)
    if (&o != &m && o.source == m.source && o.strength >= kAmbiguityRatio * m.strength &&
        std::hypot(o.cx - m.cx, o.cy - m.cy) > reach)
      return true;
  return false;
}

bool DiverTracker::Nominate(Tentative &t, const Measurement &m, double time, double reach,
                            int hits_needed) {
  // A body's silhouette grows or shrinks only as fast as the swimmer approaches: one that
  // changes size by more than kMaxSizeJump between hits is not the same object.
  const auto similar = [](double a, double b) {
    return std::max(a, b) <= kMaxSizeJump * std::max(1.0, std::min(a, b));
  };
  const bool same_size = m.source != TrackSource::kGait || (similar(m.w, t.w) && similar(m.h, t.h));
  const bool near = t.active && std::hypot(m.cx - t.cx, m.cy - t.cy) < reach &&
                    time - t.last_time < kTentativeTimeout && same_size;
  if (!near) {
    t = Tentative();
    t.active = true;
    t.hits = 0;
    t.first_time = time;
  }
  t.hits++;
  t.cx = m.cx;
  t.cy = m.cy;
  t.w = m.w;
  t.h = m.h;
  t.strength = near ? 0.5 * (t.strength + m.strength) : m.strength;
  t.source = m.source;
  t.last_time = time;
  return t.hits >= hits_needed && time - t.first_time >= m.min_span;
}

void DiverTracker::StartTrack(const Tentative &t, const FrameEvidence &f) {
  filter_.Init(t.cx, t.cy, t.w, t.h, Diagonal(f), TrackFilterParams());
  have_track_ = true;
  ambiguous_ = false;
  ever_tracked_ = true;
  last_hit_time_ = f.time;
  last_primary_time_ = f.time;
  primary_support_ = t.strength;
  out_.id = next_id_++;
  out_.source = t.source;
  out_.confidence = t.strength;
  out_.state = TrackState::kTracking;
}

const TrackOutput &DiverTracker::Update(const FrameEvidence &f, const DiverTrackerParams &p) {
  const double dt = have_track_ ? std::max(0.0, f.time - last_time_) : 0.0;
  if (have_track_ && f.time < last_time_)
    Reset();  // time went backwards
  last_time_ = f.time;
  Remember(f, p);
  BuildMeasurements(f, p);
  const double reach = kTentativeReach * Diagonal(f);

  if (!have_track_) {
    // Searching (or lost): confirm the strongest startable evidence over a few frames.
    const Measurement *best = nullptr;
    for (const Measurement &m : measurements_)
      if (m.can_start &&
          (m.source != TrackSource::kFused || m.strength >= kMinFusedStartStrength) &&
          (!best || m.strength > best->strength))
        best = &m;
    if (best && !Ambiguous(*best, f) &&
        Nominate(tentative_, *best, f.time, reach, p.confirm_hits)) {
      StartTrack(tentative_, f);
      tentative_ = Tentative();
    }
    if (!have_track_) {
      out_.state = ever_tracked_ ? TrackState::kLost : TrackState::kSearching;
      out_.confidence = 0.0;
    }
    Publish(f);
    return out_;
  }

  filter_.Predict(dt);
  // The gated measurement of the most precise kind (fused, then colour, then gait: a gait
  // cell locates the kick only to within a cell), and among those the one with the most
  // support, discounted by its distance.
  const Measurement *hit = nullptr;
  double hit_value = 0.0;
  int hit_rank = -1;
  const double gate2 = p.gate * p.gate;
  for (const Measurement &m : measurements_) {
    const double d2 = filter_.Distance2(m.cx, m.cy, m.w, m.h);
    if (d2 > gate2)
      continue;
    const int rank =
        m.source == TrackSource::kFused ? 2 : (m.source == TrackSource::kColor ? 1 : 0);
    const double value = m.strength * std::exp(-0.5 * d2 / gate2);
    if (rank > hit_rank || (rank == hit_rank && value > hit_value)) {
      hit = &m;
      hit_value = value;
      hit_rank = rank;
    }
  }
  // Evidence that could start a track (fused in fused mode) outside the gate, persisting
  // while this track has had no such support for a while or clearly less of it, means we
  // are following the wrong thing: hand over.
  const Measurement *rival = nullptr;
  for (const Measurement &m : measurements_)
    if (m.can_start && &m != hit && filter_.Distance2(m.cx, m.cy, m.w, m.h) > gate2 &&
        (!rival || m.strength > rival->strength))
      rival = &m;
  const bool unsupported = f.time - last_primary_time_ > kHandOverTime;
  if (rival && (unsupported || rival->strength > kHandOverMargin * primary_support_)) {
    if (Nominate(challenger_, *rival, f.time, reach, 2 * p.confirm_hits)) {
      StartTrack(challenger_, f);
      challenger_ = Tentative();
      Publish(f);
      return out_;
    }
  }

  const double alpha = 1.0 - std::exp(-std::max(dt, 1e-3) / kConfidenceTime);
  if (hit) {
    filter_.Update(hit->cx, hit->cy, hit->w, hit->h, dt);
    last_hit_time_ = f.time;
    if (hit->can_start) {
      last_primary_time_ = f.time;
      primary_support_ += alpha * (hit->strength - primary_support_);
    }
    // Ambiguous evidence still moves the track (the gate keeps it on the same object), but
    // is no output: the robot holds until one object stands out again.
    ambiguous_ = Ambiguous(*hit, f);
    out_.state = ambiguous_ ? TrackState::kSearching : TrackState::kTracking;
    out_.source = hit->source;
    out_.confidence += alpha * (hit->strength - out_.confidence);
  } else if (f.time - last_hit_time_ > p.coast_time) {
    have_track_ = false;
    out_.state = TrackState::kLost;
    out_.confidence = 0.0;
  } else if (ambiguous_) {
    // Coasting on from an ambiguous hit predicts a guess: still no output.
    out_.state = TrackState::kSearching;
  } else if (filter_.CentreInBoxProbability() < kMinCoastInBoxProbability ||
             SwimmerSeenElsewhere() || !InFrame(filter_.cx(), filter_.cy(), f) ||
             !InFrame(filter_.BodyCx(), filter_.BodyCy(), f)) {
    // Not an output any more (lost: the robot holds), but the prediction still gates for
    // coast-time, so the diver seen again there resumes this track at once. A prediction
    // past the frame's edge (the filter's, or the body's that a coast reports) says the
    // diver has left the view: nothing in it to steer on.
    out_.state = TrackState::kLost;
    out_.confidence = 0.0;
  } else {
    out_.state = TrackState::kCoasting;
    out_.confidence *= std::exp(-std::max(dt, 0.0) / std::max(1e-3, 0.5 * p.coast_time));
  }
  Publish(f);
  return out_;
}

void DiverTracker::Publish(const FrameEvidence &f) {
  if (!out_.valid()) {
    out_.box = Box();
    out_.vx = out_.vy = 0.0;
    return;
  }
  const bool coasting = out_.state == TrackState::kCoasting;
  out_.cx = coasting ? filter_.BodyCx() : filter_.cx();
  out_.cy = coasting ? filter_.BodyCy() : filter_.cy();
  out_.vx = coasting ? filter_.body_vx() : filter_.vx();
  out_.vy = coasting ? filter_.body_vy() : filter_.vy();
  const int w = std::max(1, int(std::lround(filter_.width())));
  const int h = std::max(1, int(std::lround(filter_.height())));
  Box b{int(std::lround(out_.cx - 0.5 * w)), int(std::lround(out_.cy - 0.5 * h)), w, h};
  // Clip to the frame; a coasting track may drift past the edge.
  const int x0 = std::clamp(b.x, 0, f.width), y0 = std::clamp(b.y, 0, f.height);
  const int x1 = std::clamp(b.x + b.width, 0, f.width),
            y1 = std::clamp(b.y + b.height, 0, f.height);
  out_.box = {x0, y0, x1 - x0, y1 - y0};
}

}  // namespace divertrack
