// The water's veiling light: what a fin's own colour is mixed with on its way to the camera.
//
// Light from a fin at distance d reaches the camera as I = t J + (1 - t) B, where J is the
// fin's colour as lit, t = exp(-c d) the water's transmission over d, and B the veiling
// light, the colour a line of sight into open water sees. A black fin at 5 m in green water
// is not black but darkened water (I = (1 - t) B); an orange one drifts towards the water's
// hue. A fixed HSV box sees neither. Testing J = (I - (1 - t) B) / t against the box, for
// transmissions from 1 down to a floor, finds them; a colour that would need a negative J
// (a channel darker than the veil alone gives) cannot be seen through that much water.
#pragma once

namespace divertrack {

struct VeilingLight {
  bool known = false;
  double rgb[3] = {0.0, 0.0, 0.0};  // raw R'G'B' 0-255, before white balance

  bool operator==(const VeilingLight &o) const {
    return known == o.known && rgb[0] == o.rgb[0] && rgb[1] == o.rgb[1] && rgb[2] == o.rgb[2];
  }
  bool operator!=(const VeilingLight &o) const { return !(*this == o); }
};

// The transmissions tested, from 1 down: steps of kTransmissionStep, the last at the floor.
constexpr double kTransmissionStep = 0.1;
// Codes a channel may fall below the veil alone (noise, compression, the cell's quantum).
constexpr double kVeilNoise = 6.0;
// Below this, J would be the noise amplified more than tenfold.
constexpr double kMinTransmissionLimit = 0.1;

// Calls accept(J) with the fin colour J (raw R'G'B', clamped to 0-255) that `rgb` would be
// at each transmission tested, from t = 1 down to min_transmission; true as soon as accept
// says so. Without a known veil (or a floor of 1) only t = 1, the colour as seen, is tested.
template <class Accept>
bool SeenThroughVeil(const double rgb[3], const VeilingLight &veil, double min_transmission,
                     Accept &&accept) {
  double j[3] = {rgb[0], rgb[1], rgb[2]};
  if (accept(j))
    return true;
  if (!veil.known || min_transmission >= 1.0)
    return false;
  const double floor =
      min_transmission < kMinTransmissionLimit ? kMinTransmissionLimit : min_transmission;
  for (double t = 1.0 - kTransmissionStep;; t -= kTransmissionStep) {
    const bool last = t <= floor + 1e-9;
    if (last)
      t = floor;
    for (int c = 0; c < 3; ++c) {
      const double residual = rgb[c] - (1.0 - t) * veil.rgb[c];
      // Lower transmissions only take more of the veil away: no point going further.
      if (residual < -kVeilNoise)
        return false;
      j[c] = residual <= 0.0 ? 0.0 : (residual / t > 255.0 ? 255.0 : residual / t);
    }
    if (accept(j))
      return true;
    if (last)
      return false;
  }
}

}  // namespace divertrack
