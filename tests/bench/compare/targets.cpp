#include "targets.h"

#include <cstdio>

namespace compare {

namespace {

constexpr double kChainFps720 = 2000.0, kChainFps1080 = 500.0;
constexpr double kMaxFloorRatio = 10.0;
constexpr double kMosseRatio = 10.0, kKcfRatio = 100.0, kCsrtRatio = 100.0;
constexpr double kMaxCrossingNs720 = 0.2e6;  // the crossing stage's own cost at 720x480
constexpr double kMaxLatencyNs = 1e6;
constexpr long kMaxGrowthKiB = 1024;  // RSS growth allowed after the warm-up checkpoint

std::string Format(const char *fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

}  // namespace

const Row *FindRow(const Report &report, const std::string &set, const std::string &method) {
  for (const Row &r : report.rows)
    if (r.set == set && r.method == method)
      return &r;
  return nullptr;
}

std::vector<TargetCheck> CheckTargets(const Report &report) {
  std::vector<TargetCheck> out;
  std::vector<std::string> sets;
  for (const Row &r : report.rows)
    if (sets.empty() || sets.back() != r.set)
      sets.push_back(r.set);
  for (const std::string &set : sets) {
    const bool hd = set.find("1920x1080") != std::string::npos;
    for (const char *path : {"fused chain element", "fused chain core"}) {
      const Row *chain = FindRow(report, set, path);
      if (!chain)
        continue;
      const double ns = chain->stats.median_ns, fps = 1e9 / ns;
      const double want = hd ? kChainFps1080 : kChainFps720;
      out.push_back({"at least " + Format("%.0f", want) + " frames/s", set + ", " + path,
                     Format("%.0f frames/s", fps), fps >= want});
      if (const Row *floor = FindRow(report, set, "floor: luma+chroma read")) {
        const double ratio = ns / floor->stats.median_ns;
        out.push_back({"within 10x of the floor (luma+chroma read)", set + ", " + path,
                       Format("%.1fx", ratio), ratio <= kMaxFloorRatio});
      }
      const struct {
        const char *tracker;
        double ratio;
      } rivals[] = {
          {"OpenCV MOSSE", kMosseRatio}, {"OpenCV KCF", kKcfRatio}, {"OpenCV CSRT", kCsrtRatio}};
      for (const auto &rival : rivals) {
        const Row *t = FindRow(report, set, rival.tracker);
        if (!t)
          continue;
        const double ratio = t->stats.median_ns / ns;
        out.push_back({Format("at least %.0fx faster than ", rival.ratio) + rival.tracker,
                       set + ", " + path, Format("%.1fx", ratio), ratio >= rival.ratio});
      }
    }
  }
  for (const std::string &set : sets) {
    if (set.find("720x480") == std::string::npos)
      continue;
    const Row *with = FindRow(report, set, "fouriergait core");
    const Row *without = FindRow(report, set, "fouriergait core, crossing off");
    if (!with || !without)
      continue;
    const double ns = with->stats.median_ns - without->stats.median_ns;
    out.push_back({"crossing stage at most 0.2 ms per frame",
                   set + ", fouriergait core minus crossing off", Format("%.3f ms", ns / 1e6),
                   ns <= kMaxCrossingNs720});
  }
  if (report.latency.frames > 0) {
    const Latency &l = report.latency;
    const struct {
      const char *where;
      double ns;
    } latencies[] = {{"median, wall clock", l.chain_median},
                     {"99th percentile, wall clock", l.chain_p99},
                     {"median, CPU time", l.chain_cpu_median},
                     {"99th percentile, CPU time", l.chain_cpu_p99}};
    for (const auto &x : latencies)
      out.push_back({"latency added by the chain under 1 ms",
                     std::string("divertestsrc 720x480, ") + x.where, Format("%.3f ms", x.ns / 1e6),
                     x.ns < kMaxLatencyNs});
  }
  const auto &rss = report.memory.rss_kib;
  if (rss.size() >= 3) {
    const long growth = rss.back().second - rss[1].second;
    out.push_back({"memory constant with stream length",
                   "fused chain pipeline, RSS from frame " + std::to_string(rss[1].first) +
                       " to frame " + std::to_string(rss.back().first),
                   Format("%+.0f KiB", double(growth)), growth <= kMaxGrowthKiB});
  }
  return out;
}

}  // namespace compare
