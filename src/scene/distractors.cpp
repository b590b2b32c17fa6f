#include "scene/distractors.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace divertrack {

namespace {
constexpr int kFrondSegments = 9;
constexpr int kKelpSegments = 12;
constexpr double kSnowNear = 0.3, kSnowFar = 7.0;  // m

Drawable &NextDrawable(std::vector<Drawable> *out, size_t *used) {
  if (out->size() <= *used)
    out->resize(*used + 1);
  Drawable &d = (*out)[(*used)++];
  d.pts.clear();
  d.shaded = false;
  return d;
}

double Wrap(double v, double lo, double hi) {
  const double span = hi - lo;
  double w = std::fmod(v - lo, span);
  if (w < 0)
    w += span;
  return lo + w;
}
}  // namespace

void Distractors::Configure(const SceneConfig &c, const SceneLayout &l, double half_view,
                            double aspect) {
  config_ = c;
  layout_ = l;
  half_view_ = half_view;
  aspect_ = aspect;
  SceneRng rng(c.seed, 404);

  // The plant grows on the floor to one side, 3-5 m away; tall kelp in open water, shorter
  // weed on the reef, none in a pool unless asked for.
  const double z = rng.Uniform(3.0, 5.0);
  const double side = rng.Chance(0.5) ? 1.0 : -1.0;
  plant_root_ = Vec3{side * rng.Uniform(0.35, 0.75) * z * half_view, l.floor_depth, z};
  const double height = std::min(2.6, 0.8 * l.floor_depth + 0.3);
  static const Albedo kPlants[] = {
      {0.20f, 0.22f, 0.05f}, {0.26f, 0.18f, 0.06f}, {0.12f, 0.22f, 0.08f}};
  plant_albedo_ = kPlants[rng.Next() % 3];
  if (c.plant_color == PlantColor::kFin)
    plant_albedo_ = FinAlbedo(c.fin_color);
  fronds_.clear();
  const int n_fronds = 4 + int(rng.Uniform() * 4.0);
  for (int i = 0; i < n_fronds; ++i) {
    fronds_.push_back({rng.Uniform(-0.2, 0.2), rng.Uniform(-0.2, 0.2),
                       height * rng.Uniform(0.6, 1.0) / kFrondSegments, rng.Uniform(0.03, 0.07),
                       rng.Uniform(-0.25, 0.25), rng.Uniform(-0.6, 0.6), rng.Uniform(0.8, 1.2)});
  }
  plant_wander_ = SmoothSignal(rng, 0.05, 0.2);

  fish_.clear();
  for (int i = 0; i < kFishSlots; ++i)
    fish_.push_back({rng.Uniform(7.0, 16.0), rng.Uniform(0, 16)});

  // Marine snow: a few hundred specks per 720x480, in a box that wraps round the camera.
  snow_.clear();
  const int n_snow = 320;
  current_ = Vec3{rng.Uniform(-0.06, 0.06), 0.015, rng.Uniform(-0.03, 0.03)};
  for (int i = 0; i < n_snow; ++i) {
    Particle p;
    const double zz = kSnowNear + (kSnowFar - kSnowNear) * std::pow(rng.Uniform(), 0.8);
    p.p0 = Vec3{rng.Uniform(-1.2, 1.2) * zz * half_view,
                rng.Uniform(-1.2, 1.2) * zz * half_view / aspect + zz * std::tan(l.pitch), zz};
    p.v = Vec3{rng.Uniform(-0.01, 0.01), rng.Uniform(0.0, 0.02), rng.Uniform(-0.01, 0.01)};
    p.size = float(rng.Uniform(0.002, 0.008));
    p.bright = float(rng.Uniform(0.5, 1.0));
    snow_.push_back(p);
  }

  // The kelp bed: stalks rooted across the floor 3-7 m away, up to 90% of the way to the
  // camera's height. Its own stream: the other distractors do not move when it is enabled.
  kelp_.clear();
  if (c.kelp) {
    SceneRng kr(c.seed, 414);
    const int n = 5 + int(kr.Uniform() * 3.0);
    for (int i = 0; i < n && i < kMaxKelp; ++i) {
      const double z = kr.Uniform(3.0, 7.0);
      // Spread over the view: one stalk per slice of it, jittered.
      const double across = -0.9 + 1.8 * (i + kr.Uniform(0.2, 0.8)) / n;
      kelp_.push_back({Vec3{across * z * half_view, l.floor_depth, z},
                       l.floor_depth * kr.Uniform(0.6, 0.9), kr.Uniform(0.04, 0.07),
                       kr.Uniform(-0.12, 0.12), kr.Uniform(0.8, 1.2)});
    }
  }
}

double Distractors::SwayPhase(double t) const {
  return 2.0 * M_PI * config_.plant_frequency * t + 0.6 * plant_wander_.Integral(t);
}

