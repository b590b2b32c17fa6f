// Silhouettes followed from frame to frame, each with the recent history of its left and right
// edges and its outline height: what the crossing detector reads a swimmer's kick from.
#pragma once

#include <cstdint>
#include <vector>

#include "common/box.h"
#include "gait/crossing/silhouette_extractor.h"

namespace divertrack {

struct SilhouetteTrack {
  bool active = false;
  bool swimmer = false;  // set by its reader (CrossingDetector); cleared when the slot restarts
  Box box;               // the latest silhouette's
  int misses = 0;        // frames since it was last seen
  int64_t samples = 0;   // frames in its history (held ones included)
  int write = 0;
  // Mirrored rings (each sample at i and i + window): the last `window` samples, oldest first,
  // are contiguous at [write, write + window).
  std::vector<double> left, right, spread;  // frame pixels

  const double *History(const std::vector<double> &ring) const { return ring.data() + write; }
};

class SilhouetteTracks {
 public:
  // Most silhouettes followed at once; the largest untracked ones get the free slots.
  static constexpr int kMaxTracks = 48;

  SilhouetteTracks() = default;
  // `window` samples of history; a track is dropped after `max_misses` frames unseen and
  // may be matched to a silhouette up to `margin` pixels outside its last box.
  SilhouetteTracks(int window, int max_misses, int margin);

  int window() const { return window_; }
  void Reset();
  // Matches each track to the unclaimed silhouette overlapping its box (grown by the margin)
  // the most, holds the last sample of the unmatched, and starts tracks for what is left.
  // Allocates nothing.
  void Update(const std::vector<Silhouette> &silhouettes);
  const std::vector<SilhouetteTrack> &tracks() const { return tracks_; }
  std::vector<SilhouetteTrack> &mutable_tracks() { return tracks_; }

 private:
  void Append(SilhouetteTrack &t, double left, double right, double spread);

  int window_ = 0, max_misses_ = 0, margin_ = 0;
  std::vector<SilhouetteTrack> tracks_;  // kMaxTracks slots
  std::vector<char> claimed_;            // per silhouette of the current frame
};

}  // namespace divertrack
