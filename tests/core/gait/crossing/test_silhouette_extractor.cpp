// The silhouette extractor's threshold, at a block size whose mean is not exact in float
// (640 wide: 3x3-pixel blocks): a block stands out when its contrast with its row's water
// exceeds 3 grey levels, exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "gait/crossing/silhouette_extractor.h"

using divertrack::LumaSource;
using divertrack::SilhouetteExtractor;

namespace {

constexpr int kWidth = 640, kHeight = 480;

// Flat water at 100 with a 24x24-pixel patch (8x8 blocks at 3 pixels) whose blocks sum to
// `patch_sum` (nine pixels: 100 each, then the rest added to the first ones).
std::vector<uint8_t> Frame(int patch_sum) {
  std::vector<uint8_t> f(size_t(kWidth) * kHeight, 100);
  for (int by = 0; by < 8; ++by)
    for (int bx = 0; bx < 8; ++bx) {
      int extra = patch_sum - 900;
      for (int i = 0; i < 9; ++i) {
        const int add = std::min(extra, 155);
        f[size_t(300 + 3 * by + i / 3) * kWidth + 300 + 3 * bx + i % 3] = uint8_t(100 + add);
        extra -= add;
      }
    }
  return f;
}

size_t Silhouettes(const std::vector<uint8_t> &frame) {
  SilhouetteExtractor extractor(kWidth, kHeight);
  EXPECT_EQ(extractor.block(), 3);
  LumaSource src;
  src.data = frame.data();
  src.width = kWidth;
  src.height = kHeight;
  src.stride = kWidth;
  return extractor.Extract(src).size();
}

}  // namespace

TEST(SilhouetteExtractor, ThreeGreyLevelsAreWaterAndAnyMoreStandsOut) {
  EXPECT_EQ(Silhouettes(Frame(900 + 27)), 0u);  // 3 grey levels: the floor itself
  EXPECT_EQ(Silhouettes(Frame(900 + 28)), 1u);  // just above it
  EXPECT_EQ(Silhouettes(Frame(900 + 90)), 1u);  // 10 levels
}