void Distractors::KelpJoints(const Stalk &s, double t, Vec3 *joints) const {
  // The surge moves the water to and fro across the view: every stalk leans with it from its
  // fixed root, more towards the tip, which lags the water a little (it is dragged).
  const double phase = SwayPhase(t);
  const double seg = s.length / kKelpSegments;
  joints[0] = s.root;
  for (int k = 0; k < kKelpSegments; ++k) {
    const double h = double(k + 1) / kKelpSegments;
    const double sway = 0.35 * s.gain * h;
    const double ax = s.lean + sway * std::sin(phase - 0.6 * h);
    const double az = 0.25 * sway * std::sin(phase - 0.6 * h + 1.1);
    joints[k + 1] =
        joints[k] + Vec3{std::sin(ax), -std::cos(ax) * std::cos(az), std::sin(az)} * seg;
  }
}

void Distractors::KelpEnds(size_t i, double t, Vec3 *root, Vec3 *tip) const {
  Vec3 joints[kKelpSegments + 1];
  KelpJoints(kelp_[i], t, joints);
  *root = joints[0];
  *tip = joints[kKelpSegments];
}

void Distractors::Build(double t, const WaterOptics &optics, const Vec3 &eye,
                        std::vector<Drawable> *out, size_t *used) const {
  const SceneConfig &c = config_;
  if (c.plant) {
    // Each frond is a chain of segments whose bend grows towards the tip and travels up it:
    // a swaying plant at plant_frequency (with a slow wander, as a real swell is not a tone).
    const double phase = SwayPhase(t);
    for (const Frond &f : fronds_) {
      Vec3 p = plant_root_ + Vec3{f.dx, 0.0, f.dz};
      double ax = f.lean, az = 0.3 * f.lean;
      for (int s = 0; s < kFrondSegments; ++s) {
        const double k = double(s + 1) / kFrondSegments;
        ax += 0.09 * f.gain * k * std::sin(phase + f.phase - 0.5 * s);
        az += 0.04 * f.gain * k * std::cos(phase + f.phase - 0.5 * s);
        const Vec3 dir{std::sin(ax), -std::cos(ax) * std::cos(az), std::sin(az)};
        const Vec3 q = p + dir * f.length;
        const double width = f.width * (1.0 - 0.6 * k);
        Drawable &d = NextDrawable(out, used);
        // A flat strap: broad side across x.
        for (double sgn : {-1.0, 1.0}) {
          d.pts.push_back(p + Vec3{sgn * width, 0, 0});
          d.pts.push_back(q + Vec3{sgn * width * 0.8, 0, 0});
          d.pts.push_back(p + Vec3{0, 0, sgn * width * 0.3});
          d.pts.push_back(q + Vec3{0, 0, sgn * width * 0.3});
        }
        d.range = Norm(q - eye);
        d.color = optics.Shade(Albedo{plant_albedo_.r * float(0.8 + 0.3 * k),
                                      plant_albedo_.g * float(0.8 + 0.3 * k), plant_albedo_.b},
                               d.range, 0.8);
        d.surface = 200.0 * optics.Transmission(d.range);
        d.group = 1;
        p = q;
      }
    }
  }
  Vec3 joints[kKelpSegments + 1];
  for (size_t i = 0; i < kelp_.size(); ++i) {
    const Stalk &s = kelp_[i];
    KelpJoints(s, t, joints);
    for (int k = 0; k < kKelpSegments; ++k) {
      const Vec3 &p = joints[k], &q = joints[k + 1];
      const double h = double(k + 1) / kKelpSegments;
      const double width = s.width * (1.0 - 0.4 * h);
      Drawable &d = NextDrawable(out, used);
      for (double sgn : {-1.0, 1.0}) {
        d.pts.push_back(p + Vec3{sgn * width, 0, 0});
        d.pts.push_back(q + Vec3{sgn * width, 0, 0});
      }
      d.range = Norm(q - eye);
      const float tone = float(0.8 + 0.3 * h);  // the upper blades catch more light
      d.color = optics.Shade(
          Albedo{plant_albedo_.r * tone, plant_albedo_.g * tone, plant_albedo_.b}, d.range, 0.8);
      d.surface = 200.0 * optics.Transmission(d.range);
      d.group = 2 + kFishSlots + int(i);
    }
  }
  if (c.fish) {
    for (size_t i = 0; i < fish_.size(); ++i) {
      const FishSlot &slot = fish_[i];
      const double cycle = std::floor((t + slot.offset) / slot.period);
      const double local = t + slot.offset - cycle * slot.period;
      SceneRng rng(HashKeys(c.seed, 505 + i, uint64_t(int64_t(cycle) + (1ll << 40))));
      if (rng.Chance(0.25))
        continue;  // some cycles have no fish
      const double z = rng.Uniform(2.0, 9.0);
      const double len = rng.Uniform(0.12, 0.45);
      const double span = z * half_view_ + 1.0;
      const double speed = rng.Uniform(0.5, 1.3);
      const double start = rng.Uniform(0.0, std::max(0.0, slot.period - 2.0 * span / speed));
      const double dir = rng.Chance(0.5) ? 1.0 : -1.0;
      const double x = -dir * span + dir * speed * (local - start);
      if (local < start || std::fabs(x) > span)
        continue;
      const double y =
          rng.Uniform(-0.6, 1.0) * z * half_view_ / aspect_ + z * std::tan(layout_.pitch);
      if (y > layout_.floor_depth - 0.2)
        continue;
      static const Albedo kFish[] = {{0.45f, 0.50f, 0.55f},
                                     {0.30f, 0.36f, 0.45f},
                                     {0.55f, 0.55f, 0.55f},
                                     {0.60f, 0.48f, 0.08f},
                                     {0.20f, 0.22f, 0.26f}};
      Albedo a = kFish[rng.Next() % 5];
      if (c.fish_color == FishColor::kYellow)
        a = FinAlbedo(FinColor::kYellow);
      const double tail_hz = rng.Uniform(2.0, 4.0), tail_phase = rng.Uniform(0, 2 * M_PI);
      const double wag = 0.45 * std::sin(2 * M_PI * tail_hz * t + tail_phase);
      const double heading_z = rng.Uniform(-0.3, 0.3);
      const Vec3 fwd = Vec3{dir, 0.0, heading_z} * (1.0 / std::sqrt(1 + heading_z * heading_z));
      const Vec3 side = Vec3{-fwd.z, 0, fwd.x};
      const Vec3 centre{x, y + 0.05 * std::sin(0.7 * t + tail_phase), z};
      {
        Drawable &d = NextDrawable(out, used);
        AddEllipsoid(centre, fwd, Vec3{0, -1, 0}, side, len * 0.5, len * 0.18, len * 0.08, &d.pts);
        d.range = Norm(centre - eye);
        d.color = optics.Shade(a, d.range, 0.55);
        d.highlight = optics.Shade(a, d.range, 1.1);
        d.shaded = true;
        d.surface = 120.0 * optics.Transmission(d.range);
        d.group = 2 + int(i);
      }
      {
        Drawable &d = NextDrawable(out, used);
        const Vec3 root = centre - fwd * (len * 0.45);
        const Vec3 back = (fwd * -std::cos(wag)) + side * std::sin(wag);
        d.pts.push_back(root + Vec3{0, -0.03 * len, 0});
        d.pts.push_back(root + Vec3{0, 0.03 * len, 0});
        d.pts.push_back(root + back * (len * 0.3) + Vec3{0, -0.16 * len, 0});
        d.pts.push_back(root + back * (len * 0.3) + Vec3{0, 0.16 * len, 0});
        d.range = Norm(centre - eye) + 0.01;
        d.color = optics.Shade(Albedo{a.r * 0.8f, a.g * 0.8f, a.b * 0.8f}, d.range, 0.8);
        d.surface = 0.0;
        d.group = 2 + int(i);
      }
    }
  }
}

