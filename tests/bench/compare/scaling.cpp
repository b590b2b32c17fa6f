#include "scaling.h"

#include <cstdio>
#include <cstdlib>

#include "core_runner.h"
#include "measure_set.h"

namespace compare {

namespace {

// One setting of a scaling axis: the frames and the chain's settings it runs with.
struct Variant {
  std::string setting;
  const FrameSet *set;
  ChainSettings settings;
};

// Every path at every variant, interleaved in the same passes.
ScalingTable Measure(const std::string &title, const std::string &axis,
                     const std::vector<Variant> &variants, const std::vector<CorePath> &paths,
                     PassPlan plan) {
  std::vector<std::unique_ptr<CoreRunner>> runners;
  std::vector<Method> methods;
  ScalingTable table{title, axis, {}};
  for (const Variant &v : variants) {
    ScalingRow row;
    row.setting = v.setting;
    for (CorePath p : paths) {
      runners.push_back(std::make_unique<CoreRunner>(p, *v.set, v.settings));
      CoreRunner *r = runners.back().get();
      row.cells = r->chain().gait_tracker().grid().size();
      row.window_frames = r->chain().gait_tracker().detector()->window_frames();
      methods.push_back({v.setting + " " + CorePathName(p), [r](long f) { return r->Run(f); }});
      row.ns.push_back({CorePathName(p), 0.0});
    }
    table.rows.push_back(row);
  }
  // Variants of different sizes: size the passes by time alone.
  plan.round_to = 1;
  const std::vector<Stats> stats = RunInterleaved(methods, plan);
  size_t k = 0;
  for (ScalingRow &row : table.rows)
    for (auto &cell : row.ns)
      cell.second = stats[k++].median_ns;
  return table;
}

// The default settings on `set`, one variant per value, changed by apply(value, settings).
template <typename Apply>
std::vector<Variant> Variants(const FrameSet &set, const std::vector<double> &values,
                              const char *label_format, Apply apply) {
  std::vector<Variant> variants;
  for (double value : values) {
    ChainSettings s = SettingsFor(set);
    apply(value, &s);
    char label[48];
    std::snprintf(label, sizeof label, label_format, value);
    variants.push_back({label, &set, s});
  }
  return variants;
}

}  // namespace

ScalingTable ScaleFrameSize(const std::vector<std::pair<int, int>> &sizes, int frames,
                            const PassPlan &plan) {
  std::vector<std::unique_ptr<FrameSet>> sets;
  std::vector<Variant> variants;
  for (const auto &s : sizes) {
    sets.push_back(LoadTestSource(s.first, s.second, frames, false));
    if (!sets.back()) {
      std::fprintf(stderr, "bench_compare: no divertestsrc frames at %dx%d\n", s.first, s.second);
      std::exit(2);
    }
    variants.push_back({std::to_string(s.first) + "x" + std::to_string(s.second), sets.back().get(),
                        SettingsFor(*sets.back())});
  }
  return Measure("Cost against frame size (divertestsrc, default cells: a quarter of the frame)",
                 "frame size", variants,
                 {CorePath::kLumaFloor, CorePath::kYuvFloor, CorePath::kGait, CorePath::kColor,
                  CorePath::kChain},
                 plan);
}

ScalingTable ScaleCells(const FrameSet &set, const std::vector<double> &fractions,
                        const PassPlan &plan) {
  return Measure("Cost against cell count (" + set.label() + ", 50% overlap)", "cell size",
                 Variants(set, fractions, "cell-fraction %.4g",
                          [](double f, ChainSettings *s) { s->layout.cell_fraction = f; }),
                 {CorePath::kGait, CorePath::kChain}, plan);
}

ScalingTable ScaleWindow(const FrameSet &set, const std::vector<double> &seconds,
                         const PassPlan &plan) {
  return Measure("Cost against window length (" + set.label() + ", decay = 1 s)", "window",
                 Variants(set, seconds, "window %.3g s",
                          [](double w, ChainSettings *s) { s->gait.window_seconds = w; }),
                 {CorePath::kGait, CorePath::kChain}, plan);
}

}  // namespace compare
