// How the control loop's commands reach a simulated vehicle, frame by frame (issue 17): the
// commands come from another thread (divercontrolsink's, through the pipeline's upstream
// events), each computed on one of the frames the source rendered.
//
// In lockstep (a file-based run, not live), the command that moves the vehicle before frame M
// is rendered is the one computed on frame M - latency, and the source waits until the loop
// has got that far: the loop then does the same for the same seed however the threads are
// scheduled. A frame the loop never saw (dropped by videorate, QoS or a leaky queue) has no
// command; the newest command computed on an earlier frame stands in for it, once a later
// frame's command shows the loop has passed it. The wait only counts down while the pipeline
// plays (a pause or a slow preroll is not a missing command); a command never arriving (no
// control sink, or one with upstream-events off) ends the wait after the timeout, and from
// then on the link stops waiting (starved) until a command comes. Without lockstep (live),
// the newest command is taken at once.
#pragma once

#include <array>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>

#include "scene/vehicle_model.h"

namespace divertrack {

class CommandLink {
 public:
  // A command computed on `frame` (the index of the frame it was computed on), or on no frame
  // (-1: a failsafe's, one from another process).
  void Deliver(const VehicleCommand &command, int64_t frame);
  // The source rendered `frame` with timestamp `pts`: a command that carries the pts is then
  // that frame's (DeliverForPts).
  void Rendered(int64_t frame, uint64_t pts);
  // A command computed on the frame rendered with `pts` (one not among the last kKept
  // rendered, or without a pts, counts as on no frame).
  void DeliverForPts(const VehicleCommand &command, bool has_pts, uint64_t pts);

  enum class Wait { kReady, kTimedOut, kFlushing };
  // The command to apply before rendering `frame`. In lockstep, the one computed on frame -
  // latency (latency >= 1), or on the last frame before it that has one, waiting for the loop
  // to pass that frame; frames before the run's first frame + latency have none (neutral).
  // Otherwise the newest. *out is always set; *computed_on, when given, to the frame *out was
  // computed on (-1: none known, as for a neutral start or a command from another process).
  Wait Await(int64_t frame, int latency, bool lockstep, std::chrono::milliseconds timeout,
             VehicleCommand *out, int64_t *computed_on = nullptr);

  // Wakes a waiting Await and makes it return kFlushing until SetFlushing(false) (GstBaseSrc's
  // unlock and unlock_stop).
  void SetFlushing(bool flushing);
  // Whether the pipeline plays: only then does a wait count down to its timeout (true at
  // first, for users outside a pipeline).
  void SetPlaying(bool playing);
  // Forgets every command: a new run of the loop whose first frame is `first_frame` (a new
  // stream, a seek).
  void Reset(int64_t first_frame = 0);
  bool starved() const;

 private:
  // Commands kept by frame, in a ring indexed by frame: enough for any latency a vehicle has.
  static constexpr int kKept = 256;
  struct Slot {
    int64_t frame = -1;
    VehicleCommand command;
  };
  struct RenderedFrame {
    int64_t frame = -1;
    uint64_t pts = 0;
  };
  // The command of the latest frame at or before `frame` still in the ring, or nullptr.
  const Slot *AtOrBefore(int64_t frame) const;

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::array<Slot, kKept> by_frame_;
  std::array<RenderedFrame, kKept> rendered_;
  VehicleCommand newest_;
  int64_t newest_frame_ = -1;  // the frame newest_ was computed on, or -1
  int64_t first_frame_ = 0;
  int64_t latest_frame_ = -1;  // the latest frame a command was computed on
  bool flushing_ = false;
  bool playing_ = true;
  bool starved_ = false;
};

}  // namespace divertrack
