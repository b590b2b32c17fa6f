// What one compare run measured, as the report prints and writes it.
#pragma once

#include <string>
#include <vector>

#include "interleaved.h"

namespace compare {

enum class Kind {
  kFloor,     // the memory-bandwidth floor
  kCore,      // our src/ classes, no GStreamer
  kElement,   // our elements in a pipeline, minus the same pipeline without them
  kOpenCv,    // OpenCV's trackers
  kGstOpenCv  // gst-plugins-bad's opencv elements, in a pipeline, minus it without them
};
const char *KindName(Kind kind);

struct Row {
  std::string set;  // frame set label: source and size
  std::string method;
  Kind kind = Kind::kCore;
  std::string reads;                       // what it reads: Y, YUV (I420), BGR, RGB, meta
  Stats stats;                             // ns per frame
  double with_ns = 0.0, without_ns = 0.0;  // pipeline rows: the two pipelines' medians
  std::string note;
};

// One line of a scaling table: a setting and the cost of each measured path at it.
struct ScalingRow {
  std::string setting;
  int cells = 0, window_frames = 0;
  std::vector<std::pair<std::string, double>> ns;  // method -> median ns per frame
};

struct ScalingTable {
  std::string title, axis;
  std::vector<ScalingRow> rows;
};

struct Latency {
  int frames = 0;
  // Nanoseconds: inside the chain (fouriergait's sink pad to diverfuse's src pad; wall clock
  // and the streaming thread's CPU time) and from the push into appsrc to the sink, with and
  // without the chain.
  double chain_median = 0, chain_p99 = 0, chain_max = 0;
  double chain_cpu_median = 0, chain_cpu_p99 = 0;
  double push_to_sink_median = 0, push_to_sink_p99 = 0;
  double baseline_median = 0, baseline_p99 = 0;
};

struct MemoryCheck {
  std::vector<std::pair<long, long>> rss_kib;  // frames processed -> resident set, KiB
};

struct MultiStream {
  int streams = 0;
  long frames_per_stream = 0;
  double total_fps = 0.0, per_stream_fps = 0.0;  // wall clock: what this machine gave
  double cpu_ns_per_frame = 0.0;                 // CPU time of all threads per frame
};

struct MachineInfo {
  std::string cpu;
  int cores = 0;
  std::string load_before, load_after;
  int opencv_threads = 1;
};

struct Report {
  MachineInfo machine;
  std::vector<Row> rows;
  std::vector<ScalingTable> scaling;
  Latency latency;
  MemoryCheck memory;
  std::vector<MultiStream> multi;
  bool opencv_trackers = false, motioncells = false;
  double seconds = 0.0;
};

}  // namespace compare
