#include "memory_floor.h"

#include <cstddef>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace compare {

namespace {

// One row: PSADBW against zero sums 16 bytes per instruction, the fastest plain read x86-64
// has without extensions, so the floor is set by memory, not by the adding.
uint64_t SumRow(const uint8_t *p, int n) {
  uint64_t sum = 0;
  int i = 0;
#ifdef __SSE2__
  __m128i acc = _mm_setzero_si128();
  const __m128i zero = _mm_setzero_si128();
  for (; i + 16 <= n; i += 16)
    acc = _mm_add_epi64(
        acc, _mm_sad_epu8(_mm_loadu_si128(reinterpret_cast<const __m128i *>(p + i)), zero));
  sum =
      uint64_t(_mm_cvtsi128_si64(acc)) + uint64_t(_mm_cvtsi128_si64(_mm_unpackhi_epi64(acc, acc)));
#endif
  for (; i < n; ++i)
    sum += p[i];
  return sum;
}

uint64_t SumPlane(const uint8_t *data, std::ptrdiff_t stride, int row_bytes, int rows) {
  uint64_t sum = 0;
  for (int y = 0; y < rows; ++y)
    sum += SumRow(data + y * stride, row_bytes);
  return sum;
}

}  // namespace

uint64_t SumLuma(const divertrack::LumaSource &luma) {
  return SumPlane(luma.data, luma.stride, (luma.width - 1) * luma.pixel_step + 1, luma.height);
}

uint64_t SumYuv420(const divertrack::ColorSource &c) {
  const int cw = divertrack::BlockColumns(c.width), ch = divertrack::BlockRows(c.height);
  const int chroma_bytes = (cw - 1) * c.uv_step + 1;
  return SumPlane(c.y, c.y_stride, c.width, c.height) +
         SumPlane(c.u, c.u_stride, chroma_bytes, ch) + SumPlane(c.v, c.v_stride, chroma_bytes, ch);
}

}  // namespace compare
