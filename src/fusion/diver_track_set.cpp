#include "fusion/diver_track_set.h"

#include <algorithm>

namespace divertrack {

void DiverTrackSet::Reset() {
  // local_id stays: a tracker's ids only go up, and after a reset its output still carries
  // the last one until it starts a new track.
  for (Slot &s : slots_)
    s.tracker.Reset();
  for (size_t k = 0; k < outputs_.size(); ++k)
    outputs_[k] = slots_[k].tracker.output();
  others_.clear();
}

bool DiverTrackSet::OnTrack(size_t k, double x, double y) const {
  const TrackOutput &o = outputs_[k];
  return o.valid() && o.box.Grown(0.5).Contains(x, y);
}

FrameEvidence DiverTrackSet::EvidenceFor(size_t k, const FrameEvidence &f) {
  auto claimed = [&](double x, double y) {
    for (size_t j = 0; j < outputs_.size(); ++j)
      if (j != k && OnTrack(j, x, y))
        return true;
    return false;
  };
  FrameEvidence e = f;
  gait_.clear();
  for (int i = 0; i < f.gait_count; ++i)
    if (!claimed(f.gait[i].box.cx(), f.gait[i].box.cy()))
      gait_.push_back(f.gait[i]);
  blobs_.clear();
  for (int i = 0; i < f.blob_count; ++i)
    if (!claimed(f.blobs[i].cx, f.blobs[i].cy))
      blobs_.push_back(f.blobs[i]);
  e.gait = gait_.data();
  e.gait_count = int(gait_.size());
  e.blobs = blobs_.data();
  e.blob_count = int(blobs_.size());
  return e;
}

void DiverTrackSet::Update(const FrameEvidence &f, const DiverTrackerParams &p, int max_divers) {
  const size_t n = size_t(std::clamp(max_divers, 1, kMaxDivers));
  if (slots_.size() != n) {  // fewer slots: the dropped divers' tracks end
    slots_.resize(n);
    outputs_.resize(n);
  }
  // Slots run in order, each against the earlier slots' outputs of this frame and the later
  // ones' of the last: two never start on one diver in the same frame, and the lower slot (the
  // diver acquired first) has the first claim.
  for (size_t k = 0; k < n; ++k) {
    Slot &s = slots_[k];
    const TrackOutput &o = n == 1 ? s.tracker.Update(f, p) : s.tracker.Update(EvidenceFor(k, f), p);
    TrackOutput out = o;
    if (o.id > s.local_id) {  // the tracker started a new track
      s.local_id = o.id;
      s.id = next_id_++;
    }
    out.id = o.id != 0 ? s.id : 0;
    outputs_[k] = out;
  }
  others_.clear();
  for (size_t k = 1; k < n; ++k)
    if (outputs_[k].valid())
      others_.push_back(outputs_[k]);
}

}  // namespace divertrack
