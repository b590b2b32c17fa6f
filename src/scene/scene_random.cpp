#include "scene/scene_random.h"

#include <algorithm>

namespace divertrack {

namespace {
constexpr double kSchedulePeriod = 3600.0;  // s laid out; later times wrap

double RaisedCosine(double x) {  // 0 at x<=0, 1 at x>=1
  if (x <= 0.0)
    return 0.0;
  if (x >= 1.0)
    return 1.0;
  return 0.5 - 0.5 * std::cos(M_PI * x);
}
}  // namespace

OnOffSchedule::OnOffSchedule(SceneRng &rng, double on_min, double on_max, double off_min,
                             double off_max, double first_on_max) {
  double t = rng.Uniform(std::min(on_min, first_on_max) * 0.5, first_on_max);
  while (t < kSchedulePeriod) {
    const double off = rng.Uniform(off_min, off_max);
    offs_.push_back({t, t + off, rng.Chance(0.5) ? 1 : -1});
    t += off + rng.Uniform(on_min, on_max);
  }
  period_ = t;
}

double OnOffSchedule::Level(double t, double ramp_down, double ramp_up) const {
  if (offs_.empty())
    return 1.0;
  t = std::fmod(t, period_);
  if (t < 0)
    t += period_;
  // Only the last interval begun and the next one can be near t.
  auto it = std::upper_bound(offs_.begin(), offs_.end(), t,
                             [](double v, const Off &o) { return v < o.start; });
  double level = 1.0;
  // The ramp down ends at `start`; the ramp up starts at `end`.
  for (auto j = (it == offs_.begin() ? it : it - 1); j != offs_.end() && j <= it; ++j) {
    const double down = RaisedCosine((j->start - t) / std::max(ramp_down, 1e-6));
    const double up = RaisedCosine((t - j->end) / std::max(ramp_up, 1e-6));
    level = std::min(level, std::max(down, up));
  }
  return level;
}

int OnOffSchedule::Side(double t) const {
  if (offs_.empty())
    return 1;
  t = std::fmod(t, period_);
  if (t < 0)
    t += period_;
  auto it = std::upper_bound(offs_.begin(), offs_.end(), t,
                             [](double v, const Off &o) { return v < o.start; });
  // The nearer of the last interval begun and the next one.
  if (it == offs_.begin())
    return it->side;
  const Off &last = *(it - 1);
  if (it == offs_.end() || t <= last.end)
    return last.side;
  return (t - last.end) < (it->start - t) ? last.side : it->side;
}

}  // namespace divertrack
