#include "interleaved.h"

#include <algorithm>
#include <cmath>

namespace compare {

double Median(std::vector<double> v) {
  if (v.empty())
    return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<Stats> RunInterleaved(std::vector<Method> &methods, const PassPlan &plan) {
  const long warm =
      plan.warmup_frames > 0 ? plan.warmup_frames : std::max(plan.min_frames, plan.round_to);
  for (Method &m : methods) {
    // Sized by the wall time the warm-up took, not by what it returned: a difference of two
    // pipelines can be near zero.
    const long frames = m.frames > 0 ? m.frames : warm;
    const Stopwatch watch;
    m.run(frames);
    const double ns = watch.PerFrame(frames).wall_ns;
    if (m.frames == 0) {
      const double want = plan.target_seconds * 1e9 / std::max(ns, 1.0);
      const long sized = long(std::ceil(want / plan.round_to)) * plan.round_to;
      m.frames = std::clamp(sized, plan.min_frames, plan.max_frames);
    }
  }
  std::vector<std::vector<double>> cpu(methods.size()), wall(methods.size());
  for (int p = 0; p < plan.passes; ++p) {
    for (size_t k = 0; k < methods.size(); ++k) {
      const size_t i = (k + size_t(p)) % methods.size();
      const Cost c = methods[i].run(methods[i].frames);
      cpu[i].push_back(c.cpu_ns);
      wall[i].push_back(c.wall_ns);
    }
  }
  std::vector<Stats> out;
  for (size_t i = 0; i < methods.size(); ++i) {
    Stats s;
    s.median_ns = Median(cpu[i]);
    s.min_ns = *std::min_element(cpu[i].begin(), cpu[i].end());
    s.max_ns = *std::max_element(cpu[i].begin(), cpu[i].end());
    s.wall_median_ns = Median(wall[i]);
    s.passes = plan.passes;
    s.frames_per_pass = methods[i].frames;
    out.push_back(s);
  }
  return out;
}

}  // namespace compare
