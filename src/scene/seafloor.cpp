#include "scene/seafloor.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "scene/scene_random.h"

namespace divertrack {

namespace {

uint32_t Hash2(int x, int y, uint32_t seed) {
  uint32_t h = seed ^ 0x9E3779B9u;
  h ^= uint32_t(x) * 0x85EBCA6Bu;
  h = (h << 13) | (h >> 19);
  h ^= uint32_t(y) * 0xC2B2AE35u;
  h *= 0x27D4EB2Fu;
  h ^= h >> 15;
  h *= 0x85EBCA6Bu;
  h ^= h >> 13;
  return h;
}

float Smooth(float t) {
  return t * t * (3.0f - 2.0f * t);
}

Albedo Mix(Albedo a, Albedo b, float t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}
Albedo Scale(Albedo a, float s) {
  return {a.r * s, a.g * s, a.b * s};
}

// Floor reflectance at world (x, z).
Albedo FloorAlbedo(Backdrop backdrop, float x, float z, uint32_t seed) {
  switch (backdrop) {
    case Backdrop::kPool: {
      // 0.25 m tiles with grout, a black lane line every 2.5 m.
      const float tx = x / 0.25f, tz = z / 0.25f;
      const float fx = tx - std::floor(tx), fz = tz - std::floor(tz);
      const bool grout = fx < 0.06f || fz < 0.06f;
      const float lane = std::fabs(x + 0.8f - 2.5f * std::round((x + 0.8f) / 2.5f));
      Albedo tile{0.42f, 0.62f, 0.70f};
      tile = Scale(tile, 0.92f + 0.08f * ValueNoise(tx * 3.0f, tz * 3.0f, seed));
      if (lane < 0.125f)
        return Albedo{0.03f, 0.04f, 0.07f};
      return grout ? Albedo{0.30f, 0.36f, 0.40f} : tile;
    }
    case Backdrop::kReef: {
      const float n = Fbm(x * 1.2f, z * 1.2f, seed);
      const float m = Fbm(x * 0.35f + 17.0f, z * 0.35f, seed + 7);
      const Albedo rubble = Mix(Albedo{0.30f, 0.26f, 0.20f}, Albedo{0.22f, 0.26f, 0.16f}, m);
      const Albedo sand{0.50f, 0.46f, 0.36f};
      const float rock = std::clamp((n - 0.45f) * 4.0f, 0.0f, 1.0f);
      Albedo a = Mix(sand, rubble, rock);
      return Scale(a, 0.6f + 0.5f * Fbm(x * 5.0f, z * 5.0f, seed + 3));
    }
    case Backdrop::kOpenWater:
    default: {
      // Sand with ripples (0.7 m wavelength, wandering) and scattered darker patches.
      const float warp = 2.0f * Fbm(x * 0.3f, z * 0.3f, seed + 11);
      const float ripple = 0.5f + 0.5f * std::sin(x * 1.3f + z * 8.5f + 3.0f * warp);
      const float patch = std::clamp((Fbm(x * 0.6f, z * 0.6f, seed + 5) - 0.58f) * 5.0f, 0.f, 1.f);
      Albedo a{0.52f, 0.48f, 0.38f};
      a = Scale(a, 0.78f + 0.16f * ripple + 0.12f * Fbm(x * 4.0f, z * 4.0f, seed + 2));
      return Mix(a, Albedo{0.20f, 0.22f, 0.16f}, patch * 0.7f);
    }
  }
}

struct Prop {
  std::vector<Vec3> pts;
  Albedo albedo;
  double light;
  double range;
};

void AddSponges(const SceneConfig &c, const SceneLayout &l, const SceneCamera &cam, int w,
                double z_min, SceneRng &rng, std::vector<Prop> *props) {
  const Albedo fin = FinAlbedo(c.fin_color);
  const int clusters = 4 + int(rng.Uniform() * 4.0);
  for (int k = 0; k < clusters; ++k) {
    const double z = rng.Uniform(z_min, z_min + 5.0);
    const double half = z * (w * 0.5) / cam.f;
    const double x = rng.Uniform(-0.95, 0.95) * half;
    const double tone = rng.Uniform(0.7, 1.0);
    const Albedo a = Scale(fin, float(tone));
    if (rng.Chance(0.6)) {
      // Tube sponges: a few upright tapered tubes.
      const int tubes = 2 + int(rng.Uniform() * 4.0);
      for (int i = 0; i < tubes; ++i) {
        Prop p;
        const Vec3 base{x + rng.Uniform(-0.25, 0.25), l.floor_depth, z + rng.Uniform(-0.2, 0.2)};
        const double hgt = rng.Uniform(0.2, 0.7);
        const Vec3 top = base + Vec3{rng.Uniform(-0.1, 0.1), -hgt, rng.Uniform(-0.08, 0.08)};
        const double r = rng.Uniform(0.04, 0.1);
        AddCapsule(base, top, r * 0.8, r, Vec3{1, 0, 0}, &p.pts);
        p.albedo = Scale(a, float(rng.Uniform(0.85, 1.0)));
        p.light = 0.9;
        p.range = Norm(top - cam.position);
        props->push_back(std::move(p));
      }
    } else {
      // A dome (boulder sponge / brain coral), half buried.
      Prop p;
      const double r = rng.Uniform(0.15, 0.4);
      AddEllipsoid(Vec3{x, l.floor_depth - 0.2 * r, z}, Vec3{1, 0, 0}, Vec3{0, 0, 1},
                   Vec3{0, -1, 0}, r, r * 0.9, r * 0.7, &p.pts);
      p.albedo = a;
      p.light = 0.95;
      p.range = Norm(Vec3{x, l.floor_depth, z} - cam.position);
      props->push_back(std::move(p));
    }
  }
}

void AddReefRocks(const SceneLayout &l, const SceneCamera &cam, int w, double z_min, SceneRng &rng,
                  std::vector<Prop> *props) {
  // Rocks and corals in reef colours (browns, olive, violet), never the fin colours.
  static const Albedo kColours[] = {{0.28f, 0.22f, 0.16f},
                                    {0.20f, 0.24f, 0.14f},
                                    {0.30f, 0.20f, 0.30f},
                                    {0.36f, 0.32f, 0.26f},
                                    {0.16f, 0.16f, 0.18f}};
  const int n = 10 + int(rng.Uniform() * 8.0);
  for (int k = 0; k < n; ++k) {
    Prop p;
    const double z = rng.Uniform(z_min, z_min + 9.0);
    const double half = z * (w * 0.5) / cam.f;
    const double x = rng.Uniform(-1.1, 1.1) * half;
    const double r = rng.Uniform(0.2, 0.8);
    AddEllipsoid(Vec3{x, l.floor_depth - 0.1 * r, z}, Vec3{1, 0, 0}, Vec3{0, 0, 1}, Vec3{0, -1, 0},
                 r * rng.Uniform(0.8, 1.4), r, r * rng.Uniform(0.4, 0.9), &p.pts);
    p.albedo = Scale(kColours[int(rng.Uniform() * 5.0) % 5], float(rng.Uniform(0.7, 1.1)));
    p.light = 0.8;
    p.range = Norm(Vec3{x, l.floor_depth, z} - cam.position);
    props->push_back(std::move(p));
  }
}

}  // namespace

SceneLayout LayoutFor(const SceneConfig &c) {
  SceneLayout l;
  switch (c.backdrop) {
    case Backdrop::kPool:
      l.floor_depth = 1.6;
      l.wall_z = 14.0;
      break;
    case Backdrop::kReef:
      l.floor_depth = 2.2;
      break;
    case Backdrop::kOpenWater:
      l.floor_depth = 3.2;
      break;
  }
  l.pitch = 14.0 * M_PI / 180.0;
  return l;
}

float ValueNoise(float x, float y, uint32_t seed) {
  const float fx = std::floor(x), fy = std::floor(y);
  const int ix = int(fx), iy = int(fy);
  const float tx = Smooth(x - fx), ty = Smooth(y - fy);
  const float k = 1.0f / 4294967296.0f;
  const float a = float(Hash2(ix, iy, seed)) * k, b = float(Hash2(ix + 1, iy, seed)) * k;
  const float c = float(Hash2(ix, iy + 1, seed)) * k, d = float(Hash2(ix + 1, iy + 1, seed)) * k;
  return (a + (b - a) * tx) + ((c + (d - c) * tx) - (a + (b - a) * tx)) * ty;
}

float Fbm(float x, float y, uint32_t seed) {
  float sum = 0.0f, amp = 0.5f, norm = 0.0f;
  for (int o = 0; o < 4; ++o) {
    sum += amp * ValueNoise(x, y, seed + uint32_t(o) * 131u);
    norm += amp;
    x = x * 2.03f + 1.7f;
    y = y * 2.03f - 0.9f;
    amp *= 0.5f;
  }
  return sum / norm;
}

void RenderSeafloor(const SceneConfig &c, const SceneLayout &l, const WaterOptics &optics,
                    const SceneCamera &cam, cv::Mat &rgb, cv::Mat &surface) {
  const uint32_t tex_seed = uint32_t(HashKeys(c.seed, 101));
  for (int v = 0; v < rgb.rows; ++v) {
    uint8_t *row = rgb.ptr<uint8_t>(v);
    uint8_t *mrow = surface.ptr<uint8_t>(v);
    for (int u = 0; u < rgb.cols; ++u) {
      const Vec3 d = cam.Ray(u + 0.5, v + 0.5);
      float lin[3];
      double t = -1.0;
      bool wall = false;
      // The floor and the pool's end wall, as seen from where the camera is.
      const double floor_below = l.floor_depth - cam.position.y;
      const double wall_ahead = l.wall_z - cam.position.z;
      if (d.y > 1e-4 && floor_below > 0.0)
        t = floor_below / d.y;
      if (l.wall_z > 0.0 && d.z > 1e-4 && wall_ahead > 0.0) {
        const double tw = wall_ahead / d.z;
        if (t < 0.0 || tw < t)
          t = tw, wall = true;
      }
      if (t > 0.0 && t < 200.0) {
        const Vec3 p = cam.position + d * t;
        // The wall's tiles lie in x-y; its light is dimmer than the floor's.
        const Albedo a = wall ? FloorAlbedo(c.backdrop, float(p.x), float(p.y) + 0.1f, tex_seed)
                              : FloorAlbedo(c.backdrop, float(p.x), float(p.z), tex_seed);
        optics.ShadeLinear(a, t, wall ? 0.6 : 1.0, lin);
        mrow[u] = uint8_t(std::lround(255.0 * optics.Transmission(t)));
      } else {
        optics.VeilLinear(-d.y, lin);
        mrow[u] = 0;
      }
      row[3 * u + 0] = optics.Encode(lin[0]);
      row[3 * u + 1] = optics.Encode(lin[1]);
      row[3 * u + 2] = optics.Encode(lin[2]);
    }
  }

  // Static props, far to near.
  SceneRng rng(c.seed, 202);
  const double tan_bottom = std::tan(l.pitch + std::atan((rgb.rows * 0.5) / cam.f));
  const double z_min = std::max(1.6, l.floor_depth / tan_bottom);
  std::vector<Prop> props;
  if (c.backdrop == Backdrop::kReef)
    AddReefRocks(l, cam, rgb.cols, z_min, rng, &props);
  if (c.coral)
    AddSponges(c, l, cam, rgb.cols, z_min, rng, &props);
  std::sort(props.begin(), props.end(),
            [](const Prop &a, const Prop &b) { return a.range > b.range; });
  HullScratch scratch;
  cv::Rect2f bounds;
  for (const Prop &p : props) {
    FillShadedSolid(rgb, cam, p.pts, optics.Shade(p.albedo, p.range, 0.6 * p.light),
                    optics.Shade(p.albedo, p.range, 1.1 * p.light), &scratch, &bounds);
    FillSolid(surface, cam, p.pts, cv::Scalar(255.0 * optics.Transmission(p.range)), &scratch,
              &bounds);
  }

  // Forward scattering: the whole background is as soft as the water is turbid.
  const double sigma = 0.6 + 1.6 * std::clamp(c.turbidity, 0.0, 1.0);
  cv::GaussianBlur(rgb, rgb, cv::Size(0, 0), sigma);
}

}  // namespace divertrack
