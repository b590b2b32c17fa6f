// How much each colour blob changes shape over time. A kicking fin swings through the view
// and its apparent area changes by tens of percent every half kick; a sponge, a rock or a
// float of the fin colour keeps its size, even when the camera moves. The paper suggests
// using the gait to pick "the blob with the proper frequency characteristics"; this is the
// blob's own side of that. A fish of the fin colour changes shape as it beats its tail too,
// but it darts: it travels many of its own lengths a second, where fins oscillate about a
// body that swims at most a few fin lengths a second.
#pragma once

#include <vector>

#include "fusion/evidence.h"

namespace divertrack {

class BlobDynamics {
 public:
  BlobDynamics();
  void Reset();
  // Matches this frame's blobs to those seen before and writes, per blob, its liveliness:
  // 0 for a blob whose area has held steady for the last fraction of a second (and for a
  // blob just seen) or that travels faster than a swimmer's fins, 1 for one that varies
  // like a fin; and its smoothed speed, pixels per second. Allocates nothing once warm.
  void Update(const BlobEvidence *blobs, int count, double time, double frame_diagonal,
              std::vector<double> *liveliness, std::vector<double> *speed);

 private:
  struct Track {
    double cx = 0, cy = 0, time = 0;
    double mean = 0, variance = 0;  // of log(area), exponentially weighted
    double vx = 0, vy = 0;          // velocity, pixels per second, exponentially weighted
  };
  std::vector<Track> tracks_, next_;
  std::vector<char> taken_;
};

}  // namespace divertrack
