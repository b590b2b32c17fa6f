// Sub-bin location of a spectral peak.
#pragma once

namespace divertrack {

// Position, in fractional bins, of the strongest bin of power[lo..hi], refined by a parabola
// through the log power of it and its neighbours (exact for a Gaussian main lobe). Neighbours
// outside [lo, hi] are used when they exist in [0, bins). Returns -1 when lo > hi.
double InterpolatedPeak(const double *power, int bins, int lo, int hi);

}  // namespace divertrack
