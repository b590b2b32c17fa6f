#include "scene/command_link.h"

namespace divertrack {

void CommandLink::Deliver(const VehicleCommand &command, int64_t frame) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    newest_ = command;
    starved_ = false;
    if (frame >= 0)
      by_frame_[size_t(frame % kKept)] = Slot{frame, command};
  }
  arrived_.notify_all();
}

void CommandLink::Rendered(int64_t frame, uint64_t pts) {
  if (frame < 0)
    return;
  std::lock_guard<std::mutex> lock(mutex_);
  rendered_[size_t(frame % kKept)] = RenderedFrame{frame, pts};
}

void CommandLink::DeliverForPts(const VehicleCommand &command, bool has_pts, uint64_t pts) {
  int64_t frame = -1;
  if (has_pts) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const RenderedFrame &r : rendered_)
      if (r.frame >= 0 && r.pts == pts && r.frame > frame)
        frame = r.frame;
  }
  Deliver(command, frame);
}

CommandLink::Wait CommandLink::Await(int64_t frame, int latency, bool lockstep,
                                     std::chrono::milliseconds timeout, VehicleCommand *out) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!lockstep) {
    *out = newest_;
    return flushing_ ? Wait::kFlushing : Wait::kReady;
  }
  const int64_t wanted = frame - (latency < 1 ? 1 : latency);
  if (wanted < 0) {
    *out = VehicleCommand();  // no frame has been seen by the loop yet
    return Wait::kReady;
  }
  auto have = [&] { return flushing_ || starved_ || Find(wanted) != nullptr; };
  if (!have() && !arrived_.wait_for(lock, timeout, have))
    starved_ = true;
  if (flushing_) {
    *out = newest_;
    return Wait::kFlushing;
  }
  if (const Slot *slot = Find(wanted)) {
    *out = slot->command;
    return Wait::kReady;
  }
  *out = newest_;
  return starved_ ? Wait::kTimedOut : Wait::kReady;
}

void CommandLink::SetFlushing(bool flushing) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    flushing_ = flushing;
  }
  arrived_.notify_all();
}

void CommandLink::Reset() {
  std::lock_guard<std::mutex> lock(mutex_);
  by_frame_.fill(Slot());
  rendered_.fill(RenderedFrame());
  newest_ = VehicleCommand();
  starved_ = false;
}

const CommandLink::Slot *CommandLink::Find(int64_t frame) const {
  const Slot &slot = by_frame_[size_t(frame % kKept)];
  return slot.frame == frame ? &slot : nullptr;
}

bool CommandLink::starved() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return starved_;
}

}  // namespace divertrack
