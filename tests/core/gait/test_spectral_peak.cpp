#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gait/spectral_peak.h"
#include "gait/spectrum_bank.h"

using namespace divertrack;

TEST(SpectralPeak, InterpolatesBetweenBins) {
  const int n = 32, m = 256;
  SpectrumBank bank(1, m);
  for (double bin : {20.0, 23.3, 41.7, 60.5}) {
    const double f = bin / m;  // cycles per sample
    double *in = bank.input(0);
    for (int k = 0; k < m; ++k)
      in[k] = 0.0;
    for (int k = 0; k < n; ++k) {
      const double hann = 0.5 - 0.5 * std::cos(2 * M_PI * k / (n - 1));
      in[k] = hann * std::sin(2 * M_PI * f * k);
    }
    bank.Execute();
    std::vector<double> p(bank.bins());
    bank.Power(0, p.data());
    EXPECT_NEAR(InterpolatedPeak(p.data(), bank.bins(), 5, 100), bin, 0.25) << bin;
  }
}

TEST(SpectralPeak, EmptyRangeIsMinusOne) {
  std::vector<double> p(10, 1.0);
  EXPECT_EQ(InterpolatedPeak(p.data(), 10, 6, 5), -1.0);
}

TEST(SpectrumBank, ParsevalHolds) {
  const int m = 64;
  SpectrumBank bank(2, m);
  double energy = 0.0;
  for (int k = 0; k < m; ++k) {
    bank.input(1)[k] = std::cos(0.3 * k) + 0.1 * k;
    energy += bank.input(1)[k] * bank.input(1)[k];
  }
  bank.Execute();
  std::vector<double> p(bank.bins());
  bank.Power(1, p.data());
  double sum = p[0] + p[m / 2];
  for (int k = 1; k < m / 2; ++k)
    sum += 2 * p[k];
  EXPECT_NEAR(sum / m, energy, 1e-6 * energy);
}
