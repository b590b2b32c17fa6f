#include "sinusoid_fit.h"

#include <algorithm>
#include <cmath>

namespace divertrack {

SinusoidFit::SinusoidFit(int window) : window_(window), cos_(window), sin_(window) {}

double SinusoidFit::ExplainedPower(const double *r, const double *w, const double *basis,
                                   int basis_count, double cycles_per_sample) {
  const int n = window_;
  const double step = 2.0 * M_PI * cycles_per_sample;
  for (int k = 0; k < n; ++k) {
    cos_[k] = std::cos(step * k);
    sin_[k] = std::sin(step * k);
  }
  // Remove from the trial sinusoids what the nuisance regressors already explain.
  for (int j = 0; j < basis_count; ++j) {
    const double *q = basis + j * n;
    double dc = 0.0, ds = 0.0;
    for (int k = 0; k < n; ++k) {
      dc += w[k] * cos_[k] * q[k];
      ds += w[k] * sin_[k] * q[k];
    }
    for (int k = 0; k < n; ++k) {
      cos_[k] -= dc * q[k];
      sin_[k] -= ds * q[k];
    }
  }
  double cc = 0.0, ss = 0.0, cs = 0.0, rc = 0.0, rs = 0.0;
  for (int k = 0; k < n; ++k) {
    cc += w[k] * cos_[k] * cos_[k];
    ss += w[k] * sin_[k] * sin_[k];
    cs += w[k] * cos_[k] * sin_[k];
    rc += w[k] * r[k] * cos_[k];
    rs += w[k] * r[k] * sin_[k];
  }
  const double det = cc * ss - cs * cs;
  if (!(det > 1e-12 * (cc * ss + 1e-300)))
    return 0.0;
  // [rc rs] G^-1 [rc rs]^T: the weighted power of the projection onto span{cos, sin}.
  return (ss * rc * rc - 2.0 * cs * rc * rs + cc * rs * rs) / det;
}

double SinusoidFit::BestFrequency(const double *residual, const double *weights,
                                  const double *basis, int basis_count, double sample_rate,
                                  double min_hz, double max_hz, double step_hz, double *explained) {
  if (explained)
    *explained = 0.0;
  max_hz = std::min(max_hz, 0.5 * sample_rate * 0.98);
  if (window_ == 0 || !(max_hz > min_hz) || !(step_hz > 0.0))
    return 0.0;
  const int steps = std::max(2, static_cast<int>(std::ceil((max_hz - min_hz) / step_hz)));
  const double h = (max_hz - min_hz) / steps;
  int best = 0;
  double best_power = -1.0, before = 0.0, after = 0.0, previous = 0.0;
  for (int i = 0; i <= steps; ++i) {
    const double p =
        ExplainedPower(residual, weights, basis, basis_count, (min_hz + i * h) / sample_rate);
    if (p > best_power) {
      best_power = p;
      best = i;
      before = previous;
      after = 0.0;
    } else if (i == best + 1) {
      after = p;
    }
    previous = p;
  }
  double f = min_hz + best * h;
  if (best > 0 && best < steps) {
    const double denom = before - 2.0 * best_power + after;
    if (denom < 0.0)
      f += h * std::clamp(0.5 * (before - after) / denom, -0.5, 0.5);
  }
  if (explained)
    *explained = best_power;
  return f;
}

}  // namespace divertrack
