#include "scene/surface_waves.h"

#include <cmath>

#include "scene/scene_random.h"

namespace divertrack {

void SurfaceWaves::Configure(uint32_t seed) {
  SceneRng rng(seed, 1010);
  const double wind = rng.Uniform(0, 2 * M_PI);
  // Equal slope per wave: the slope spectrum of a short wind sea is roughly flat here.
  const double slope = kSlopeRms * std::sqrt(2.0 / kCount);
  for (Wave &w : waves_) {
    const double ang = wind + rng.Uniform(-1.0, 1.0);  // a +-57 degree spread about the wind
    const double k = 2 * M_PI / rng.Uniform(kMinWavelength, kMaxWavelength);
    w = {k * std::cos(ang), k * std::sin(ang), slope / k, std::sqrt(9.81 * k),
         rng.Uniform(0, 2 * M_PI)};
  }
}

void SurfaceWaves::StartLine(double t, double x0, double dx, double z, Line *line) const {
  for (int i = 0; i < kCount; ++i) {
    const Wave &w = waves_[i];
    line->at[i] = std::polar(1.0, w.kx * x0 + w.kz * z - w.omega * t + w.phase);
    line->step[i] = std::polar(1.0, w.kx * dx);
  }
}

double SurfaceWaves::FocusedLight(const Line &line, double focus, double blur) const {
  // h = sum a sin(phase): its Hessian is -sum a k k^T sin(phase).
  double hxx = 0, hxz = 0, hzz = 0;
  for (int i = 0; i < kCount; ++i) {
    const Wave &w = waves_[i];
    const double s = w.amp * line.at[i].imag();
    hxx -= s * w.kx * w.kx;
    hxz -= s * w.kx * w.kz;
    hzz -= s * w.kz * w.kz;
  }
  const double det = (1 + focus * hxx) * (1 + focus * hzz) - focus * focus * hxz * hxz;
  return 1.0 / std::sqrt(det * det + blur * blur);
}

void SurfaceWaves::Slope(const Line &line, double *sx, double *sz) const {
  *sx = *sz = 0;
  for (int i = 0; i < kCount; ++i) {
    const Wave &w = waves_[i];
    const double c = w.amp * line.at[i].real();
    *sx += c * w.kx;
    *sz += c * w.kz;
  }
}

}  // namespace divertrack
