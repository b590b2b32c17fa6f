// Interleaved timing: every pass runs every method once, in an order rotated from pass to
// pass, so a change of load on a shared machine spreads over all of them instead of
// favouring whichever ran in a quiet moment; each method's result is its median over passes.
//
// Two clocks: the process's CPU time (what the work costs on a core, whatever else the
// machine runs) and the wall clock (what it took here, preemption by other processes
// included). The CPU time is the figure of merit; both are reported.
#pragma once

#include <time.h>

#include <chrono>
#include <functional>
#include <string>
#include <vector>

namespace compare {

// Nanoseconds per frame on both clocks.
struct Cost {
  double cpu_ns = 0.0, wall_ns = 0.0;
  Cost operator-(const Cost &o) const { return {cpu_ns - o.cpu_ns, wall_ns - o.wall_ns}; }
};

// CPU time of every thread of this process, in ns.
inline double ProcessCpuNs() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e9 + double(ts.tv_nsec);
}
// CPU time of the calling thread, in ns.
inline double ThreadCpuNs() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e9 + double(ts.tv_nsec);
}

// Nanoseconds between two steady_clock points.
inline double Nanoseconds(std::chrono::steady_clock::time_point a,
                          std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::nano>(b - a).count();
}

// Both clocks from construction on.
class Stopwatch {
 public:
  Stopwatch() : wall_(std::chrono::steady_clock::now()), cpu_(ProcessCpuNs()) {}
  // Per frame, for `frames` frames done since construction.
  Cost PerFrame(long frames) const {
    return {(ProcessCpuNs() - cpu_) / double(frames),
            Nanoseconds(wall_, std::chrono::steady_clock::now()) / double(frames)};
  }

 private:
  std::chrono::steady_clock::time_point wall_;
  double cpu_;
};

struct Method {
  std::string name;
  // Processes `frames` frames and returns the cost per frame.
  std::function<Cost(long frames)> run;
  long frames = 0;  // per pass; 0: sized by a first, untimed pass (see RunInterleaved)
};

struct Stats {
  double median_ns = 0.0, min_ns = 0.0, max_ns = 0.0;  // CPU time
  double wall_median_ns = 0.0;
  int passes = 0;
  long frames_per_pass = 0;
};

struct PassPlan {
  int passes = 7;
  double target_seconds = 0.2;  // a sized pass lasts about this long (wall clock)
  long min_frames = 1, max_frames = 1 << 20;
  long round_to = 1;       // sized passes are a multiple of this (the stored frame count)
  long warmup_frames = 0;  // the untimed first pass; 0: max(min_frames, round_to)
};

// Warms every method up (one untimed pass, which also sizes the passes of methods with
// frames == 0), then runs plan.passes interleaved passes.
std::vector<Stats> RunInterleaved(std::vector<Method> &methods, const PassPlan &plan);

double Median(std::vector<double> v);

}  // namespace compare
