// Temporal analysis of the cell signals: sliding window, causal exponential weighting,
// amplitude spectra and the kick-band score (paper, Sec. III-A, and beyond it).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/diver_frame.h"
#include "gait/cell_grid.h"
#include "gait/common_mode.h"
#include "gait/sinusoid_fit.h"
#include "gait/spectrum_bank.h"

namespace divertrack {

// What shapes the analysis; changing any of it restarts the window.
struct GaitParams {
  double sample_rate = 30.0;    // frames per second of the cell signals
  double window_seconds = 1.0;  // length of the temporal window
  double decay_seconds = 1.0;   // time constant of the causal exponential weighting; 0 = flat
  double min_frequency = 0.5;   // kick band, Hz
  double max_frequency = 3.0;
  bool common_mode_rejection = true;  // remove what all cells share (flicker, exposure)
  bool detrend = true;                // remove each cell's linear drift in the window

  bool operator==(const GaitParams &o) const;
  bool operator!=(const GaitParams &o) const { return !(*this == o); }
};

// How scores become candidates; may change on any frame.
struct GaitSelection {
  double threshold = 0.25;  // minimum score of a candidate, 0..1
  int max_candidates = 5;
  double min_amplitude = 0.25;  // grey levels: an oscillation this large gets half the presence
  int interval = 1;             // analyse every Nth frame once the window is full
};

struct GaitResult {
  std::vector<float> score;               // per cell, row-major, 0..1
  std::vector<float> energy;              // per cell band power
  std::vector<float> frequency;           // per cell dominant in-band frequency, Hz (spectral peak;
                                          // least-squares fit for candidate cells)
  std::vector<GaitCandidate> candidates;  // best first
  int best_cell = -1;                     // highest-scoring cell, or -1
  double sample_rate = 0.0;               // effective rate the spectra were computed at
  std::vector<double> spectrum_frequency;  // Hz of each bin, DC .. Nyquist
  std::vector<double> best_spectrum;       // amplitude (grey levels) of the best cell per bin
};

class GaitDetector {
 public:
  GaitDetector() = default;
  GaitDetector(const CellGrid &grid, const GaitParams &params);

  // The window, in frames, that params give.
  static int WindowFrames(const GaitParams &params);
  // Bytes a detector of `cells` cells allocates for params, known before it is built.
  static size_t BytesNeeded(int cells, const GaitParams &params);

  const GaitParams &params() const { return params_; }
  int window_frames() const { return window_; }
  bool filled() const { return count_ >= window_; }

  // Forgets the history (flush, discontinuity, gap).
  void Reset();
  // Adds one frame of cell means (grid.size() values) at time_seconds (NaN when unknown).
  // Returns true when this frame produced a new result(). Allocates nothing.
  bool Push(const float *means, double time_seconds, const GaitSelection &selection);
  const GaitResult &result() const { return result_; }

 private:
  void Analyse(const GaitSelection &selection);
  double EffectiveSampleRate() const;
  void BuildBasis(const double *common);
  void SelectCandidates(const GaitSelection &selection);
  void FitCandidateFrequencies();

  CellGrid grid_;
  GaitParams params_;
  int cells_ = 0, window_ = 0;
  // Mirrored rings: each sample is written at i and i + window_, so the window, oldest
  // first, is always contiguous at [write_, write_ + window_).
  std::vector<float> rings_;
  std::vector<double> time_ring_;
  std::vector<double> common_;  // the shared signal over the current window
  int write_ = 0;
  int64_t count_ = 0;
  int since_output_ = 0;

  CommonModeEstimator common_mode_;
  SpectrumBank bank_;
  std::vector<double> weights_;  // causal exponential, oldest first
  std::vector<double> basis_;    // orthonormal (weighted) nuisance regressors, row per regressor
  int basis_count_ = 0;
  std::vector<double> residuals_;  // per cell, the window after nuisance removal
  std::vector<double> power_, total_energy_;
  SinusoidFit fit_;
  std::vector<const double *> fit_residuals_;  // the candidates' residuals, best first
  std::vector<double> fit_frequencies_;
  GaitResult result_;
  std::vector<int> order_;
};

}  // namespace divertrack
