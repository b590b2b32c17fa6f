// OpenCV 4.6's own single-object trackers from opencv_contrib's tracking module (Debian's
// libopencv-contrib-dev): MOSSE (cv::legacy), KCF and CSRT, started on a box in the first
// frame and updated on every following one. Built only when the module is there.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/tracking.hpp>
#include <opencv2/tracking/tracking_legacy.hpp>

#include "frame_set.h"
#include "interleaved.h"

namespace compare {

enum class OpenCvTracker { kMosse, kKcf, kCsrt };
constexpr OpenCvTracker kOpenCvTrackers[] = {OpenCvTracker::kMosse, OpenCvTracker::kKcf,
                                             OpenCvTracker::kCsrt};

const char *OpenCvTrackerName(OpenCvTracker which);

// One tracking run through the stored frames, continued from pass to pass, so that the
// passes together update on every frame once; when the frames run out the tracker starts
// again on frame 0 (the initialisation is never timed).
class OpenCvTrackerRun {
 public:
  OpenCvTrackerRun(OpenCvTracker which, const FrameSeries &bgr, const cv::Rect &box);

  // Updates on the next `updates` frames; the cost per update.
  Cost Run(long updates);
  long updates() const { return updates_; }
  long found() const { return found_; }  // updates that reported the target found

 private:
  void Start();
  bool Update(const cv::Mat &frame);

  OpenCvTracker which_;
  const FrameSeries &bgr_;
  cv::Rect start_box_;
  cv::Ptr<cv::Tracker> tracker_;                 // KCF, CSRT
  cv::Ptr<cv::legacy::Tracker> legacy_tracker_;  // MOSSE
  int next_ = 0;
  long updates_ = 0, found_ = 0;
};

}  // namespace compare
