#include "fusion/cue_agreement.h"

#include <algorithm>
#include <cmath>

namespace divertrack {

void CueAgreement::Update(double time, bool agree) {
  // Each frame weighs the time it covers (a gap counts at most a second), so the rate means
  // the same at 10 fps and at 60; the first, with no interval yet, weighs a frame at 30 fps.
  const double dt = started_ ? std::clamp(time - last_time_, 0.0, 1.0) : 0.0;
  const double keep = std::exp(-dt / kMemory);
  const double weight = started_ ? dt : 1.0 / 30.0;
  both_ = both_ * keep + weight;
  agreed_ = agreed_ * keep + (agree ? weight : 0.0);
  last_time_ = time;
  started_ = true;
}

double CueAgreement::rate() const {
  return (agreed_ + kPriorRate * kPriorWeight) / (both_ + kPriorWeight);
}

}  // namespace divertrack
