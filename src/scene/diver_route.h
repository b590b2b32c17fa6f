// A diver's long swim through the world (issue 17): the route a vehicle has to follow. Laid out
// once from the seed as a run of legs, the way a dive goes: cruising at changing speeds, turns
// of up to 180 degrees, changes of depth, pauses (hovering, no kick) and glides (no kick,
// slowing), and turns round a boulder that hides the diver from a follower behind until it has
// rounded the corner too. The legs are integrated at 20 Hz into samples; At(t) interpolates
// them, so any time can be asked alone and the same seed gives the same route.
#pragma once

#include <cstdint>
#include <vector>

#include "scene/scene_geometry.h"

namespace divertrack {

// Where the diver is on the route at one time.
struct RoutePoint {
  Vec3 hips;             // world, m (x right, y down, z ahead of the first frame's camera)
  double heading = 0.0;  // rad from +z towards +x (0: away from the start camera), unwrapped
  double climb = 0.0;    // rad, the path's angle above the horizontal
  double speed = 0.0;    // m/s along the path
  double effort = 0.0;   // kick envelope 0..1.3: 0 hovering or gliding, ~1 cruising
};

// A rock on the floor that the route turns round: an upright ellipsoid standing on the floor.
struct RouteBoulder {
  Vec3 centre;          // on the floor (y = the floor's depth)
  double radius = 1.0;  // m, horizontal semi-axis
  double height = 2.0;  // m, vertical semi-axis (above the floor)
  double time = 0.0;    // s: when the diver starts round it
};

struct RouteLimits {
  double floor_y = 3.2;    // m: the floor's y in the world
  double surface_y = -12;  // m: the surface's y (negative: above the camera)
};

class DiverRoute {
 public:
  static constexpr double kDuration = 1200.0;  // s laid out; after that the diver hovers

  // Lays the route out from `start` heading away from the start camera (+z). The diver holds
  // station there for the first 8 s, kicking gently (a follower's time to find them).
  void Build(uint64_t seed, const Vec3 &start, const RouteLimits &limits);
  bool empty() const { return samples_.empty(); }
  RoutePoint At(double t) const;
  const std::vector<RouteBoulder> &boulders() const { return boulders_; }

 private:
  std::vector<RoutePoint> samples_;
  std::vector<RouteBoulder> boulders_;
};

}  // namespace divertrack
