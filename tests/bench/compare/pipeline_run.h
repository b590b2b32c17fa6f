// One pipeline over stored frames: appsrc ! ELEMENTS ! fakesink (or appsrc ! fakesink when
// ELEMENTS is empty). Frames are pushed as shallow copies (the pixels are shared, as a
// decoder's pool would hand them on) with timestamps i / fps; a probe on the sink counts what
// arrives and checks that each buffer carries the meta sections the elements must add, so a
// dropped or unanalysed frame can never be counted as processed.
#pragma once

#include <gst/gst.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <vector>

#include "frame_set.h"
#include "interleaved.h"

namespace compare {

class PipelineRun {
 public:
  // expected_sections: the GstDiverMeta sections every frame after the warm-up must carry.
  PipelineRun(const FrameSeries &frames, double fps, const std::string &elements,
              unsigned expected_sections);
  ~PipelineRun();
  PipelineRun(const PipelineRun &) = delete;
  PipelineRun &operator=(const PipelineRun &) = delete;

  // Pushes `count` more frames (blocking while appsrc's queue is full).
  void Push(long count);
  // Waits until every frame pushed so far has reached the sink.
  void Drain();
  // Pushes `count` frames and drains: the cost per frame from the first push to the last
  // frame at the sink (CPU time: every thread of the process, pusher and streaming thread).
  Cost Timed(long count);
  // EOS, then checks that everything arrived, in the expected state; exits on any failure.
  void Finish();

  GstElement *pipeline() const { return pipeline_; }
  long pushed() const { return pushed_; }
  // Frames from this one on must carry the expected sections (the warm-up fills the windows).
  void ExpectFrom(long frame) { expect_from_ = frame; }
  // From now on, each frame's arrival time at the sink is written to (*at)[frame number]
  // before the frame counts as arrived (Drain returns after it is written).
  void RecordArrivals(std::vector<std::chrono::steady_clock::time_point> *at) { arrivals_ = at; }
  // Frames from `frame` on are kept, metas and all, in *kept (its info set by the caller).
  void KeepFrom(long frame, FrameSeries *kept) {
    keep_from_ = frame;
    kept_ = kept;
  }

 private:
  static GstPadProbeReturn OnSinkBuffer(GstPad *pad, GstPadProbeInfo *info, gpointer self);
  static GstBusSyncReply OnBusMessage(GstBus *bus, GstMessage *message, gpointer self);

  const FrameSeries &frames_;
  double fps_;
  std::string launch_;
  unsigned expected_sections_;
  GstElement *pipeline_ = nullptr;
  GstElement *src_ = nullptr;
  long pushed_ = 0;
  std::atomic<long> expect_from_{0};
  std::atomic<long> arrived_{0}, incomplete_{0};
  std::atomic<long> wake_at_{-1};
  std::vector<std::chrono::steady_clock::time_point> *arrivals_ = nullptr;
  long keep_from_ = 0;
  FrameSeries *kept_ = nullptr;
  std::mutex mutex_;
  std::condition_variable arrived_cv_;
};

// Whether gst-inspect would find the element (an optional plugin may be missing).
bool ElementAvailable(const char *factory);

}  // namespace compare
