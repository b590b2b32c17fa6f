#include "frame_loop.h"

#include "frameaccess.h"

namespace compare {

CoreViews ViewsOf(const FrameSet &set) {
  CoreViews v;
  for (int i = 0; i < set.size(); ++i) {
    v.luma.push_back(LumaSourceFromFrame(set.i420.frame(i)));
    v.color.push_back(ColorSourceFromFrame(set.i420.frame(i)));
  }
  return v;
}

}  // namespace compare
