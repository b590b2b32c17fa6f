// Dominant frequency of a short signal by least-squares sinusoid fitting.
#pragma once

#include <vector>

namespace divertrack {

// The frequency grid a fit searches: [min_hz, max_hz] in steps of about step_hz, at
// sample_rate samples per second.
struct FrequencySearch {
  double sample_rate = 30.0;
  double min_hz = 0.5, max_hz = 3.0;
  double step_hz = 0.02;
};

// A window of one or two kick cycles spreads a peak over the whole band, and the spectrum
// of a real signal also holds the mirror image at -f, so peak-picking an FFT is biased (by
// up to 0.25 Hz at 1.5 Hz in a 1 s window). Fitting a*cos + b*sin at each trial frequency,
// jointly with the nuisance regressors already removed from the signal, is not: for a
// sinusoid in noise its maximum is at the true frequency whatever the window.
class SinusoidFit {
 public:
  // Signals fitted in one pass over the grid; more are done in further passes.
  static constexpr int kSignalsPerPass = 8;

  SinusoidFit() = default;
  explicit SinusoidFit(int window);

  // Each of the `count` residuals is the weighted-least-squares residual of a signal against
  // `basis` (basis_count rows of `window` values, orthonormal under `weights`). Searches the
  // grid, then refines each signal's best point by a parabola. Writes the frequency in Hz (0
  // when the range is empty) and, when `explained` is not null, the weighted power the fitted
  // sinusoid explains. The trial sinusoids and their projections are shared by all the
  // signals. Allocates nothing.
  void BestFrequencies(const double *const *residuals, int count, const double *weights,
                       const double *basis, int basis_count, const FrequencySearch &search,
                       double *frequency, double *explained = nullptr);
  // One signal: returns its frequency.
  double BestFrequency(const double *residual, const double *weights, const double *basis,
                       int basis_count, const FrequencySearch &search, double *explained = nullptr);

 private:
  void FitPass(const double *const *residuals, int count, const double *weights,
               const double *basis, int basis_count, const FrequencySearch &search,
               double *frequency, double *explained);

  int window_ = 0;
  std::vector<double> cos_, sin_;  // the trial sinusoids at one grid frequency
  std::vector<double> weighted_;   // weights times each residual, kSignalsPerPass rows
};

}  // namespace divertrack
