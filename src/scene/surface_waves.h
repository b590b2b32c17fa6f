// The wind waves on the water surface: a few travelling gravity waves around one wind
// direction, 0.3-1 m long, with deep-water dispersion (omega^2 = g k, so 1.2-2.3 Hz) and the
// slope spread of a light breeze. They focus sunlight into the caustic network on the floor
// and make the underside of the surface glint.
#pragma once

#include <complex>
#include <cstdint>

namespace divertrack {

class SurfaceWaves {
 public:
  static constexpr int kCount = 8;
  static constexpr double kMinWavelength = 0.3, kMaxWavelength = 1.0;  // m
  // RMS surface slope (Cox and Munk: sigma^2 = 0.003 + 0.00512 W at W = 3 m/s wind).
  static constexpr double kSlopeRms = 0.136;

  struct Wave {
    double kx, kz;  // wavevector on the surface, rad/m (x right, z away from the camera)
    double amp;     // height amplitude, m
    double omega;   // rad/s
    double phase;
  };

  void Configure(uint32_t seed);
  const Wave &wave(int i) const { return waves_[i]; }

  // The waves' phasors e^(i phase) at time t along the line of surface points (x0 + n dx, z),
  // n = 0, 1, ...: Start, then read and Advance once per point (a rotation, no trigonometry).
  struct Line {
    std::complex<double> at[kCount], step[kCount];
    void Advance() {
      for (int i = 0; i < kCount; ++i)
        at[i] *= step[i];
    }
  };
  void StartLine(double t, double x0, double dx, double z, Line *line) const;

  // Irradiance on a plane `focus` metres (of equivalent air path: depth times 1 - 1/n)
  // under the surface point of `line`, relative to a flat surface: 1 / |det J| of the
  // refracted-ray map, with `blur` (the sun's disc) bounding it at the folds.
  double FocusedLight(const Line &line, double focus, double blur) const;
  // Surface slope (dh/dx, dh/dz) at the point of `line`.
  void Slope(const Line &line, double *sx, double *sz) const;

 private:
  Wave waves_[kCount] = {};
};

}  // namespace divertrack
