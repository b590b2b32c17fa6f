#include "common/rect_morphology.h"

#include <algorithm>
#include <cstring>

#include "common/pixel_loops.h"

namespace divertrack {

namespace {

// out = the element-wise minimum (erode) or maximum of out and in.
DIVERTRACK_PIXEL_LOOP void Combine(bool erode, const uint8_t *__restrict in,
                                   uint8_t *__restrict out, int columns) {
  if (erode)
    for (int x = 0; x < columns; ++x)
      out[x] = std::min(out[x], in[x]);
  else
    for (int x = 0; x < columns; ++x)
      out[x] = std::max(out[x], in[x]);
}

// out[x] = the minimum (erode) or maximum of in[x - anchor .. x - anchor + size), with
// `outside` past either end. line: columns + size scratch bytes.
void FilterRow(bool erode, int size, const uint8_t *in, uint8_t *out, int columns, uint8_t *line) {
  const int anchor = size / 2;
  const uint8_t outside = erode ? 255 : 0;
  // The row with its border, so every window reads inside.
  std::memset(line, outside, size_t(size));
  std::memcpy(line + anchor, in, size_t(columns));
  std::memset(line + anchor + columns, outside, size_t(size - anchor));
  std::memcpy(out, line, size_t(columns));
  for (int i = 1; i < size; ++i)
    Combine(erode, line + i, out, columns);
}

}  // namespace

void RectMorphologyFilter::Pass(bool erode, int size, const uint8_t *in, uint8_t *out, int rows,
                                int columns) {
  // Rows first, into line_'s tail; then each output row combines the window's rows.
  const size_t plane = size_t(rows) * columns;
  if (line_.size() < plane + columns + size)
    line_.resize(plane + columns + size);
  uint8_t *horizontal = line_.data() + columns + size;
  for (int y = 0; y < rows; ++y)
    FilterRow(erode, size, in + size_t(y) * columns, horizontal + size_t(y) * columns, columns,
              line_.data());
  const int anchor = size / 2;
  for (int y = 0; y < rows; ++y) {
    uint8_t *o = out + size_t(y) * columns;
    const int first = y - anchor, last = y - anchor + size - 1;
    // A row past the edge is all `outside`, which changes nothing.
    const int top = std::max(first, 0), bottom = std::min(last, rows - 1);
    std::memcpy(o, horizontal + size_t(top) * columns, size_t(columns));
    for (int r = top + 1; r <= bottom; ++r)
      Combine(erode, horizontal + size_t(r) * columns, o, columns);
  }
}

void RectMorphologyFilter::Apply(RectMorphology op, int size, const uint8_t *src,
                                 std::ptrdiff_t src_stride, uint8_t *dst, std::ptrdiff_t dst_stride,
                                 int rows, int columns) {
  if (rows <= 0 || columns <= 0)
    return;
  const size_t plane = size_t(rows) * columns;
  if (a_.size() < plane) {
    a_.resize(plane);
    b_.resize(plane);
  }
  for (int y = 0; y < rows; ++y)
    std::memcpy(a_.data() + size_t(y) * columns, src + y * src_stride, size_t(columns));
  if (size > 1) {
    const bool open = op == RectMorphology::kOpen;
    Pass(open, size, a_.data(), b_.data(), rows, columns);   // open: erode; close: dilate
    Pass(!open, size, b_.data(), a_.data(), rows, columns);  // then the other
  }
  for (int y = 0; y < rows; ++y)
    std::memcpy(dst + y * dst_stride, a_.data() + size_t(y) * columns, size_t(columns));
}

}  // namespace divertrack
