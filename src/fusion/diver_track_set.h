// One track per diver (issue 17: a buddy pair). Up to max_divers DiverTrackers run side by
// side; each sees the frame's evidence less what lies on the other divers' tracks, so a
// tracker keeps its own diver and a new track never starts on a diver another tracker holds.
// When two divers pass close, the evidence both could claim is neither's, and both coast
// through the crossing on their own motion rather than trade divers. Slot 0 is the diver
// acquired first, and stays first (the followed one) through its losses and re-acquisitions;
// ids are unique across the slots.
#pragma once

#include <vector>

#include "common/diver_frame.h"
#include "fusion/diver_tracker.h"
#include "fusion/evidence.h"

namespace divertrack {

class DiverTrackSet {
 public:
  static constexpr int kMaxDivers = 8;

  void Reset();  // every tracker forgets (flush, discontinuity); ids go on counting
  // Updates every slot with this frame; max_divers (1..kMaxDivers) slots run.
  void Update(const FrameEvidence &frame, const DiverTrackerParams &params, int max_divers);
  // Slot 0's output (the followed diver, whatever its state).
  const TrackOutput &primary() const { return outputs_.front(); }
  // The other slots' outputs that are tracking or coasting, in slot order.
  const std::vector<TrackOutput> &others() const { return others_; }

 private:
  struct Slot {
    DiverTracker tracker;
    unsigned local_id = 0;  // the tracker's own id of its current track
    unsigned id = 0;        // the set's id for it
  };
  // Whether (x, y) lies on slot k's diver as last seen (its box grown by half).
  bool OnTrack(size_t k, double x, double y) const;
  // This frame's evidence for slot k: what no other slot's diver holds.
  FrameEvidence EvidenceFor(size_t k, const FrameEvidence &f);

  std::vector<Slot> slots_ = std::vector<Slot>(1);
  std::vector<TrackOutput> outputs_ = std::vector<TrackOutput>(1);
  std::vector<TrackOutput> others_;
  std::vector<GaitEvidence> gait_;
  std::vector<BlobEvidence> blobs_;
  unsigned next_id_ = 1;
};

}  // namespace divertrack
