#include "scene/diver_route.h"

#include <algorithm>
#include <cmath>

#include "scene/scene_random.h"

namespace divertrack {

namespace {
constexpr double kStep = 0.05;  // s between samples
constexpr double kDeg = M_PI / 180.0;
// A recreational diver's manoeuvres: a 180-degree turn takes about 9 s, and round a rock the
// diver turns slower, on a wider circle, so that it clears the rock.
constexpr double kTurnRate = 20.0 * kDeg;
constexpr double kRockTurnRate = 12.0 * kDeg;
constexpr double kRockSpeed = 0.4;       // m/s round a rock: a turning circle of 1.9 m
constexpr double kRockClearance = 0.7;   // m between the turning circle and the rock
constexpr double kVerticalSpeed = 0.15;  // m/s: divers change depth slowly (their ears)
constexpr double kSpeedTime = 1.5, kGlideTime = 4.0, kEffortTime = 0.5;  // s
constexpr double kCruiseSpeed = 0.45;                                    // m/s at effort 1
constexpr double kStationTime = 8.0, kStationSpeed = 0.03;  // s, m/s: the wait at the start

// The swimmer being integrated: its point, and where each of its quantities is heading.
struct Swimmer {
  RoutePoint p;
  double heading_to = 0.0, turn_rate = kTurnRate;
  double speed_to = kCruiseSpeed, speed_time = kSpeedTime;
  double y_to = 0.0;
  bool kicking = true;

