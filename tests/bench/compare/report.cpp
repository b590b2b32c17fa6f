#include "report.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "targets.h"

namespace compare {

const char *KindName(Kind kind) {
  switch (kind) {
    case Kind::kFloor:
      return "floor";
    case Kind::kCore:
      return "core";
    case Kind::kElement:
      return "element";
    case Kind::kOpenCv:
      return "opencv";
    case Kind::kGstOpenCv:
      return "gst-opencv";
  }
  return "?";
}

namespace {

const char *const kRivals[] = {"OpenCV MOSSE", "OpenCV KCF", "OpenCV CSRT"};

std::string Fmt(const char *fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// ns with a sensible number of digits.
std::string Ns(double ns) {
  return Fmt(std::fabs(ns) >= 100 ? "%.0f" : "%.1f", ns);
}

std::string Ratio(double r) {
  if (!(r > 0) || !std::isfinite(r))
    return "–";
  return Fmt(r >= 100 ? "%.0fx" : (r >= 10 ? "%.1fx" : "%.2fx"), r);
}

std::vector<std::string> SetsOf(const Report &report) {
  std::vector<std::string> sets;
  for (const Row &r : report.rows)
    if (std::find(sets.begin(), sets.end(), r.set) == sets.end())
      sets.push_back(r.set);
  return sets;
}

std::vector<std::string> MethodsOf(const Report &report) {
  std::vector<std::string> methods;
  for (const Row &r : report.rows)
    if (std::find(methods.begin(), methods.end(), r.method) == methods.end())
      methods.push_back(r.method);
  return methods;
}

void MainTable(const Report &report, std::ostringstream &md) {
  md << "| frames | method | reads | CPU ns/frame | frames/s (CPU) | passes: min – max | wall "
        "ns/frame | × Y floor | × YUV floor |";
  for (const char *r : kRivals)
    md << " " << (r + 7) << " / this |";
  md << " note |\n|---|---|---|--:|--:|--:|--:|--:|--:|";
  for (size_t i = 0; i < std::size(kRivals); ++i)
    md << "--:|";
  md << "---|\n";
  for (const Row &r : report.rows) {
    const double ns = r.stats.median_ns;
    const Row *yfloor = FindRow(report, r.set, "floor: luma read");
    const Row *yuvfloor = FindRow(report, r.set, "floor: luma+chroma read");
    md << "| " << r.set << " | " << r.method << " | " << r.reads << " | " << Ns(ns) << " | "
       << (ns > 0 ? Fmt("%.0f", 1e9 / ns) : "–") << " | " << Ns(r.stats.min_ns) << " – "
       << Ns(r.stats.max_ns) << " | " << Ns(r.stats.wall_median_ns) << " | "
       << Ratio(yfloor ? ns / yfloor->stats.median_ns : 0) << " | "
       << Ratio(yuvfloor ? ns / yuvfloor->stats.median_ns : 0) << " |";
    for (const char *rival : kRivals) {
      const Row *t = FindRow(report, r.set, rival);
      md << " " << Ratio(t && ns > 0 ? t->stats.median_ns / ns : 0) << " |";
    }
    std::string note = r.note;
    if (r.with_ns > 0)
      note = "pipeline " + Ns(r.with_ns) + " − without " + Ns(r.without_ns) +
             (note.empty() ? "" : "; " + note);
    md << " " << note << " |\n";
  }
}

void ScalingTables(const Report &report, std::ostringstream &md) {
  for (const ScalingTable &t : report.scaling) {
    md << "\n### " << t.title << "\n\nCPU ns per frame, median of interleaved passes.\n\n| "
       << t.axis << " | cells | window frames |";
    for (const auto &c : t.rows.front().ns)
      md << " " << c.first << " ns |";
    md << "\n|---|--:|--:|";
    for (size_t i = 0; i < t.rows.front().ns.size(); ++i)
      md << "--:|";
    md << "\n";
    for (const ScalingRow &r : t.rows) {
      md << "| " << r.setting << " | " << r.cells << " | " << r.window_frames << " |";
      for (const auto &c : r.ns)
        md << " " << Ns(c.second) << " |";
      md << "\n";
    }
  }
}

}  // namespace

std::string MeasuredMarkdown(const Report &report, const std::string &png) {
  std::ostringstream md;
  const MachineInfo &m = report.machine;
  md << "Measured on " << m.cpu << ", " << m.cores << " cores; load average " << m.load_before
     << " before the run and " << m.load_after
     << " after it (/proc/loadavg; the machine is shared). Our code ran on one thread, "
        "OpenCV limited to "
     << m.opencv_threads
     << " (cv::setNumThreads). Costs are CPU time per frame (all threads of "
        "the process, so preemption by other processes does not count), median of "
        "interleaved passes; frames/s is 1 s of one core's CPU time divided by it. The wall "
        "clock is given too. Whole run: "
     << Fmt("%.0f", report.seconds) << " s.\n\n";
  if (!report.opencv_trackers)
    md << "OpenCV's contrib tracking module was missing at build time: no MOSSE/KCF/CSRT rows.\n\n";
  if (!report.motioncells)
    md << "gst-plugins-bad's `motioncells` (gstreamer1.0-opencv) was not installed: no row.\n\n";
  md << "![ns per frame, log scale](" << png << ")\n\n";
  MainTable(report, md);

  md << "\n### Targets\n\n| target | where | measured | met |\n|---|---|--:|---|\n";
  for (const TargetCheck &t : CheckTargets(report))
    md << "| " << t.target << " | " << t.where << " | " << t.measured << " | "
       << (t.met ? "yes" : "**no**") << " |\n";

  ScalingTables(report, md);

  if (!report.multi.empty()) {
    md << "\n### Several streams in one process (fused chain pipelines, divertestsrc 720x480)\n\n"
          "Each pipeline is fed by its own thread; all run at once. Frames/s by the wall clock "
          "(what this machine gave while loaded), CPU ns per frame over all threads.\n\n"
          "| pipelines | frames per pipeline per pass | total frames/s (wall) | per pipeline "
          "frames/s | total vs 1 pipeline | CPU ns/frame |\n|--:|--:|--:|--:|--:|--:|\n";
    const double one = report.multi.front().total_fps;
    for (const MultiStream &s : report.multi)
      md << "| " << s.streams << " | " << s.frames_per_stream << " | " << Fmt("%.0f", s.total_fps)
         << " | " << Fmt("%.0f", s.per_stream_fps) << " | " << Ratio(s.total_fps / one) << " | "
         << Ns(s.cpu_ns_per_frame) << " |\n";
  }
  const Latency &l = report.latency;
  if (l.frames > 0) {
    md << "\n### Latency per frame (divertestsrc 720x480, " << l.frames
       << " frames pushed one at a time)\n\n| path | median ms | 99th percentile ms | max ms "
          "|\n|---|--:|--:|--:|\n"
       << "| inside the chain (fouriergait sink pad → diverfuse src pad), wall clock | "
       << Fmt("%.3f", l.chain_median / 1e6) << " | " << Fmt("%.3f", l.chain_p99 / 1e6) << " | "
       << Fmt("%.3f", l.chain_max / 1e6) << " |\n"
       << "| inside the chain, streaming thread's CPU time | "
       << Fmt("%.3f", l.chain_cpu_median / 1e6) << " | " << Fmt("%.3f", l.chain_cpu_p99 / 1e6)
       << " | |\n"
       << "| push into appsrc → fakesink, with the chain | "
       << Fmt("%.3f", l.push_to_sink_median / 1e6) << " | " << Fmt("%.3f", l.push_to_sink_p99 / 1e6)
       << " | |\n"
       << "| push into appsrc → fakesink, without it | " << Fmt("%.3f", l.baseline_median / 1e6)
       << " | " << Fmt("%.3f", l.baseline_p99 / 1e6) << " | |\n";
  }
  if (!report.memory.rss_kib.empty()) {
    md << "\n### Memory against stream length (one fused chain pipeline, divertestsrc 720x480)"
          "\n\n| frames processed | resident set KiB |\n|--:|--:|\n";
    for (const auto &p : report.memory.rss_kib)
      md << "| " << p.first << " | " << p.second << " |\n";
  }
  return md.str();
}

namespace {

// Just enough JSON: objects and arrays with commas placed as members are added.
class Json {
 public:
  std::string str() const { return out_.str(); }
  Json &Begin(char bracket, const char *key = nullptr) {
    Key(key);
    out_ << bracket;
    first_.push_back(true);
    return *this;
  }
  Json &End(char bracket) {
    out_ << bracket;
    first_.pop_back();
    return *this;
  }
  Json &Num(const char *key, double v) {
    Key(key);
    if (std::isfinite(v))
      out_ << Fmt("%.6g", v);
    else
      out_ << "null";
    return *this;
  }
  Json &Bool(const char *key, bool v) {
    Key(key);
    out_ << (v ? "true" : "false");
    return *this;
  }
  Json &Str(const char *key, const std::string &s) {
    Key(key);
    out_ << '"';
    for (char c : s) {
      if (c == '"' || c == '\\')
        out_ << '\\' << c;
      else if (c == '\n')
        out_ << "\\n";
      else
        out_ << c;
    }
    out_ << '"';
    return *this;
  }

