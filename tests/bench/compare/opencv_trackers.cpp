#include "opencv_trackers.h"

#include <algorithm>

namespace compare {

const char *OpenCvTrackerName(OpenCvTracker which) {
  switch (which) {
    case OpenCvTracker::kMosse:
      return "OpenCV MOSSE";
    case OpenCvTracker::kKcf:
      return "OpenCV KCF";
    case OpenCvTracker::kCsrt:
      return "OpenCV CSRT";
  }
  return "?";
}

OpenCvTrackerRun::OpenCvTrackerRun(OpenCvTracker which, const FrameSeries &bgr, const cv::Rect &box)
    : which_(which), bgr_(bgr), start_box_(box) {
  Start();
}

void OpenCvTrackerRun::Start() {
  switch (which_) {
    case OpenCvTracker::kMosse:
      legacy_tracker_ = cv::legacy::TrackerMOSSE::create();
      legacy_tracker_->init(bgr_.Mat(0), cv::Rect2d(start_box_));
      break;
    case OpenCvTracker::kKcf:
      tracker_ = cv::TrackerKCF::create();
      tracker_->init(bgr_.Mat(0), start_box_);
      break;
    case OpenCvTracker::kCsrt:
      tracker_ = cv::TrackerCSRT::create();
      tracker_->init(bgr_.Mat(0), start_box_);
      break;
  }
  next_ = 1;
}

bool OpenCvTrackerRun::Update(const cv::Mat &frame) {
  if (legacy_tracker_) {
    cv::Rect2d box;
    return legacy_tracker_->update(frame, box);
  }
  cv::Rect box;
  return tracker_->update(frame, box);
}

Cost OpenCvTrackerRun::Run(long updates) {
  Cost total;
  for (long done = 0; done < updates;) {
    if (next_ >= bgr_.size())
      Start();
    const long k = std::min<long>(updates - done, bgr_.size() - next_);
    const Stopwatch watch;
    for (long i = 0; i < k; ++i)
      found_ += Update(bgr_.Mat(next_++)) ? 1 : 0;
    const Cost segment = watch.PerFrame(1);
    total.cpu_ns += segment.cpu_ns;
    total.wall_ns += segment.wall_ns;
    done += k;
  }
  updates_ += updates;
  return {total.cpu_ns / double(updates), total.wall_ns / double(updates)};
}

}  // namespace compare