void Distractors::DrawSnow(double t, const SceneCamera &cam, const WaterOptics &optics,
                           cv::Mat &rgb) const {
  if (!config_.snow)
    return;
  // Density scales with the frame area so the look does not depend on the resolution.
  const double area = double(rgb.cols) * rgb.rows / (720.0 * 480.0);
  const size_t n =
      std::min(snow_.size(), size_t(std::max(40.0, snow_.size() * std::min(area, 1.0))));
  const double tur = std::clamp(config_.turbidity, 0.0, 1.0);
  float veil[3];
  optics.VeilLinear(0.0, veil);
  for (size_t i = 0; i < n; ++i) {
    const Particle &q = snow_[i];
    Vec3 p = q.p0 + (q.v + current_) * t;
    p.z = Wrap(p.z, kSnowNear, kSnowFar);
    const double hx = 1.2 * p.z * half_view_, hy = hx / aspect_;
    p.x = Wrap(p.x, -hx, hx);
    p.y = Wrap(p.y - p.z * std::tan(layout_.pitch), -hy, hy) + p.z * std::tan(layout_.pitch);
    cv::Point2f s;
    if (!cam.Project(p, &s))
      continue;
    if (s.x < -8 || s.y < -8 || s.x > rgb.cols + 8 || s.y > rgb.rows + 8)
      continue;
    const double z = cam.ToCamera(p).z;
    double radius = q.size * cam.f / z;
    // Out of focus near the lens: bigger and fainter.
    double contrast = q.bright * (0.35 + 0.5 * tur);
    if (z < 0.8) {
      radius = radius * 1.3 + 1.2 * (0.8 - z) / 0.8 * cam.f / 500.0;
      contrast *= 0.25;
    }
    radius = std::max(0.6, radius);
    float lin[3];
    optics.ShadeLinear(Albedo{0.9f, 0.9f, 0.85f}, z, 1.0, lin);
    cv::Scalar col;
    for (int c = 0; c < 3; ++c)
      col[c] = optics.Encode(float(veil[c] + (lin[c] + 0.15f - veil[c]) * contrast));
    cv::circle(rgb, cv::Point(cvRound(s.x * 8), cvRound(s.y * 8)), cvRound(radius * 8), col,
               cv::FILLED, cv::LINE_AA, 3);
  }
}

}  // namespace divertrack
