#include "colour/fin_colour_model.h"

#include <algorithm>

namespace divertrack {

namespace {

constexpr int kH = FinColourModel::kHueBins, kS = FinColourModel::kSatBins,
              kV = FinColourModel::kValBins;

inline int Index(int h, int s, int v) {
  return (h * kS + s) * kV + v;
}

// A [1 2 1] / 4 blur along each axis (hue wraps, saturation and value stop at their ends):
// a colour the region holds spreads to its neighbours, so shading the region missed, and
// noise, still find the fins' bins.
void Smooth(std::vector<double> *hist, std::vector<double> *scratch) {
  std::vector<double> &a = *hist, &b = *scratch;
  b.assign(a.size(), 0.0);
  for (int h = 0; h < kH; ++h)
    for (int s = 0; s < kS; ++s)
      for (int v = 0; v < kV; ++v)
        b[Index(h, s, v)] = 0.25 * a[Index((h + kH - 1) % kH, s, v)] + 0.5 * a[Index(h, s, v)] +
                            0.25 * a[Index((h + 1) % kH, s, v)];
  for (int h = 0; h < kH; ++h)
    for (int s = 0; s < kS; ++s)
      for (int v = 0; v < kV; ++v)
        a[Index(h, s, v)] = 0.25 * b[Index(h, std::max(s - 1, 0), v)] + 0.5 * b[Index(h, s, v)] +
                            0.25 * b[Index(h, std::min(s + 1, kS - 1), v)];
  for (int h = 0; h < kH; ++h)
    for (int s = 0; s < kS; ++s)
      for (int v = 0; v < kV; ++v)
        b[Index(h, s, v)] = 0.25 * a[Index(h, s, std::max(v - 1, 0))] + 0.5 * a[Index(h, s, v)] +
                            0.25 * a[Index(h, s, std::min(v + 1, kV - 1))];
  a.swap(b);
}

// Normalised, smoothed histogram of the samples.
void Density(const std::vector<Hsv> &samples, std::vector<double> *hist,
             std::vector<double> *scratch) {
  hist->assign(FinColourModel::kBins, 0.0);
  for (const Hsv &c : samples)
    (*hist)[FinColourModel::Bin(c)] += 1.0;
  Smooth(hist, scratch);
  const double n = double(samples.size());
  for (double &x : *hist)
    x /= n;
}

}  // namespace

bool FinColourModel::Learn(const std::vector<Hsv> &region, const std::vector<Hsv> &surround,
                           const FinColourParams &params, HsvBox *envelope) {
  if (int(region.size()) < kMinCalibrationSamples || surround.empty())
    return false;
  Density(region, &region_hist_, &scratch_);
  Density(surround, &surround_hist_, &scratch_);
  const double prior = std::max(params.prior, 1e-9) / kBins;
  std::array<uint8_t, kBins> accepted{};
  for (int i = 0; i < kBins; ++i)
    accepted[i] = region_hist_[i] + prior >= params.min_ratio * (surround_hist_[i] + prior);
  inliers_.clear();
  for (const Hsv &c : region)
    if (accepted[Bin(c)])
      inliers_.push_back(c);
  HsvBox box;
  if (!LearnHsvBox(inliers_, params.envelope, &box))
    return false;
  accepted_ = accepted;
  learnt_ = true;
  ++generation_;
  *envelope = box;
  return true;
}

int FinColourModel::accepted_bins() const {
  return int(std::count(accepted_.begin(), accepted_.end(), uint8_t{1}));
}

}  // namespace divertrack
