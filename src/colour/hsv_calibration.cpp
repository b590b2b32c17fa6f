#include "colour/hsv_calibration.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace divertrack {

namespace {

// The value at quantile q of a histogram (q in [0, 1]).
template <size_t N>
int Quantile(const std::array<int, N> &hist, int total, double q) {
  const double target = q * (total - 1);
  int seen = 0;
  for (size_t i = 0; i < N; ++i) {
    seen += hist[i];
    if (seen > target)
      return int(i);
  }
  return int(N) - 1;
}

void Widen(int lo, int hi, const CalibrationParams &p, int floor, int limit, int *out_lo,
           int *out_hi) {
  const int margin = std::max(floor, int(std::lround(p.widen * (hi - lo))));
  *out_lo = std::clamp(lo - margin, 0, limit);
  *out_hi = std::clamp(hi + margin, 0, limit);
}

}  // namespace

bool LearnHsvBox(const std::vector<Hsv> &samples, const CalibrationParams &params, HsvBox *box) {
  const int n = int(samples.size());
  if (n < kMinCalibrationSamples)
    return false;
  const double q_lo = std::clamp(params.percentile, 0.0, 0.49), q_hi = 1.0 - q_lo;

  std::array<int, 256> sat{}, val{};
  std::array<int, kHueLimit> hue{};
  double cs = 0.0, sn = 0.0;
  for (const Hsv &c : samples) {
    ++sat[c.s];
    ++val[c.v];
    ++hue[c.h];
    const double a = 2.0 * M_PI * c.h / kHueLimit;
    cs += std::cos(a);
    sn += std::sin(a);
  }
  HsvBox out;
  Widen(Quantile(sat, n, q_lo), Quantile(sat, n, q_hi), params, params.sat_floor, 255, &out.sat_min,
        &out.sat_max);
  Widen(Quantile(val, n, q_lo), Quantile(val, n, q_hi), params, params.val_floor, 255, &out.val_min,
        &out.val_max);

  const bool achromatic =
      Quantile(sat, n, 0.5) < params.achromatic_saturation || std::hypot(cs, sn) < 1e-6 * n;
  out.hue_min = 0;
  out.hue_max = kHueLimit - 1;
  if (!achromatic) {
    // Rotate the hues so their circular mean sits at 90, far from the wrap point.
    double mean = std::atan2(sn, cs) * kHueLimit / (2.0 * M_PI);
    if (mean < 0)
      mean += kHueLimit;
    const int shift = 90 - int(std::lround(mean));
    std::array<int, kHueLimit> rotated{};
    for (int h = 0; h < kHueLimit; ++h)
      rotated[((h + shift) % kHueLimit + kHueLimit) % kHueLimit] += hue[h];
    const int lo = Quantile(rotated, n, q_lo), hi = Quantile(rotated, n, q_hi);
    const int margin = std::max(params.hue_floor, int(std::lround(params.widen * (hi - lo))));
    if (hi - lo + 2 * margin < kHueLimit - 1) {
      auto unrotate = [shift](int h) { return ((h - shift) % kHueLimit + kHueLimit) % kHueLimit; };
      out.hue_min = unrotate(lo - margin);
      out.hue_max = unrotate(hi + margin);
    }
  }
  *box = out;
  return true;
}

Box ClipRegion(int x, int y, int w, int h, int frame_width, int frame_height) {
  const int x0 = std::max(x, 0), y0 = std::max(y, 0);
  const int x1 = int(std::min<int64_t>(int64_t(x) + w, frame_width));
  const int y1 = int(std::min<int64_t>(int64_t(y) + h, frame_height));
  if (x1 <= x0 || y1 <= y0)
    return Box();
  return {x0, y0, x1 - x0, y1 - y0};
}

}  // namespace divertrack
