#include "scene/diver_model.h"

#include <algorithm>
#include <cmath>

#include "scene/seafloor.h"

namespace divertrack {

namespace {
constexpr double kThigh = 0.44, kShin = 0.42;                          // m
constexpr double kPocket = 0.20, kBlade = 0.44;                        // m: foot pocket, then blade
constexpr double kHipSwing = 0.11, kKneeBend = 0.32, kFinFlex = 0.32;  // rad at full kick
constexpr double kLateralSpeed = 0.45;                                 // m/s when crossing
constexpr double kTurnTime = 3.0;  // s to turn round at the edge
constexpr double kDeg = M_PI / 180.0;
constexpr double kRouteDepth = 0.8;  // m below the first camera, where the diver starts

// Crossing: a triangle wave of the lateral position with rounded turns; yaw follows.
void Crossing(double t, double range, double *x, double *yaw) {
  const double cross = 2.0 * range / kLateralSpeed;
  const double period = 2.0 * (cross + kTurnTime);
  double p = std::fmod(t, period);
  if (p < 0)
    p += period;
  const double heading = 80.0 * kDeg;
  if (p < cross) {  // left to right
    *x = -range + kLateralSpeed * p;
    *yaw = heading;
  } else if (p < cross + kTurnTime) {  // turn through "away" at the right edge
    const double s = (p - cross) / kTurnTime;
    *x = range + 0.3 * std::sin(M_PI * s);
    *yaw = heading * std::cos(M_PI * s);
  } else if (p < 2.0 * cross + kTurnTime) {
    *x = range - kLateralSpeed * (p - cross - kTurnTime);
    *yaw = -heading;
  } else {
    const double s = (p - 2.0 * cross - kTurnTime) / kTurnTime;
    *x = -range - 0.3 * std::sin(M_PI * s);
    *yaw = -heading * std::cos(M_PI * s);
  }
}
}  // namespace

void DiverModel::Configure(const SceneConfig &config, double half_view, DiverRole role) {
  config_ = config;
  half_view_ = half_view;
  role_ = role;
  SceneRng rng(config.seed, role == DiverRole::kLead ? 303 : 313);
  freq_wander_ = SmoothSignal(rng, 0.05, 0.25);
  amp_wander_ = SmoothSignal(rng, 0.08, 0.4);
  dist_wander_ = SmoothSignal(rng, 0.015, 0.06);
  x_wander_ = SmoothSignal(rng, 0.02, 0.09);
  y_wander_ = SmoothSignal(rng, 0.02, 0.1);
  yaw_wander_ = SmoothSignal(rng, 0.03, 0.08);
  pitch_wander_ = SmoothSignal(rng, 0.05, 0.15);
  // Kick 4-9 s, glide 2.5-5 s; the first glide starts within 7 s so short clips show one.
  glide_ = config.glide ? OnOffSchedule(rng, 4.0, 9.0, 2.5, 5.0, 7.0) : OnOffSchedule();
  // In view 5-10 s, away 2-5 s; the first exit within 6 s.
  exit_ = config.exit ? OnOffSchedule(rng, 5.0, 10.0, 2.0, 5.0, 6.0) : OnOffSchedule();
  static const Albedo kTanks[] = {
      {0.45f, 0.45f, 0.46f}, {0.25f, 0.25f, 0.27f}, {0.05f, 0.07f, 0.18f}, {0.08f, 0.08f, 0.08f}};
  tank_ = kTanks[rng.Next() % 4];
  route_ = DiverRoute();
  side_ = OnOffSchedule();
  kick_scale_ = 1.0;
  if (role == DiverRole::kBuddy) {
    // The same route as the lead's; its own side changes and pace.
    side_ = OnOffSchedule(rng, 25.0, 50.0, 25.0, 50.0, 30.0);
    kick_scale_ = rng.Uniform(0.85, 1.15);
  }
  if (config.route) {
    RouteLimits limits;
    limits.floor_y = LayoutFor(config).floor_depth;
    limits.surface_y = -config.depth;
    route_.Build(HashKeys(config.seed, 1717), Vec3{0.0, kRouteDepth, config.distance}, limits);
  }
}

DiverPose DiverModel::Pose(double t) const {
  if (!route_.empty())
    return RoutePose(t);
  const SceneConfig &c = config_;
  DiverPose p;
  // Distance: slow approach and recede; never closer than 2 m (the follower keeps clear).
  const double z = std::max(2.0, c.distance + c.distance_swing * dist_wander_(t));
  double x = 0.35 * x_wander_(t) * z / 3.5;
  double yaw = 12.0 * kDeg * yaw_wander_(t);
  if (c.turning) {
    yaw = 60.0 * kDeg * yaw_wander_(t);
    x += 0.5 * std::sin(yaw);
  }
  if (c.lateral) {
    double cx = 0.0, cyaw = 0.0;
    Crossing(t, 0.85 * z * half_view_, &cx, &cyaw);
    x = cx;
    yaw = cyaw + 6.0 * kDeg * yaw_wander_(t);
  }
  if (!exit_.empty()) {
    // Away: the diver's hips end 1.5 m beyond the edge of the view, turned towards it.
    const double away = 1.0 - exit_.Level(t, 2.0, 2.0);
    const int side = exit_.Side(t);
    x += side * away * (z * half_view_ + 1.5);
    yaw += side * away * 35.0 * kDeg;
  }
  p.hips = Vec3{x, 0.8 + 0.25 * y_wander_(t), z};
  p.yaw = yaw;
  p.pitch = 4.0 * kDeg + 4.0 * kDeg * pitch_wander_(t);

  const double envelope = glide_.empty() ? 1.0 : glide_.Level(t, 0.8, 0.5);
  Kick(t, envelope, &p);
  return p;
}

Vec3 DiverModel::BuddyHips(double t) const {
  constexpr double kBeside = 1.2, kBack = 1.8, kDeeper = 0.25;  // m
  const RoutePoint r = route_.At(t);
  // -1 left .. +1 right, crossing over 8 s; dropping back while crossing (behind the lead).
  double side = 2.0 * side_.Level(t, 4.0, 4.0) - 1.0;
  const Vec3 right{std::cos(r.heading), 0.0, -std::sin(r.heading)};
  const Vec3 ahead{std::sin(r.heading), 0.0, std::cos(r.heading)};
  // Near a boulder the route turns round, the buddy moves over to the side away from it
  // (the lead passes it close on the inside of the turn).
  for (const RouteBoulder &b : route_.boulders()) {
    const Vec3 to = b.centre - r.hips;
    const double w = std::clamp((b.radius + 4.0 - std::hypot(to.x, to.z)) / 2.0, 0.0, 1.0);
    if (w > 0.0)
      side += ((Dot(to, right) > 0.0 ? -1.0 : 1.0) - side) * w;
  }
  Vec3 h = r.hips + right * (kBeside * side) - ahead * (kBack * (1.0 - side * side));
  h.y += kDeeper;
  // Round a boulder rather than through it.
  for (const RouteBoulder &b : route_.boulders()) {
    const double dx = h.x - b.centre.x, dz = h.z - b.centre.z, d = std::hypot(dx, dz);
    const double clear = b.radius + 0.5;
    if (d < clear && h.y > b.centre.y - b.height - 0.5) {
      const double s = d > 1e-6 ? clear / d : 1.0;
      h.x = b.centre.x + (d > 1e-6 ? dx * s : clear);
      h.z = b.centre.z + dz * s;
    }
  }
  return h;
}

DiverPose DiverModel::RoutePose(double t) const {
  const RoutePoint r = route_.At(t);
  DiverPose p;
  double heading = r.heading;
  Vec3 on_route = r.hips;
  if (role_ == DiverRole::kBuddy) {
    // Heading along its own path, where it moves; the route's while it hovers.
    on_route = BuddyHips(t);
    const Vec3 next = BuddyHips(t + 0.2), last = BuddyHips(t - 0.2);
    if (std::hypot(next.x - last.x, next.z - last.z) > 0.02)
      heading = std::atan2(next.x - last.x, next.z - last.z);
  }
  // The body sways a little about the route's line, as a swimmer's does.
  const Vec3 right{std::cos(heading), 0.0, -std::sin(heading)};
  p.hips = on_route + right * (0.12 * x_wander_(t));
  p.hips.y += 0.08 * y_wander_(t);
  p.yaw = heading + 8.0 * kDeg * yaw_wander_(t);
  p.pitch = r.climb + 4.0 * kDeg + 4.0 * kDeg * pitch_wander_(t);
  Kick(t, r.effort, &p);
  return p;
}

void DiverModel::Kick(double t, double envelope, DiverPose *pose) const {
  DiverPose &p = *pose;
  // Kick: phase integrates the wandering frequency; amplitude wanders twice as much.
  const double jit = std::clamp(config_.kick_jitter, 0.0, 0.5);
  p.phase =
      2.0 * M_PI * config_.kick_frequency * kick_scale_ * (t + jit * freq_wander_.Integral(t));
  p.amplitude = envelope * std::clamp(1.0 + 2.0 * jit * amp_wander_(t), 0.3, 1.6);
  p.kicking = envelope > 0.33;
  p.roll = 0.05 * p.amplitude * std::sin(p.phase);
  p.hips.y += 0.015 * p.amplitude * std::sin(2.0 * p.phase);
  for (int i = 0; i < 2; ++i) {
    const double ph = p.phase + (i == 0 ? 0.0 : M_PI);
    p.hip[i] = 0.05 + kHipSwing * p.amplitude * std::sin(ph);
    p.knee[i] = 0.05 + kKneeBend * p.amplitude * (0.5 + 0.5 * std::sin(ph - 1.0));
    // The blade lags the foot: it bends against the leg's velocity.
    p.flex[i] = -kFinFlex * p.amplitude * std::cos(ph);
  }
}

void DiverModel::Build(const DiverPose &p, std::vector<DiverPart> *parts) const {
  // Body axes: u forward (to the head), r to the right, v up (world y is down).
  const double cy = std::cos(p.yaw), sy = std::sin(p.yaw);
  const double cp = std::cos(p.pitch), sp = std::sin(p.pitch);
  const double cr = std::cos(p.roll), sr = std::sin(p.roll);
  const Vec3 u0{sy, 0, cy}, r0{cy, 0, -sy}, v0{0, -1, 0};
  const Vec3 u = u0 * cp + v0 * sp;
  const Vec3 v1 = v0 * cp - u0 * sp;
  const Vec3 r = r0 * cr + v1 * sr;
  const Vec3 v = v1 * cr - r0 * sr;
  auto at = [&](double s, double l, double h) { return p.hips + u * s + r * l + v * h; };

  size_t n = 0;
  auto next = [&](Albedo a, double light, double bias, DiverPartKind kind) -> DiverPart & {
    if (parts->size() <= n)
      parts->resize(n + 1);
    DiverPart &d = (*parts)[n++];
    d.pts.clear();
    d.albedo = a;
    d.light = light;
    d.order = bias;
    d.kind = kind;
    return d;
  };

  // Torso (wetsuit and jacket), head, tank with its valve, upper arms held in front.
  {
    DiverPart &d = next(bcd_, 0.8, 0.0, DiverPartKind::kBody);
    AddEllipsoid(at(0.34, 0, 0), r, v, u, 0.2, 0.13, 0.42, &d.pts);
  }
  {
    DiverPart &d = next(suit_, 0.8, 0.0, DiverPartKind::kBody);
    AddEllipsoid(at(0.86, 0, 0.02), r, v, u, 0.105, 0.115, 0.12, &d.pts);
  }
  {
    DiverPart &d = next(tank_, 1.0, -0.35, DiverPartKind::kBody);
    AddCapsule(at(0.12, 0, 0.19), at(0.7, 0, 0.2), 0.085, 0.085, r, &d.pts);
  }
  {
    DiverPart &d = next(Albedo{0.4f, 0.4f, 0.4f}, 1.0, -0.4, DiverPartKind::kBody);
    AddEllipsoid(at(0.76, 0, 0.22), r, v, u, 0.04, 0.04, 0.05, &d.pts);
  }
  for (int side = -1; side <= 1; side += 2) {
    DiverPart &d = next(suit_, 0.7, 0.0, DiverPartKind::kBody);
    AddCapsule(at(0.62, 0.19 * side, 0.0), at(0.9, 0.17 * side, -0.12), 0.055, 0.045, r, &d.pts);
  }

  // Legs and fins. A leg swings in the body's u-v plane: angle a above "straight back".
  for (int i = 0; i < 2; ++i) {
    const double side = i == 0 ? -1.0 : 1.0;
    auto dir = [&](double a) { return u * (-std::cos(a)) + v * std::sin(a); };
    const Vec3 hip = at(0.0, 0.1 * side, 0.0);
    const Vec3 knee = hip + dir(p.hip[i]) * kThigh;
    const double shin_a = p.hip[i] + p.knee[i];
    const Vec3 ankle = knee + dir(shin_a) * kShin;
    {
      DiverPart &d = next(suit_, 0.8, 0.0, DiverPartKind::kBody);
      AddCapsule(hip, knee, 0.075, 0.055, r, &d.pts);
    }
    {
      DiverPart &d = next(suit_, 0.8, 0.0, DiverPartKind::kBody);
      AddCapsule(knee, ankle, 0.052, 0.04, r, &d.pts);
    }
    // Foot pocket along the pointed foot, then the blade, bent by the flex.
    const Vec3 d0 = dir(shin_a), d1 = dir(shin_a + p.flex[i]);
    const Vec3 n0 = Cross(r, d0) * 0.012, n1 = Cross(r, d1) * 0.008;
    const Vec3 lat = r * (0.02 * side);  // fins splay a little outwards
    const Vec3 mid = ankle + d0 * kPocket + lat;
    const Vec3 tip = mid + d1 * kBlade + lat;
    {
      DiverPart &d = next(Albedo{0.05f, 0.05f, 0.055f}, 0.8, 0.0, DiverPartKind::kFin);
      for (double s : {-1.0, 1.0}) {
        d.pts.push_back(ankle + r * (0.05 * s) + n0);
        d.pts.push_back(ankle + r * (0.05 * s) - n0 * 2.0);
        d.pts.push_back(mid + r * (0.085 * s) + n0);
        d.pts.push_back(mid + r * (0.085 * s) - n0);
      }
    }
    {
      const Albedo fin = FinAlbedo(config_.fin_color);
      DiverPart &d = next(fin, 0.9, -0.05, DiverPartKind::kFin);
      for (double s : {-1.0, 1.0}) {
        d.pts.push_back(mid + r * (0.085 * s) + n1);
        d.pts.push_back(mid + r * (0.085 * s) - n1);
        d.pts.push_back(tip + r * (0.115 * s) + n1);
        d.pts.push_back(tip + r * (0.115 * s) - n1);
      }
      // Slightly rounded tip.
      d.pts.push_back(tip + d1 * 0.02);
    }
  }
  parts->resize(n);
}

}  // namespace divertrack
