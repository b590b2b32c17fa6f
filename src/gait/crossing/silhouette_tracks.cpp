#include "gait/crossing/silhouette_tracks.h"

#include <algorithm>

namespace divertrack {

SilhouetteTracks::SilhouetteTracks(int window, int max_misses, int margin)
    : window_(std::max(window, 0)), max_misses_(std::max(max_misses, 0)), margin_(margin) {
  tracks_.resize(kMaxTracks);
  for (SilhouetteTrack &t : tracks_) {
    t.left.assign(2 * static_cast<size_t>(window_), 0.0);
    t.right.assign(t.left.size(), 0.0);
    t.spread.assign(t.left.size(), 0.0);
  }
}

void SilhouetteTracks::Reset() {
  for (SilhouetteTrack &t : tracks_)
    t.active = false;
}

void SilhouetteTracks::Append(SilhouetteTrack &t, double left, double right, double spread) {
  const int w = window_;
  // The slot written last is write - 1: the window ends with the newest sample.
  t.left[t.write] = t.left[t.write + w] = left;
  t.right[t.write] = t.right[t.write + w] = right;
  t.spread[t.write] = t.spread[t.write + w] = spread;
  t.write = (t.write + 1) % w;
  ++t.samples;
}

void SilhouetteTracks::Update(const std::vector<Silhouette> &silhouettes) {
  if (window_ == 0)
    return;
  const int n = std::min(static_cast<int>(silhouettes.size()), kMaxTracks * 4);
  claimed_.assign(n, 0);
  for (SilhouetteTrack &t : tracks_) {
    if (!t.active)
      continue;
    const Box reach{t.box.x - margin_, t.box.y - margin_, t.box.width + 2 * margin_,
                    t.box.height + 2 * margin_};
    int best = -1;
    long best_overlap = 0;
    for (int i = 0; i < n; ++i) {
      if (claimed_[i])
        continue;
      const Box &b = silhouettes[i].box;
      const long ox = std::min(reach.x + reach.width, b.x + b.width) - std::max(reach.x, b.x);
      const long oy = std::min(reach.y + reach.height, b.y + b.height) - std::max(reach.y, b.y);
      if (ox > 0 && oy > 0 && ox * oy > best_overlap) {
        best_overlap = ox * oy;
        best = i;
      }
    }
    if (best < 0) {
      if (++t.misses > max_misses_) {
        t.active = false;
        continue;
      }
      const int last = (t.write + window_ - 1) % window_;
      Append(t, t.left[last], t.right[last], t.spread[last]);
      continue;
    }
    claimed_[best] = 1;
    const Silhouette &s = silhouettes[best];
    t.box = s.box;
    t.misses = 0;
    Append(t, s.box.x, s.box.x + s.box.width, s.spread);
  }
  // Silhouettes come largest first, so the largest untracked ones take the free slots.
  auto slot = tracks_.begin();
  for (int i = 0; i < n; ++i) {
    if (claimed_[i])
      continue;
    slot = std::find_if(slot, tracks_.end(), [](const SilhouetteTrack &t) { return !t.active; });
    if (slot == tracks_.end())
      break;
    const Silhouette &s = silhouettes[i];
    slot->active = true;
    slot->swimmer = false;
    slot->box = s.box;
    slot->misses = 0;
    slot->samples = 0;
    slot->write = 0;
    Append(*slot, s.box.x, s.box.x + s.box.width, s.spread);
  }
}

}  // namespace divertrack
