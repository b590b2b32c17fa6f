#include "scene/water_optics.h"

#include <algorithm>
#include <cmath>

namespace divertrack {

void WaterOptics::Configure(const SceneConfig &c) {
  const double tur = std::clamp(c.turbidity, 0.0, 1.0);
  const double depth = std::max(0.0, c.depth);
  // Jerlov-like coefficients: water absorbs red strongly; particles scatter all colours and
  // absorb a little more blue (yellowing murky water).
  const bool pool = c.backdrop == Backdrop::kPool;
  const double kd[3] = {0.30 + 0.10 * tur, 0.070 + 0.12 * tur, 0.050 + 0.16 * tur};
  const double beam[3] = {0.36 + 0.6 * tur, 0.075 + 0.45 * tur, 0.06 + 0.5 * tur};
  // Single-scattering colour of the water body (what the haze looks like).
  const bool reef = c.backdrop == Backdrop::kReef;
  // Horizontal radiance of the water relative to a white diffuser facing up: ~0.2-0.3.
  const double water[3] = {pool ? 0.06 : 0.025, pool ? 0.24 : (reef ? 0.21 : 0.17),
                           pool ? 0.33 : (reef ? 0.25 : 0.27)};
  double e[3];
  for (int i = 0; i < 3; ++i) {
    e[i] = std::exp(-kd[i] * depth);
    beam_[i] = float(beam[i]);
  }
  // Partial automatic white balance towards green (cameras cannot recover lost red), then an
  // auto exposure that puts the horizontal haze at a mid-grey level.
  double gain[3];
  for (int i = 0; i < 3; ++i)
    gain[i] = std::min(4.0, std::pow(e[1] / e[i], 0.55));
  double veil_max = 0.0;
  for (int i = 0; i < 3; ++i)
    veil_max = std::max(veil_max, e[i] * gain[i] * water[i]);
  const double exposure = 0.30 / std::max(veil_max, 1e-6);
  for (int i = 0; i < 3; ++i) {
    light_[i] = float(e[i] * gain[i] * exposure);
    veil_[i] = float(e[i] * gain[i] * water[i] * exposure);
  }
  for (int i = 0; i < kLutSize; ++i)
    lut_[i] = uint8_t(std::lround(255.0 * std::pow(double(i) / (kLutSize - 1), 1.0 / 2.2)));
}

void WaterOptics::VeilLinear(double up, float out[3]) const {
  // Brighter towards the surface, darker looking down.
  const float k = float(std::clamp(1.0 + 0.9 * up, 0.45, 1.8));
  for (int i = 0; i < 3; ++i)
    out[i] = veil_[i] * k;
}

void WaterOptics::ShadeLinear(Albedo a, double distance, double light, float out[3]) const {
  const float alb[3] = {a.r, a.g, a.b};
  for (int i = 0; i < 3; ++i) {
    const float t = std::exp(-beam_[i] * float(distance));
    out[i] = alb[i] * light_[i] * float(light) * t + veil_[i] * (1.0f - t);
  }
}

cv::Scalar WaterOptics::Shade(Albedo a, double distance, double light) const {
  float lin[3];
  ShadeLinear(a, distance, light, lin);
  return cv::Scalar(Encode(lin[0]), Encode(lin[1]), Encode(lin[2]));
}

double WaterOptics::Transmission(double distance) const {
  return std::exp(-beam_[1] * distance);
}

}  // namespace divertrack
