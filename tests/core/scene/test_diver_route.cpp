// The diver's long route: the same from the same seed and different from another, with the
// manoeuvres the issue asks of it inside its first five minutes (a turn of at least 150
// degrees, depth changes, pauses without a kick, boulders) and never through a boulder, the
// floor or the surface.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scene/diver_model.h"
#include "scene/diver_route.h"

namespace divertrack {
namespace {

constexpr double kFiveMinutes = 300.0;
constexpr double kDt = 0.1;

DiverRoute Route(uint64_t seed) {
  DiverRoute r;
  RouteLimits limits;
  limits.floor_y = 3.2;
  limits.surface_y = -12.0;
  r.Build(seed, Vec3{0.0, 0.8, 3.5}, limits);
  return r;
}

TEST(DiverRoute, IsTheSameFromTheSameSeedAndAnotherFromAnother) {
  const DiverRoute a = Route(7), b = Route(7), c = Route(8);
  double apart = 0.0;
  for (double t = 0.0; t < kFiveMinutes; t += 1.0) {
    const RoutePoint pa = a.At(t), pb = b.At(t), pc = c.At(t);
    EXPECT_EQ(pa.hips.x, pb.hips.x);
    EXPECT_EQ(pa.hips.z, pb.hips.z);
    EXPECT_EQ(pa.heading, pb.heading);
    apart = std::max(apart, Norm(pa.hips - pc.hips));
  }
  EXPECT_GT(apart, 5.0);
}

TEST(DiverRoute, StartsAwayFromTheCameraAndMovesSmoothly) {
  for (uint64_t seed : {1u, 2u, 3u}) {
    const DiverRoute r = Route(seed);
    const RoutePoint start = r.At(0.0);
    EXPECT_DOUBLE_EQ(start.hips.z, 3.5);
    EXPECT_DOUBLE_EQ(start.heading, 0.0);
    EXPECT_LT(r.At(8.0).hips.z, 4.0);  // holding station, kicking, for a follower to find
    EXPECT_TRUE(r.At(8.0).effort > 0.5);
    EXPECT_GT(r.At(20.0).hips.z, 7.0);  // then straight away
    for (double t = kDt; t < kFiveMinutes; t += kDt) {
      const RoutePoint p = r.At(t - kDt), q = r.At(t);
      EXPECT_LT(Norm(q.hips - p.hips), 0.7 * kDt) << "seed " << seed << " t " << t;
      EXPECT_LT(std::fabs(q.heading - p.heading), 25.0 * M_PI / 180.0 * kDt);
    }
  }
}

TEST(DiverRoute, HasTheManoeuvresOfALongDiveWithinFiveMinutes) {
  for (uint64_t seed : {1u, 2u, 3u, 4u, 5u, 6u}) {
    SCOPED_TRACE(seed);
    const DiverRoute r = Route(seed);
    double biggest_turn = 0.0, shallowest = 1e9, deepest = -1e9, hover = 0.0, fastest = 0.0,
           slowest_cruise = 1e9;
    for (double t = 0.0; t < kFiveMinutes; t += kDt) {
      const RoutePoint p = r.At(t);
      // The heading change over any 15 s.
      const double before = r.At(std::max(0.0, t - 15.0)).heading;
      biggest_turn = std::max(biggest_turn, std::fabs(p.heading - before));
      shallowest = std::min(shallowest, p.hips.y);
      deepest = std::max(deepest, p.hips.y);
      if (p.speed < 0.05 && p.effort < 0.1)
        hover += kDt;
      fastest = std::max(fastest, p.speed);
      if (p.effort > 0.9)
        slowest_cruise = std::min(slowest_cruise, p.speed);
    }
    EXPECT_GE(biggest_turn, 150.0 * M_PI / 180.0);
    EXPECT_GE(deepest - shallowest, 0.8);
    EXPECT_GE(hover, 2.0);
    EXPECT_GT(fastest - slowest_cruise, 0.1);  // speed changes, not one pace
    EXPECT_GE(r.boulders().size(), 2u);
    // Inside the depth band: 0.9 m over the floor at least, under the surface.
    EXPECT_LE(deepest, 3.2 - 0.9 + 1e-9);
    EXPECT_GT(shallowest, -10.0);
  }
}

TEST(DiverRoute, NeverSwimsThroughABoulder) {
  for (uint64_t seed : {1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u}) {
    const DiverRoute r = Route(seed);
    for (const RouteBoulder &b : r.boulders()) {
      EXPECT_GE(b.radius, 0.6);
      const double top = b.centre.y - b.height;
      for (double t = 0.0; t < DiverRoute::kDuration; t += kDt) {
        const Vec3 h = r.At(t).hips;
        const double d = std::hypot(h.x - b.centre.x, h.z - b.centre.z);
        // Round it (a cylinder's clearance) or over it.
        ASSERT_TRUE(d >= b.radius + 0.3 || h.y < top - 0.3) << "seed " << seed << " t " << t;
      }
      // Where the route rounds it, it stands over the diver's hips, and the diver passes it.
      if (b.time + 10.0 > DiverRoute::kDuration)
        continue;  // the route ended in its turn
      const RoutePoint at = r.At(b.time), round = r.At(b.time + 10.0);
      EXPECT_LT(top, at.hips.y - 0.5);
      EXPECT_LT(std::hypot(at.hips.x - b.centre.x, at.hips.z - b.centre.z), 2.5);
      EXPECT_GT(std::fabs(round.heading - at.heading), 60.0 * M_PI / 180.0);
    }
  }
}

TEST(DiverRoute, EndsHovering) {
  const DiverRoute r = Route(3);
  const RoutePoint end = r.At(DiverRoute::kDuration + 60.0);
  EXPECT_EQ(end.speed, 0.0);
  EXPECT_EQ(end.effort, 0.0);
  EXPECT_EQ(end.hips.x, r.At(DiverRoute::kDuration + 5.0).hips.x);
}

TEST(DiverRoute, DrivesTheDiverModelAndItsKick) {
  SceneConfig config;
  config.seed = 11;
  config.route = true;
  DiverModel diver;
  diver.Configure(config, 0.7);
  ASSERT_FALSE(diver.route().empty());
  bool hovered_still = false;
  for (double t = 0.0; t < kFiveMinutes; t += 0.5) {
    const DiverPose p = diver.Pose(t);
    const RoutePoint r = diver.route().At(t);
    EXPECT_LT(Norm(p.hips - r.hips), 0.25);  // sway and bob only
    if (r.effort < 0.1)
      hovered_still = hovered_still || !p.kicking;
    if (r.effort > 0.9) {
      EXPECT_TRUE(p.kicking) << t;
    }
  }
  EXPECT_TRUE(hovered_still);
  config.route = false;
  diver.Configure(config, 0.7);
  EXPECT_TRUE(diver.route().empty());
}

}  // namespace
}  // namespace divertrack

