#include "gait/sinusoid_fit.h"

#include <algorithm>
#include <cmath>

namespace divertrack {

namespace {

double Dot(const double *a, const double *b, int n) {
  double sum = 0.0;
  for (int k = 0; k < n; ++k)
    sum += a[k] * b[k];
  return sum;
}

double WeightedDot(const double *w, const double *a, const double *b, int n) {
  double sum = 0.0;
  for (int k = 0; k < n; ++k)
    sum += w[k] * a[k] * b[k];
  return sum;
}

// Running best of the grid for one signal, with its neighbours for the parabola.
struct GridBest {
  int index = 0;
  double power = -1.0, before = 0.0, after = 0.0, previous = 0.0;

  void Add(int i, double p) {
    if (p > power) {
      power = p;
      index = i;
      before = previous;
      after = 0.0;
    } else if (i == index + 1) {
      after = p;
    }
    previous = p;
  }
};

}  // namespace

SinusoidFit::SinusoidFit(int window)
    : window_(window),
      cos_(window),
      sin_(window),
      weighted_(static_cast<size_t>(kSignalsPerPass) * window) {}

double SinusoidFit::BestFrequency(const double *residual, const double *weights,
                                  const double *basis, int basis_count,
                                  const FrequencySearch &search, double *explained) {
  double frequency = 0.0;
  BestFrequencies(&residual, 1, weights, basis, basis_count, search, &frequency, explained);
  return frequency;
}

void SinusoidFit::BestFrequencies(const double *const *residuals, int count, const double *weights,
                                  const double *basis, int basis_count,
                                  const FrequencySearch &search, double *frequency,
                                  double *explained) {
  for (int first = 0; first < count; first += kSignalsPerPass)
    FitPass(residuals + first, std::min(kSignalsPerPass, count - first), weights, basis,
            basis_count, search, frequency + first, explained ? explained + first : nullptr);
}

void SinusoidFit::FitPass(const double *const *residuals, int count, const double *w,
                          const double *basis, int basis_count, const FrequencySearch &search,
                          double *frequency, double *explained) {
  for (int i = 0; i < count; ++i) {
    frequency[i] = 0.0;
    if (explained)
      explained[i] = 0.0;
  }
  const double fs = search.sample_rate;
  const double min_hz = search.min_hz;
  const double max_hz = std::min(search.max_hz, 0.5 * fs * 0.98);
  basis_count = std::max(basis_count, 0);
  if (window_ == 0 || count <= 0 || !(fs > 0.0) || !(max_hz > min_hz) || !(search.step_hz > 0.0))
    return;
  const int n = window_;
  for (int i = 0; i < count; ++i) {
    double *wr = &weighted_[static_cast<size_t>(i) * n];
    for (int k = 0; k < n; ++k)
      wr[k] = w[k] * residuals[i][k];
  }

  const int steps = std::max(2, static_cast<int>(std::ceil((max_hz - min_hz) / search.step_hz)));
  const double h = (max_hz - min_hz) / steps;
  GridBest best[kSignalsPerPass];
  for (int g = 0; g <= steps; ++g) {
    // The trial sinusoids by rotation: one sincos per grid point instead of one per sample
    // (the error grows by an ulp or so per sample, far below what the fit resolves).
    const double step = 2.0 * M_PI * (min_hz + g * h) / fs;
    const double rc = std::cos(step), rs = std::sin(step);
    double c = 1.0, s = 0.0;
    for (int k = 0; k < n; ++k) {
      cos_[k] = c;
      sin_[k] = s;
      const double next = c * rc - s * rs;
      s = s * rc + c * rs;
      c = next;
    }
    // The Gram matrix of the trial sinusoids once the nuisance regressors are projected out:
    // with q_j orthonormal under w, <P cos, P sin> = <cos, sin> - sum_j <cos, q_j><sin, q_j>.
    double cc = WeightedDot(w, cos_.data(), cos_.data(), n);
    double ss = WeightedDot(w, sin_.data(), sin_.data(), n);
    double cs = WeightedDot(w, cos_.data(), sin_.data(), n);
    for (int j = 0; j < basis_count; ++j) {
      const double *q = basis + static_cast<size_t>(j) * n;
      const double dc = WeightedDot(w, cos_.data(), q, n);
      const double ds = WeightedDot(w, sin_.data(), q, n);
      cc -= dc * dc;
      ss -= ds * ds;
      cs -= dc * ds;
    }
    const double det = cc * ss - cs * cs;
    const bool solvable = det > 1e-12 * (cc * ss + 1e-300);
    for (int i = 0; i < count; ++i) {
      double power = 0.0;
      if (solvable) {
        // The residual is already orthogonal to the basis, so its products with the
        // projected sinusoids are its products with the sinusoids themselves.
        const double *wr = &weighted_[static_cast<size_t>(i) * n];
        const double xc = Dot(wr, cos_.data(), n), xs = Dot(wr, sin_.data(), n);
        // [xc xs] G^-1 [xc xs]^T: the weighted power of the projection onto span{cos, sin}.
        power = (ss * xc * xc - 2.0 * cs * xc * xs + cc * xs * xs) / det;
      }
      best[i].Add(g, power);
    }
  }

  for (int i = 0; i < count; ++i) {
    const GridBest &b = best[i];
    double f = min_hz + b.index * h;
    if (b.index > 0 && b.index < steps) {
      const double denom = b.before - 2.0 * b.power + b.after;
      if (denom < 0.0)
        f += h * std::clamp(0.5 * (b.before - b.after) / denom, -0.5, 0.5);
    }
    frequency[i] = f;
    if (explained)
      explained[i] = std::max(b.power, 0.0);
  }
}

}  // namespace divertrack
