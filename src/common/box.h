// An axis-aligned box in pixels.
#pragma once

#include <algorithm>

namespace divertrack {

struct Box {
  int x = 0, y = 0, width = 0, height = 0;

  double cx() const { return x + 0.5 * width; }
  double cy() const { return y + 0.5 * height; }
  bool empty() const { return width <= 0 || height <= 0; }
  bool Contains(double px, double py) const {
    return px >= x && px < x + width && py >= y && py < y + height;
  }
  // This box grown by `fraction` of its size on every side.
  Box Grown(double fraction) const {
    const int dx = static_cast<int>(width * fraction), dy = static_cast<int>(height * fraction);
    return {x - dx, y - dy, width + 2 * dx, height + 2 * dy};
  }
  Box Union(const Box &o) const {
    if (empty())
      return o;
    if (o.empty())
      return *this;
    const int x0 = std::min(x, o.x), y0 = std::min(y, o.y);
    const int x1 = std::max(x + width, o.x + o.width), y1 = std::max(y + height, o.y + o.height);
    return {x0, y0, x1 - x0, y1 - y0};
  }
};

}  // namespace divertrack
