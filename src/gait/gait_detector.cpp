#include "gait/gait_detector.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gait/sinusoid_fit.h"
#include "gait/spectral_peak.h"

namespace divertrack {

namespace {

int NextPowerOfTwo(int n) {
  int p = 1;
  while (p < n)
    p <<= 1;
  return p;
}

// Below this many cells the median is no longer a robust estimate of the shared signal.
constexpr int kMinCellsForCommonMode = 5;
// Zero-padding factor: the spectra are sampled four times finer than the window resolves,
// which makes the peak interpolation accurate to a few hundredths of a bin.
constexpr int kPadding = 4;
// Salience: band power against kSalienceMedianWeight times the median cell's band power.
constexpr double kSalienceMedianWeight = 2.0;

double SampleRate(const GaitParams &params) {
  return params.sample_rate > 0.0 ? params.sample_rate : 30.0;
}

int FftSize(int window) {
  return std::max(64, kPadding * NextPowerOfTwo(window));
}

}  // namespace

bool GaitParams::operator==(const GaitParams &o) const {
  return sample_rate == o.sample_rate && window_seconds == o.window_seconds &&
         decay_seconds == o.decay_seconds && min_frequency == o.min_frequency &&
         max_frequency == o.max_frequency && common_mode_rejection == o.common_mode_rejection &&
         detrend == o.detrend;
}

int GaitDetector::WindowFrames(const GaitParams &params) {
  return static_cast<int>(
      std::clamp<long>(std::lround(params.window_seconds * SampleRate(params)), 4, 4096));
}

size_t GaitDetector::BytesNeeded(int cells, const GaitParams &params) {
  const size_t w = WindowFrames(params), m = FftSize(static_cast<int>(w)), bins = m / 2 + 1;
  // Per cell: the mirrored ring (floats), the residuals, the FFT input and output, the
  // common-mode estimator's two doubles, the result's three floats, and the scratch (total
  // energy, order, fit pointers and frequencies, a reserved candidate).
  const size_t per_cell = 2 * w * sizeof(float) + w * sizeof(double) + m * sizeof(double) +
                          bins * 2 * sizeof(double) + 2 * sizeof(double) + 3 * sizeof(float) +
                          sizeof(double) + sizeof(int) + sizeof(const double *) + sizeof(double) +
                          sizeof(GaitCandidate);
  return static_cast<size_t>(std::max(cells, 0)) * per_cell;
}

GaitDetector::GaitDetector(const CellGrid &grid, const GaitParams &params)
    : grid_(grid), params_(params), cells_(grid.size()) {
  const double fs = SampleRate(params_);
  params_.sample_rate = fs;
  window_ = WindowFrames(params_);
  const int fft_size = FftSize(window_);
  bank_ = SpectrumBank(std::max(cells_, 0), fft_size);

  weights_.resize(window_);
  const double tau = params_.decay_seconds * fs;
  for (int k = 0; k < window_; ++k)
    weights_[k] = tau > 0.0 ? std::exp(-(window_ - 1 - k) / tau) : 1.0;

  rings_.assign(static_cast<size_t>(cells_) * 2 * window_, 0.0f);
  common_.assign(window_, 0.0);
  time_ring_.assign(2 * window_, std::numeric_limits<double>::quiet_NaN());
  common_mode_ = CommonModeEstimator(cells_, window_);
  basis_.assign(3 * window_, 0.0);
  residuals_.assign(static_cast<size_t>(cells_) * window_, 0.0);
  fit_ = SinusoidFit(window_);
  power_.assign(bank_.bins(), 0.0);
  total_energy_.assign(cells_, 0.0);
  order_.reserve(cells_);
  fit_residuals_.reserve(cells_);
  fit_frequencies_.reserve(cells_);

  result_.score.assign(cells_, 0.0f);
  result_.energy.assign(cells_, 0.0f);
  result_.frequency.assign(cells_, 0.0f);
  result_.candidates.reserve(cells_);
  result_.spectrum_frequency.assign(bank_.bins(), 0.0);
  result_.best_spectrum.assign(bank_.bins(), 0.0);
}

void GaitDetector::Reset() {
  count_ = 0;
  write_ = 0;
  since_output_ = 0;
  result_.candidates.clear();
  result_.best_cell = -1;
}

bool GaitDetector::Push(const float *means, double time_seconds, const GaitSelection &selection) {
  if (cells_ == 0)
    return false;
  const int w = window_, p = write_;
  for (int c = 0; c < cells_; ++c) {
    float *ring = &rings_[static_cast<size_t>(c) * 2 * w];
    ring[p] = ring[p + w] = means[c];
  }
  time_ring_[p] = time_ring_[p + w] = time_seconds;
  write_ = (p + 1) % w;
  ++count_;

  if (count_ < w)
    return false;
  if (count_ > w && ++since_output_ < std::max(1, selection.interval))
    return false;
  since_output_ = 0;
  Analyse(selection);
  return true;
}

double GaitDetector::EffectiveSampleRate() const {
  const double nominal = params_.sample_rate;
  const double first = time_ring_[write_], last = time_ring_[write_ + window_ - 1];
  if (!std::isfinite(first) || !std::isfinite(last) || last <= first)
    return nominal;
  const double measured = (window_ - 1) / (last - first);
  // Timestamps that disagree wildly with the nominal rate are more likely broken than right.
  return (measured > 0.5 * nominal && measured < 2.0 * nominal) ? measured : nominal;
}

void GaitDetector::BuildBasis(const double *common) {
  // Weighted Gram-Schmidt over the nuisance regressors: constant, linear drift, shared signal.
  const int w = window_;
  basis_count_ = 0;
  auto add = [&](auto value_at) {
    double *q = &basis_[basis_count_ * w];
    for (int k = 0; k < w; ++k)
      q[k] = value_at(k);
    double original = 0.0;
    for (int k = 0; k < w; ++k)
      original += weights_[k] * q[k] * q[k];
    for (int j = 0; j < basis_count_; ++j) {
      const double *b = &basis_[j * w];
      double dot = 0.0;
      for (int k = 0; k < w; ++k)
        dot += weights_[k] * q[k] * b[k];
      for (int k = 0; k < w; ++k)
        q[k] -= dot * b[k];
    }
    double norm = 0.0;
    for (int k = 0; k < w; ++k)
      norm += weights_[k] * q[k] * q[k];
    if (!(norm > 1e-12 * original) || !(norm > 1e-30))
      return;  // degenerate: contributes nothing
    const double inv = 1.0 / std::sqrt(norm);
    for (int k = 0; k < w; ++k)
      q[k] *= inv;
    ++basis_count_;
  };
  add([](int) { return 1.0; });
  if (params_.detrend)
    add([w](int k) { return (k - 0.5 * (w - 1)) / w; });
  if (common)
    add([common](int k) { return common[k]; });
}

void GaitDetector::Analyse(const GaitSelection &selection) {
  const int w = window_, m = bank_.fft_size(), bins = bank_.bins();
  const double fs = EffectiveSampleRate();
  result_.sample_rate = fs;
  const bool reject_common = params_.common_mode_rejection && cells_ >= kMinCellsForCommonMode;
  if (reject_common)
    common_mode_.Estimate(&rings_[write_], static_cast<size_t>(2) * w, common_.data());
  BuildBasis(reject_common ? common_.data() : nullptr);

  double sum_w2 = 0.0, sum_w = 0.0;
  for (double v : weights_) {
    sum_w2 += v * v;
    sum_w += v;
  }
  // One-sided power to mean-square grey levels: a sinusoid of amplitude A gives A^2 / 2.
  const double to_power = 2.0 / (static_cast<double>(m) * sum_w2);

  for (int c = 0; c < cells_; ++c) {
    const float *x = &rings_[static_cast<size_t>(c) * 2 * w + write_];
    double *r = &residuals_[static_cast<size_t>(c) * w];
    for (int k = 0; k < w; ++k)
      r[k] = x[k];
    for (int j = 0; j < basis_count_; ++j) {
      const double *q = &basis_[j * w];
      double dot = 0.0;
      for (int k = 0; k < w; ++k)
        dot += weights_[k] * r[k] * q[k];
      for (int k = 0; k < w; ++k)
        r[k] -= dot * q[k];
    }
    double *in = bank_.input(c);
    for (int k = 0; k < w; ++k)
      in[k] = weights_[k] * r[k];
  }
  bank_.Execute();

  const int lo = std::max(1, static_cast<int>(std::ceil(params_.min_frequency * m / fs)));
  const int hi = std::min(bins - 1, static_cast<int>(std::floor(params_.max_frequency * m / fs)));
  for (int c = 0; c < cells_; ++c) {
    bank_.Power(c, power_.data());
    double total = 0.0, band = 0.0;
    for (int k = 1; k < bins; ++k)
      total += power_[k];
    for (int k = lo; k <= hi; ++k)
      band += power_[k];
    const double peak = InterpolatedPeak(power_.data(), bins, lo, hi);
    result_.energy[c] = static_cast<float>(band * to_power);
    result_.frequency[c] = static_cast<float>(peak > 0.0 ? peak * fs / m : 0.0);
    total_energy_[c] = total * to_power;
  }

  // Score = purity (share of the cell's non-DC power in the band) x presence (band power
  // against the amplitude floor) x salience (against the typical cell of this frame).
  order_.clear();
  for (int c = 0; c < cells_; ++c)
    order_.push_back(c);
  auto mid = order_.begin() + cells_ / 2;
  std::nth_element(order_.begin(), mid, order_.end(),
                   [&](int a, int b) { return result_.energy[a] < result_.energy[b]; });
  const double median = result_.energy[*mid];
  const double floor_power = 0.5 * selection.min_amplitude * selection.min_amplitude;
  result_.best_cell = -1;
  const int cols = grid_.columns(), rows = grid_.rows();
  for (int c = 0; c < cells_; ++c) {
    const double e = result_.energy[c];
    const double purity = total_energy_[c] > 0.0 ? e / total_energy_[c] : 0.0;
    const double presence = e / (e + floor_power + 1e-12);
    const double salience = e / (e + kSalienceMedianWeight * median + 1e-12);
    // Isolation: against the ring of cells two steps away, which do not overlap this one. A
    // kick is compact; caustics, a lit sea floor or a swaying meadow move whole regions.
    const int cc = c % cols, cr = c / cols;
    double ring = 0.0;
    int ring_cells = 0;
    for (int dr = -2; dr <= 2; ++dr)
      for (int dc = -2; dc <= 2; ++dc) {
        if (std::max(std::abs(dr), std::abs(dc)) != 2)
          continue;
        const int nc = cc + dc, nr = cr + dr;
        if (nc < 0 || nr < 0 || nc >= cols || nr >= rows)
          continue;
        ring += result_.energy[grid_.index(nc, nr)];
        ring_cells++;
      }
    const double isolation = ring_cells ? e / (e + ring / ring_cells + 1e-12) : 1.0;
    const double score = (lo <= hi) ? purity * presence * salience * isolation : 0.0;
    result_.score[c] = static_cast<float>(score);
    if (result_.best_cell < 0 || score > result_.score[result_.best_cell])
      result_.best_cell = c;
  }

  bank_.Power(result_.best_cell, power_.data());
  for (int k = 0; k < bins; ++k) {
    result_.spectrum_frequency[k] = k * fs / m;
    result_.best_spectrum[k] = k == 0 ? 0.0 : 2.0 * std::sqrt(power_[k]) / sum_w;
  }
  SelectCandidates(selection);
  FitCandidateFrequencies();
}

void GaitDetector::FitCandidateFrequencies() {
  fit_residuals_.clear();
  for (const GaitCandidate &cand : result_.candidates)
    fit_residuals_.push_back(
        &residuals_[static_cast<size_t>(grid_.index(cand.column, cand.row)) * window_]);
  fit_frequencies_.resize(fit_residuals_.size());
  FrequencySearch search;
  search.sample_rate = result_.sample_rate;
  search.min_hz = params_.min_frequency;
  search.max_hz = params_.max_frequency;
  // A grid step of a fiftieth of the window's resolution, refined by a parabola.
  search.step_hz = 0.02 / params_.window_seconds;
  fit_.BestFrequencies(fit_residuals_.data(), static_cast<int>(fit_residuals_.size()),
                       weights_.data(), basis_.data(), basis_count_, search,
                       fit_frequencies_.data());
  for (size_t i = 0; i < result_.candidates.size(); ++i) {
    GaitCandidate &cand = result_.candidates[i];
    cand.frequency = fit_frequencies_[i];
    result_.frequency[grid_.index(cand.column, cand.row)] = static_cast<float>(cand.frequency);
  }
}

void GaitDetector::SelectCandidates(const GaitSelection &selection) {
  result_.candidates.clear();
  const int cols = grid_.columns(), rows = grid_.rows();
  const auto &score = result_.score;
  order_.clear();
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const int i = grid_.index(c, r);
      if (score[i] < selection.threshold || score[i] <= 0.0f)
        continue;
      // A local maximum of the 8-neighbourhood; ties go to the earlier cell.
      bool peak = true;
      for (int dr = -1; dr <= 1 && peak; ++dr)
        for (int dc = -1; dc <= 1 && peak; ++dc) {
          const int nc = c + dc, nr = r + dr;
          if ((dc == 0 && dr == 0) || nc < 0 || nr < 0 || nc >= cols || nr >= rows)
            continue;
          const int j = grid_.index(nc, nr);
          peak = j < i ? score[j] < score[i] : score[j] <= score[i];
        }
      if (peak)
        order_.push_back(i);
    }
  }
  std::sort(order_.begin(), order_.end(), [&](int a, int b) { return score[a] > score[b]; });
  const int n = std::min<int>(order_.size(), std::max(0, selection.max_candidates));
  for (int k = 0; k < n; ++k) {
    const int i = order_[k], c = i % cols, r = i / cols;
    // Centre of the neighbouring cells weighted by band power, among those scoring at least
    // half the peak: the kick usually straddles two overlapping cells.
    double wsum = 0.0, xsum = 0.0, ysum = 0.0;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        const int nc = c + dc, nr = r + dr;
        if (nc < 0 || nr < 0 || nc >= cols || nr >= rows)
          continue;
        const int j = grid_.index(nc, nr);
        if (score[j] < 0.5f * score[i])
          continue;
        const CellBox b = grid_.cell(nc, nr);
        const double wt = result_.energy[j];
        wsum += wt;
        xsum += wt * (b.x + 0.5 * b.width);
        ysum += wt * (b.y + 0.5 * b.height);
      }
    const CellBox cell = grid_.cell(c, r);
    GaitCandidate cand;
    cand.column = c;
    cand.row = r;
    cand.score = score[i];
    cand.frequency = result_.frequency[i];
    cand.energy = result_.energy[i];
    cand.box = cell;
    if (wsum > 0.0) {
      const int cx = static_cast<int>(std::lround(xsum / wsum - 0.5 * cell.width));
      const int cy = static_cast<int>(std::lround(ysum / wsum - 0.5 * cell.height));
      cand.box.x = std::clamp(cx, 0, grid_.frame_width() - cell.width);
      cand.box.y = std::clamp(cy, 0, grid_.frame_height() - cell.height);
    }
    result_.candidates.push_back(cand);
  }
}

}  // namespace divertrack