  void Step(double dt) {
    // Turns slow down as they end, rather than stopping dead.
    const double dh =
        std::clamp(2.0 * (heading_to - p.heading) * dt, -turn_rate * dt, turn_rate * dt);
    p.heading += dh;
    p.speed += (speed_to - p.speed) * std::min(1.0, dt / speed_time);
    const double vy = std::clamp(1.0 * (y_to - p.hips.y), -kVerticalSpeed, kVerticalSpeed);
    const double effort_to = kicking ? std::clamp(speed_to / kCruiseSpeed, 0.7, 1.3) : 0.0;
    p.effort += (effort_to - p.effort) * std::min(1.0, dt / kEffortTime);
    p.hips.x += p.speed * std::sin(p.heading) * dt;
    p.hips.z += p.speed * std::cos(p.heading) * dt;
    p.hips.y += vy * dt;
    p.climb = std::atan2(-vy, std::max(p.speed, 0.3));
  }
};

// Whether the horizontal distance from `p` to the boulder's axis is inside it (with `margin`)
// at a height the boulder reaches.
bool Inside(const RouteBoulder &b, const Vec3 &p, double margin) {
  const double dx = p.x - b.centre.x, dz = p.z - b.centre.z;
  return std::hypot(dx, dz) < b.radius + margin && p.y > b.centre.y - b.height - margin;
}
}  // namespace

void DiverRoute::Build(uint64_t seed, const Vec3 &start, const RouteLimits &limits) {
  samples_.clear();
  boulders_.clear();
  SceneRng rng(seed, 1717);
  // The depth band: clear of the floor and well under the surface.
  const double y_max = limits.floor_y - 0.9;
  // In shallow water the band can close: the diver then keeps the start's depth band's top.
  const double y_min = std::min(y_max, std::max(limits.surface_y + 2.0, start.y - 2.5));

  // The dive starts as a diver-following one does: the diver waits in front of the vehicle,
  // kicking gently to hold station, until the vehicle has found them; then swims off.
  Swimmer s;
  s.p.hips = start;
  s.p.speed = s.speed_to = kStationSpeed;
  s.p.effort = 0.7;
  s.y_to = start.y;
  samples_.reserve(size_t(kDuration / kStep) + 1);
  samples_.push_back(s.p);
  double t = 0.0;
  auto advance = [&](double seconds) {
    for (double e = 0.0; e < seconds && t < kDuration; e += kStep, t += kStep) {
      s.Step(kStep);
      samples_.push_back(s.p);
    }
  };
  auto advance_until = [&](auto done, double max_seconds) {
    for (double e = 0.0; !done() && e < max_seconds && t < kDuration; e += kStep, t += kStep) {
      s.Step(kStep);
      samples_.push_back(s.p);
    }
  };
  auto sign = [&] { return rng.Chance(0.5) ? 1.0 : -1.0; };
  // No kick for `seconds`, slowing with the time constant `slowing` (a pause stops soon, a
  // glide carries on), then kicking off again at the pace before.
  auto rest = [&](double slowing, double seconds) {
    const double resume = std::max(0.3, s.speed_to);
    s.speed_to = 0.0;
    s.speed_time = slowing;
    s.kicking = false;
    advance(seconds);
    s.speed_to = resume;
    s.speed_time = kSpeedTime;
    s.kicking = true;
    advance(2.0);
  };

  advance(kStationTime);
  s.speed_to = kCruiseSpeed;
  advance(12.0);  // straight away first
  double next_rock = rng.Uniform(40.0, 70.0), last_big_turn = 0.0;
  while (t < kDuration) {
    if (t >= next_rock) {
      // Round a rock: settle to the rock speed, then turn on a circle whose centre holds it.
      s.speed_to = kRockSpeed;
      s.kicking = true;
      s.speed_time = kSpeedTime;
      advance(4.0);
      const double side = sign();
      const double circle = s.p.speed / kRockTurnRate;
      const Vec3 right{std::cos(s.p.heading), 0.0, -std::sin(s.p.heading)};
      RouteBoulder b;
      b.centre = s.p.hips + right * (side * circle);
      b.centre.y = limits.floor_y;
      b.radius = std::max(0.6, circle - kRockClearance);
      b.height = limits.floor_y - s.p.hips.y + 0.9;  // its top a little above the diver
      b.time = t;
      boulders_.push_back(b);
      s.turn_rate = kRockTurnRate;
      s.heading_to += side * rng.Uniform(90.0, 130.0) * kDeg;
      advance_until([&] { return std::fabs(s.heading_to - s.p.heading) < 0.02; }, 20.0);
      s.turn_rate = kTurnRate;
      advance(rng.Uniform(4.0, 8.0));
      next_rock = t + rng.Uniform(50.0, 80.0);
      continue;
    }
    const double r = rng.Uniform();
    if (r < 0.3) {  // cruise, at a new speed and with a small change of heading
      s.speed_to = rng.Uniform(0.3, 0.6);
      s.speed_time = kSpeedTime;
      s.kicking = true;
      s.heading_to += rng.Uniform(-15.0, 15.0) * kDeg;
      advance(rng.Uniform(6.0, 14.0));
    } else if (r < 0.55) {  // a turn; a big one (to 180 degrees) now and then
      const bool big = rng.Chance(0.3) || t - last_big_turn > 100.0;
      const double angle = big ? rng.Uniform(120.0, 180.0) : rng.Uniform(30.0, 100.0);
      if (big)
        last_big_turn = t;
      s.heading_to += sign() * angle * kDeg;
      advance_until([&] { return std::fabs(s.heading_to - s.p.heading) < 0.02; }, 25.0);
      advance(1.0);
    } else if (r < 0.7) {  // a change of depth, swimming on
      s.y_to = std::clamp(s.p.hips.y + sign() * rng.Uniform(0.8, 2.0), y_min, y_max);
      advance_until([&] { return std::fabs(s.y_to - s.p.hips.y) < 0.03; }, 25.0);
    } else if (r < 0.85) {  // a pause: hovering, no kick, then off again
      rest(1.2, rng.Uniform(3.0, 7.0));
    } else {  // a glide: no kick, slowing in the water's drag, then kicking on
      rest(kGlideTime, rng.Uniform(2.5, 5.0));
    }
  }

  // A boulder the route later swims through (coming back on itself) is not there: keep only
  // those clear of every sample (their own turn passes kRockClearance from them).
  std::vector<RouteBoulder> kept;
  for (size_t i = 0; i < boulders_.size(); ++i) {
    bool clear = true;
    for (size_t k = 0; k < samples_.size() && clear; ++k)
      clear = !Inside(boulders_[i], samples_[k].hips, 0.3);
    if (clear)
      kept.push_back(boulders_[i]);
  }
  boulders_ = std::move(kept);
}

RoutePoint DiverRoute::At(double t) const {
  if (samples_.empty())
    return RoutePoint();
  const double u = std::clamp(t / kStep, 0.0, double(samples_.size() - 1));
  const size_t i = std::min(size_t(u), samples_.size() - 1);
  if (i + 1 >= samples_.size()) {
    RoutePoint end = samples_.back();
    end.speed = 0.0;  // the route is over: the diver hovers where it ended
    end.effort = 0.0;
    return end;
  }
  const double f = u - double(i);
  const RoutePoint &a = samples_[i], &b = samples_[i + 1];
  RoutePoint p;
  p.hips = a.hips + (b.hips - a.hips) * f;
  p.heading = a.heading + (b.heading - a.heading) * f;
  p.climb = a.climb + (b.climb - a.climb) * f;
  p.speed = a.speed + (b.speed - a.speed) * f;
  p.effort = a.effort + (b.effort - a.effort) * f;
  return p;
}

}  // namespace divertrack
