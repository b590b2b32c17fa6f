#include "scene/command_link.h"

#include <algorithm>

namespace divertrack {

void CommandLink::Deliver(const VehicleCommand &command, int64_t frame) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    newest_ = command;
    newest_frame_ = frame;
    starved_ = false;
    if (frame >= 0) {
      by_frame_[size_t(frame % kKept)] = Slot{frame, command};
      latest_frame_ = std::max(latest_frame_, frame);
    }
  }
  changed_.notify_all();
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

const CommandLink::Slot *CommandLink::AtOrBefore(int64_t frame) const {
  for (int64_t f = frame; f >= std::max<int64_t>(first_frame_, frame - kKept + 1); --f) {
    const Slot &slot = by_frame_[size_t(f % kKept)];
    if (slot.frame == f)
      return &slot;
  }
  return nullptr;
}

CommandLink::Wait CommandLink::Await(int64_t frame, int latency, bool lockstep,
                                     std::chrono::milliseconds timeout, VehicleCommand *out,
                                     int64_t *computed_on) {
  int64_t unused;
  int64_t &on = computed_on ? *computed_on : unused;
  std::unique_lock<std::mutex> lock(mutex_);
  on = newest_frame_;
  if (!lockstep) {
    *out = newest_;
    return flushing_ ? Wait::kFlushing : Wait::kReady;
  }
  const int64_t wanted = frame - std::max(1, latency);
  if (wanted < first_frame_) {
    *out = VehicleCommand();  // the loop has seen no frame of this run yet
    on = -1;
    return Wait::kReady;
  }
  // The loop has passed `wanted` once a command of that frame or a later one has come.
  auto passed = [&] { return flushing_ || starved_ || latest_frame_ >= wanted; };
  using Clock = std::chrono::steady_clock;
  Clock::time_point deadline = Clock::now() + timeout;
  bool was_playing = playing_;
  while (!passed()) {
    if (!playing_) {
      changed_.wait(lock);
    } else if (changed_.wait_until(lock, deadline) == std::cv_status::timeout && !passed() &&
               playing_ && was_playing) {
      starved_ = true;
    }
    if (playing_ && !was_playing)
      deadline = Clock::now() + timeout;  // the countdown starts when the pipeline plays
    was_playing = playing_;
  }
  on = newest_frame_;
  if (flushing_) {
    *out = newest_;
    return Wait::kFlushing;
  }
  if (latest_frame_ < wanted) {  // starved: the newest the loop sent, without waiting
    *out = newest_;
    return Wait::kTimedOut;
  }
  const Slot *slot = AtOrBefore(wanted);
  *out = slot ? slot->command : VehicleCommand();
  on = slot ? slot->frame : -1;
  return Wait::kReady;
}

void CommandLink::SetFlushing(bool flushing) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    flushing_ = flushing;
  }
  changed_.notify_all();
}

void CommandLink::SetPlaying(bool playing) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    playing_ = playing;
  }
  changed_.notify_all();
}

void CommandLink::Reset(int64_t first_frame) {
  std::lock_guard<std::mutex> lock(mutex_);
  by_frame_.fill(Slot());
  rendered_.fill(RenderedFrame());
  newest_ = VehicleCommand();
  newest_frame_ = -1;
  first_frame_ = first_frame;
  latest_frame_ = -1;
  starved_ = false;
}

bool CommandLink::starved() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return starved_;
}

}  // namespace divertrack
