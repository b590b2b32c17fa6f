#include "timestamporder.h"

TimestampOrder::Verdict TimestampOrder::Check(GstClockTime pts) {
  if (!GST_CLOCK_TIME_IS_VALID(pts))
    return Verdict::kInOrder;
  if (GST_CLOCK_TIME_IS_VALID(last_) && pts < last_) {
    if (strays_ < kMaxStrays) {
      strays_++;
      return Verdict::kStray;
    }
    Restart(pts);
    return Verdict::kWentBack;
  }
  last_ = pts;
  strays_ = 0;
  return Verdict::kInOrder;
}

void TimestampOrder::Restart(GstClockTime pts) {
  last_ = pts;
  strays_ = 0;
}
