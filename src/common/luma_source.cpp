#include "common/luma_source.h"

namespace divertrack {

void ExtractLumaRow(const LumaSource &src, int y, uint8_t *out) {
  const uint8_t *p = src.row(y);
  const int step = src.pixel_step;
  if (src.layout == LumaLayout::kPlanar) {
    for (int x = 0; x < src.width; ++x)
      out[x] = p[x * step];
    return;
  }
  const uint8_t *r = p + src.r_offset, *g = p + src.g_offset, *b = p + src.b_offset;
  for (int x = 0; x < src.width; ++x) {
    const int i = x * step;
    // 0.299 R + 0.587 G + 0.114 B in 8.8 fixed point, rounded.
    out[x] = static_cast<uint8_t>((77 * r[i] + 150 * g[i] + 29 * b[i] + 128) >> 8);
  }
}

}  // namespace divertrack