namespace divertrack {
namespace {

// The buddy swims beside the lead on the same route: never into them, never far, on either
// side in turn (crossing behind them), and round the boulders, not through them.
TEST(DiverRoute, TheBuddySwimsBesideCrossesBehindAndRoundsTheRocks) {
  for (uint32_t seed : {1u, 2u, 3u}) {
    SCOPED_TRACE(seed);
    SceneConfig config;
    config.seed = seed;
    config.route = true;
    config.buddy = true;
    DiverModel lead, buddy;
    lead.Configure(config, 0.7);
    buddy.Configure(config, 0.7, DiverRole::kBuddy);
    double nearest = 1e9, farthest = 0.0;
    bool left = false, right = false, behind = false;
    for (double t = 0.0; t < kFiveMinutes; t += kDt) {
      const DiverPose a = lead.Pose(t), b = buddy.Pose(t);
      const double apart = std::hypot(a.hips.x - b.hips.x, a.hips.z - b.hips.z);
      nearest = std::min(nearest, apart);
      farthest = std::max(farthest, apart);
      const RoutePoint r = lead.route().At(t);
      const Vec3 d = b.hips - r.hips;
      const double across = d.x * std::cos(r.heading) - d.z * std::sin(r.heading);
      const double along = d.x * std::sin(r.heading) + d.z * std::cos(r.heading);
      left = left || across < -1.0;
      right = right || across > 1.0;
      behind = behind || (std::fabs(across) < 0.3 && along < -1.2);
      for (const RouteBoulder &k : lead.route().boulders()) {
        if (b.hips.y > k.centre.y - k.height) {
          ASSERT_GE(std::hypot(b.hips.x - k.centre.x, b.hips.z - k.centre.z), k.radius + 0.2) << t;
        }
      }
    }
    EXPECT_GT(nearest, 0.6);
    EXPECT_LT(farthest, 3.5);
    EXPECT_TRUE(left && right && behind);
  }
}

}  // namespace
}  // namespace divertrack
