// The fins' colours learnt against their surroundings: hue x saturation x value histograms of
// the fins' region and of the frame around it, and the colours whose likelihood ratio
// p(colour | fins) / p(colour | surroundings) is high. A region that holds some water still
// gives the fins' colours only: water is at least as common around the fins as among them.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "colour/hsv_box.h"
#include "colour/hsv_calibration.h"

namespace divertrack {

struct FinColourParams {
  // A colour is the fins' when it is this many times likelier in the region than around it.
  double min_ratio = 3.0;
  // Both densities get this much mass spread evenly over all bins: a colour seen a few times
  // in the region and never around it is not a certainty.
  double prior = 0.05;
  // The envelope (the HSV box read back as the threshold properties) from the region's
  // samples of the accepted colours.
  CalibrationParams envelope;
};

class FinColourModel {
 public:
  // OpenCV HSV quantised to 60 x 8 x 8 bins: 3 hue units (6 degrees) a bin, so water 10
  // degrees from the fins falls two bins away.
  static constexpr int kHueBins = 60, kSatBins = 8, kValBins = 8;
  static constexpr int kBins = kHueBins * kSatBins * kValBins;

  static int Bin(const Hsv &c) {
    return (c.h * kHueBins / kHueLimit) * kSatBins * kValBins + (c.s >> 5) * kValBins + (c.v >> 5);
  }

  // Learns from the region's and the surroundings' samples (balanced HSV). Returns false,
  // leaving the model as it was, when the region has too few samples, the surroundings none,
  // or too few of the region's samples have a colour that passes the ratio. On success *envelope is
  // the box around the region's accepted samples.
  bool Learn(const std::vector<Hsv> &region, const std::vector<Hsv> &surround,
             const FinColourParams &params, HsvBox *envelope);
  bool Accepts(const Hsv &c) const { return learnt_ && accepted_[Bin(c)]; }
  bool learnt() const { return learnt_; }
  // Changes on every successful Learn: what a table built from the model compares.
  uint32_t generation() const { return generation_; }
  int accepted_bins() const;

 private:
  std::array<uint8_t, kBins> accepted_{};
  bool learnt_ = false;
  uint32_t generation_ = 0;
  // Scratch for Learn (calibration is rare; kept to not allocate per request).
  std::vector<double> region_hist_, surround_hist_, scratch_;
  std::vector<Hsv> inliers_;
};

}  // namespace divertrack
