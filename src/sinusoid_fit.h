// Dominant frequency of a short signal by least-squares sinusoid fitting.
#pragma once

#include <vector>

namespace divertrack {

// A window of one or two kick cycles spreads a peak over the whole band, and the spectrum
// of a real signal also holds the mirror image at -f, so peak-picking an FFT is biased (by
// up to 0.25 Hz at 1.5 Hz in a 1 s window). Fitting a*cos + b*sin at each trial frequency,
// jointly with the nuisance regressors already removed from the signal, is not: for a
// sinusoid in noise its maximum is at the true frequency whatever the window.
class SinusoidFit {
 public:
  SinusoidFit() = default;
  explicit SinusoidFit(int window);

  // `residual` is the weighted-least-squares residual of the signal against `basis`
  // (basis_count rows of `window` values, orthonormal under `weights`). Searches
  // [min_hz, max_hz] on a grid of `step_hz`, then refines the best point by a parabola.
  // Returns the frequency in Hz (0 when the range is empty) and, in *explained, the weighted
  // power the fitted sinusoid explains. Allocates nothing.
  double BestFrequency(const double *residual, const double *weights, const double *basis,
                       int basis_count, double sample_rate, double min_hz, double max_hz,
                       double step_hz, double *explained = nullptr);

 private:
  double ExplainedPower(const double *residual, const double *weights, const double *basis,
                        int basis_count, double cycles_per_sample);

  int window_ = 0;
  std::vector<double> cos_, sin_;
};

}  // namespace divertrack
