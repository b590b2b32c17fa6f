#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "gait/sinusoid_fit.h"

using namespace divertrack;

namespace {

struct Window {
  std::vector<double> weights, basis;  // basis: rows orthonormal under weights
  int basis_count = 0;
};

// The residual of x against the basis.
std::vector<double> Residual(std::vector<double> x, const Window &win) {
  const int n = static_cast<int>(x.size());
  for (int j = 0; j < win.basis_count; ++j) {
    double dot = 0.0;
    for (int k = 0; k < n; ++k)
      dot += win.weights[k] * x[k] * win.basis[j * n + k];
    for (int k = 0; k < n; ++k)
      x[k] -= dot * win.basis[j * n + k];
  }
  return x;
}

// Causal exponential weights and, by weighted Gram-Schmidt, the detector's nuisance
// regressors: constant, linear drift and (when `shared`) an arbitrary shared signal.
Window MakeWindow(int n, double tau, std::mt19937 &rng, bool shared = true) {
  Window win;
  win.weights.resize(n);
  for (int k = 0; k < n; ++k)
    win.weights[k] = std::exp(-(n - 1 - k) / tau);
  std::normal_distribution<double> noise;
  std::vector<std::vector<double>> raw(shared ? 3 : 2, std::vector<double>(n));
  for (int k = 0; k < n; ++k) {
    raw[0][k] = 1.0;
    raw[1][k] = k;
    if (shared)
      raw[2][k] = noise(rng);
  }
  for (const auto &regressor : raw) {
    const std::vector<double> q = Residual(regressor, win);
    double norm = 0.0;
    for (int k = 0; k < n; ++k)
      norm += win.weights[k] * q[k] * q[k];
    for (int k = 0; k < n; ++k)
      win.basis.push_back(q[k] / std::sqrt(norm));
    ++win.basis_count;
  }
  return win;
}

// The textbook fit, written out independently: at each trial frequency, project the sampled
// cos and sin off the basis explicitly and solve the 2x2 normal equations.
double ReferencePower(const std::vector<double> &r, const Window &win, double cycles) {
  const int n = static_cast<int>(r.size());
  std::vector<double> c(n), s(n);
  for (int k = 0; k < n; ++k) {
    c[k] = std::cos(2 * M_PI * cycles * k);
    s[k] = std::sin(2 * M_PI * cycles * k);
  }
  c = Residual(c, win);
  s = Residual(s, win);
  double cc = 0, ss = 0, cs = 0, rc = 0, rs = 0;
  for (int k = 0; k < n; ++k) {
    const double w = win.weights[k];
    cc += w * c[k] * c[k];
    ss += w * s[k] * s[k];
    cs += w * c[k] * s[k];
    rc += w * r[k] * c[k];
    rs += w * r[k] * s[k];
  }
  return (ss * rc * rc - 2 * cs * rc * rs + cc * rs * rs) / (cc * ss - cs * cs);
}

std::vector<double> NoisySinusoid(int n, double fs, double hz, double amplitude, double sigma,
                                  std::mt19937 &rng) {
  std::normal_distribution<double> noise(0.0, sigma);
  std::uniform_real_distribution<double> phase(0.0, 2 * M_PI);
  const double p = phase(rng);
  std::vector<double> x(n);
  for (int k = 0; k < n; ++k)
    x[k] = 100.0 + 0.3 * k + amplitude * std::sin(2 * M_PI * hz * k / fs + p) + noise(rng);
  return x;
}

}  // namespace