 private:
  void Key(const char *key) {
    if (!first_.empty()) {
      if (!first_.back())
        out_ << ",";
      first_.back() = false;
    }
    if (key)
      Str(nullptr, key), out_ << ":";
  }
  std::ostringstream out_;
  std::vector<bool> first_;
};

}  // namespace

bool WriteJson(const Report &report, const std::string &path) {
  Json j;
  j.Begin('{');
  const MachineInfo &m = report.machine;
  j.Begin('{', "machine")
      .Str("cpu", m.cpu)
      .Num("cores", m.cores)
      .Str("load_before", m.load_before)
      .Str("load_after", m.load_after)
      .Num("opencv_threads", m.opencv_threads)
      .End('}');
  j.Num("seconds", report.seconds);
  j.Begin('[', "rows");
  for (const Row &r : report.rows) {
    j.Begin('{')
        .Str("frames", r.set)
        .Str("method", r.method)
        .Str("kind", KindName(r.kind))
        .Str("reads", r.reads)
        .Num("cpu_ns_per_frame", r.stats.median_ns)
        .Num("frames_per_second", 1e9 / r.stats.median_ns)
        .Num("cpu_min_ns", r.stats.min_ns)
        .Num("cpu_max_ns", r.stats.max_ns)
        .Num("wall_ns_per_frame", r.stats.wall_median_ns)
        .Num("passes", r.stats.passes)
        .Num("frames_per_pass", double(r.stats.frames_per_pass));
    if (r.with_ns > 0)
      j.Num("pipeline_cpu_ns", r.with_ns).Num("baseline_pipeline_cpu_ns", r.without_ns);
    if (!r.note.empty())
      j.Str("note", r.note);
    j.End('}');
  }
  j.End(']');
  j.Begin('[', "targets");
  for (const TargetCheck &t : CheckTargets(report))
    j.Begin('{')
        .Str("target", t.target)
        .Str("where", t.where)
        .Str("measured", t.measured)
        .Bool("met", t.met)
        .End('}');
  j.End(']');
  j.Begin('[', "scaling");
  for (const ScalingTable &t : report.scaling) {
    j.Begin('{').Str("title", t.title).Str("axis", t.axis).Begin('[', "rows");
    for (const ScalingRow &r : t.rows) {
      j.Begin('{')
          .Str("setting", r.setting)
          .Num("cells", r.cells)
          .Num("window_frames", r.window_frames)
          .Begin('{', "cpu_ns_per_frame");
      for (const auto &c : r.ns)
        j.Num(c.first.c_str(), c.second);
      j.End('}').End('}');
    }
    j.End(']').End('}');
  }
  j.End(']');
  j.Begin('[', "multi_stream");
  for (const MultiStream &s : report.multi)
    j.Begin('{')
        .Num("pipelines", s.streams)
        .Num("frames_per_pipeline", double(s.frames_per_stream))
        .Num("total_fps", s.total_fps)
        .Num("per_pipeline_fps", s.per_stream_fps)
        .Num("cpu_ns_per_frame", s.cpu_ns_per_frame)
        .End('}');
  j.End(']');
  const Latency &l = report.latency;
  j.Begin('{', "latency_ns")
      .Num("frames", l.frames)
      .Num("chain_median", l.chain_median)
      .Num("chain_p99", l.chain_p99)
      .Num("chain_max", l.chain_max)
      .Num("chain_cpu_median", l.chain_cpu_median)
      .Num("chain_cpu_p99", l.chain_cpu_p99)
      .Num("push_to_sink_median", l.push_to_sink_median)
      .Num("push_to_sink_p99", l.push_to_sink_p99)
      .Num("baseline_push_to_sink_median", l.baseline_median)
      .Num("baseline_push_to_sink_p99", l.baseline_p99)
      .End('}');
  j.Begin('[', "rss_kib");
  for (const auto &p : report.memory.rss_kib)
    j.Begin('{').Num("frames", double(p.first)).Num("kib", double(p.second)).End('}');
  j.End(']');
  j.End('}');
  std::ofstream f(path);
  f << j.str() << "\n";
  return bool(f);
}

bool DrawPlot(const Report &report, const std::string &path) {
  const std::vector<std::string> sets = SetsOf(report), methods = MethodsOf(report);
  const int bar = 9, gap = 12, left = 230, right = 40, top = 70;
  const int group = int(sets.size()) * bar + gap;
  const int plot_w = 900, height = top + int(methods.size()) * group + 116;
  cv::Mat img(height, left + plot_w + right, CV_8UC3, cv::Scalar(255, 255, 255));
  const double lo = 1.0, hi = 9.0;  // log10 ns: 10 ns .. 1 s
  auto xpix = [&](double ns) {
    const double l = std::clamp(std::log10(std::max(ns, 1.0)), lo, hi);
    return left + int((l - lo) / (hi - lo) * plot_w);
  };
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  const cv::Scalar black(0, 0, 0), grid(220, 220, 220);
  const cv::Scalar colors[] = {{180, 110, 30}, {40, 130, 240}, {60, 170, 60},
                               {40, 40, 200},  {150, 80, 150}, {120, 120, 120}};
  const char *const labels[] = {"10 ns", "100 ns", "1 us",   "10 us", "100 us",
                                "1 ms",  "10 ms",  "100 ms", "1 s"};
  const int plot_bottom = top + int(methods.size()) * group;
  for (int e = int(lo); e <= int(hi); ++e) {
    const int x = xpix(std::pow(10.0, e));
    cv::line(img, {x, top - 5}, {x, plot_bottom}, grid, 1);
    cv::putText(img, labels[e - 1], {x - 18, plot_bottom + 18}, font, 0.42, black, 1, cv::LINE_AA);
  }
  for (size_t mi = 0; mi < methods.size(); ++mi) {
    const int y0 = top + int(mi) * group;
    cv::putText(img, methods[mi], {8, y0 + int(sets.size()) * bar / 2 + 4}, font, 0.45, black, 1,
                cv::LINE_AA);
    for (size_t si = 0; si < sets.size(); ++si) {
      const Row *r = FindRow(report, sets[si], methods[mi]);
      if (!r || !(r->stats.median_ns > 0))
        continue;
      const int y = y0 + int(si) * bar;
      cv::rectangle(img, {left, y}, {xpix(r->stats.median_ns), y + bar - 2},
                    colors[si % std::size(colors)], cv::FILLED);
    }
  }
  cv::line(img, {left, top - 5}, {left, plot_bottom}, black, 1);
  // The frame-rate targets for the fused chain, as CPU time per frame.
  const struct {
    double ns;
    const char *label;
  } targets[] = {{1e9 / 2000, "2000 fps (720x480 target)"}, {1e9 / 500, "500 fps (1080p)"}};
  int label_y = plot_bottom + 36;
  for (const auto &t : targets) {
    const int x = xpix(t.ns);
    for (int y = top - 5; y < plot_bottom; y += 10)
      cv::line(img, {x, y}, {x, std::min(y + 5, plot_bottom)}, cv::Scalar(0, 0, 160), 1);
    cv::putText(img, t.label, {x + 4, label_y}, font, 0.4, cv::Scalar(0, 0, 160), 1, cv::LINE_AA);
    label_y += 16;  // the lines are close: one label per row
  }
  cv::putText(img, "CPU ns per frame, median of interleaved passes (log scale; one thread)",
              {left, 28}, font, 0.6, black, 1, cv::LINE_AA);
  int lx = left;
  for (size_t si = 0; si < sets.size(); ++si) {
    cv::rectangle(img, {lx, 42}, {lx + 16, 54}, colors[si % std::size(colors)], cv::FILLED);
    cv::putText(img, sets[si], {lx + 22, 53}, font, 0.45, black, 1, cv::LINE_AA);
    lx += 230;
  }
  cv::putText(img, report.machine.cpu + ", load " + report.machine.load_before, {left, height - 20},
              font, 0.42, black, 1, cv::LINE_AA);
  return cv::imwrite(path, img);
}

}  // namespace compare
