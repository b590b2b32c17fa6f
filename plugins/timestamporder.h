// Tells stray timestamps from a stream that went back in time: a few buffers in a row stamped
// before the last one are a muxer's or camera's glitch, to be left out of (or held at the last
// time in) temporal analysis, which restarting on each would cost a whole window; more than
// that and the stream really went back, and the analysis restarts.
#pragma once

#include <gst/gst.h>

class TimestampOrder {
 public:
  enum class Verdict { kInOrder, kStray, kWentBack };

  // Most consecutive buffers before the last in-order one taken for strays.
  static constexpr guint kMaxStrays = 2;

  // Judges `pts` against the last in-order timestamp; buffers without one are in order.
  Verdict Check(GstClockTime pts);
  // Forgets the history (flush, discont): `pts`, if valid, is the new last in-order time.
  void Restart(GstClockTime pts = GST_CLOCK_TIME_NONE);
  // The last in-order timestamp, or GST_CLOCK_TIME_NONE.
  GstClockTime last() const { return last_; }

 private:
  GstClockTime last_ = GST_CLOCK_TIME_NONE;
  guint strays_ = 0;
};