TEST(SinusoidFit, GridMaximumMatchesTheTextbookFit) {
  std::mt19937 rng(7);
  for (int n : {30, 60, 150}) {
    const double fs = 30.0;
    const Window win = MakeWindow(n, n / 2.0, rng);
    const auto r = Residual(NoisySinusoid(n, fs, 1.7, 3.0, 2.0, rng), win);
    FrequencySearch search{fs, 0.5, 3.0, 0.02 * fs / n};
    double explained = 0.0;
    SinusoidFit fit(n);
    const double f = fit.BestFrequency(r.data(), win.weights.data(), win.basis.data(),
                                       win.basis_count, search, &explained);
    // The same grid searched by the reference, and the same parabola.
    const int steps = static_cast<int>(std::ceil((3.0 - 0.5) / search.step_hz));
    const double h = 2.5 / steps;
    int best = 0;
    std::vector<double> p(steps + 1);
    for (int g = 0; g <= steps; ++g) {
      p[g] = ReferencePower(r, win, (0.5 + g * h) / fs);
      if (p[g] > p[best])
        best = g;
    }
    ASSERT_GT(best, 0);
    ASSERT_LT(best, steps);
    const double denom = p[best - 1] - 2 * p[best] + p[best + 1];
    const double expected = 0.5 + best * h + h * 0.5 * (p[best - 1] - p[best + 1]) / denom;
    EXPECT_NEAR(f, expected, 1e-6) << n;
    EXPECT_NEAR(explained, p[best], 1e-6 * p[best]) << n;
  }
}

TEST(SinusoidFit, FindsAKickInNoiseWithinAFewHundredthsOfAHertz) {
  std::mt19937 rng(11);
  const int n = 30;  // 1 s at 30 fps: from one to three cycles (less than one is ill-posed once
                     // the drift is removed)
  const Window win = MakeWindow(n, 30.0, rng, false);
  SinusoidFit fit(n);
  for (double hz : {1.1, 1.6, 2.1, 2.7}) {
    const auto r = Residual(NoisySinusoid(n, 30.0, hz, 4.0, 0.5, rng), win);
    const double f = fit.BestFrequency(r.data(), win.weights.data(), win.basis.data(),
                                       win.basis_count, {30.0, 0.5, 3.0, 0.02});
    EXPECT_NEAR(f, hz, 0.03) << hz;
  }
}

TEST(SinusoidFit, BatchesEqualSingleFitsBeyondOnePass) {
  std::mt19937 rng(3);
  const int n = 60, count = SinusoidFit::kSignalsPerPass + 3;
  const Window win = MakeWindow(n, 30.0, rng);
  std::vector<std::vector<double>> signals;
  std::vector<const double *> pointers;
  for (int i = 0; i < count; ++i)
    signals.push_back(Residual(NoisySinusoid(n, 30.0, 0.6 + 0.2 * i, 2.0, 1.0, rng), win));
  for (const auto &s : signals)
    pointers.push_back(s.data());
  const FrequencySearch search{30.0, 0.5, 3.0, 0.01};
  SinusoidFit fit(n);
  std::vector<double> batch(count), explained(count);
  fit.BestFrequencies(pointers.data(), count, win.weights.data(), win.basis.data(), win.basis_count,
                      search, batch.data(), explained.data());
  for (int i = 0; i < count; ++i) {
    double single_explained = 0.0;
    const double single = fit.BestFrequency(signals[i].data(), win.weights.data(), win.basis.data(),
                                            win.basis_count, search, &single_explained);
    EXPECT_EQ(batch[i], single) << i;
    EXPECT_EQ(explained[i], single_explained) << i;
    EXPECT_NEAR(batch[i], 0.6 + 0.2 * i, 0.15) << i;
  }
}

TEST(SinusoidFit, EmptyRangeOrNoWindowGivesZero) {
  std::mt19937 rng(5);
  const Window win = MakeWindow(20, 10.0, rng);
  const auto r = Residual(NoisySinusoid(20, 30.0, 1.0, 2.0, 0.1, rng), win);
  SinusoidFit fit(20);
  double explained = -1.0;
  // Above Nyquist after clamping, reversed, zero step.
  for (FrequencySearch s :
       {FrequencySearch{30.0, 16.0, 20.0, 0.1}, FrequencySearch{30.0, 3.0, 1.0, 0.1},
        FrequencySearch{30.0, 0.5, 3.0, 0.0}}) {
    EXPECT_EQ(fit.BestFrequency(r.data(), win.weights.data(), win.basis.data(), win.basis_count, s,
                                &explained),
              0.0);
    EXPECT_EQ(explained, 0.0);
  }
  SinusoidFit none;
  EXPECT_EQ(none.BestFrequency(r.data(), win.weights.data(), win.basis.data(), win.basis_count,
                               {30.0, 0.5, 3.0, 0.1}),
            0.0);
}
