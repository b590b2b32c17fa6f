// The cells' memory budget: the bytes are known before anything is allocated, and past the
// budget the nearest larger cells of the same aspect and overlap are used.
#include <gtest/gtest.h>
#include <malloc.h>

#if defined(__SANITIZE_ADDRESS__)
#define DIVERTRACK_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DIVERTRACK_ASAN 1
#endif
#endif
#ifdef DIVERTRACK_ASAN
// The sanitizer runtime's (GCC ships no header for it).
extern "C" size_t __sanitizer_get_current_allocated_bytes();
#endif

#include "gait/fourier_tracker.h"

using namespace divertrack;

namespace {

// The heap in use: glibc's count, or ASan's when its allocator replaces glibc's (mallinfo2
// then reports nothing).
size_t BytesInUse() {
#ifdef DIVERTRACK_ASAN
  return __sanitizer_get_current_allocated_bytes();
#else
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
#endif
}

}  // namespace

TEST(CellMemory, MatchesWhatTheTrackerAllocates) {
  // Small cells, so that the cells dominate what Configure allocates (the crossing stage's
  // buffers do not depend on them).
  CellLayout layout;
  layout.cell_width = 16;
  layout.cell_height = 12;
  const GaitParams params;
  const size_t before = BytesInUse();
  FourierTracker tracker;
  ASSERT_TRUE(tracker.Configure(640, 480, layout, params));
  const double allocated = double(BytesInUse() - before);
  const double expected = double(CellMemoryBytes(tracker.grid(), params));
  EXPECT_GT(expected, 8e6);
  EXPECT_NEAR(allocated / expected, 1.0, 0.1) << allocated << " allocated";
}

TEST(CellMemory, GrowsWithTheWindow) {
  const CellGrid grid(640, 480, 16, 16, 0.5);
  GaitParams shorter, longer;
  longer.window_seconds = 4.0;
  EXPECT_GT(CellMemoryBytes(grid, longer), 3 * CellMemoryBytes(grid, shorter));
}

TEST(BudgetedGrid, KeepsTheCellsThatFit) {
  const GaitParams params;
  const CellGrid asked(640, 480, 16, 12, 0.5);
  const CellGrid got = BudgetedGrid(640, 480, 16, 12, 0.5, params, CellMemoryBytes(asked, params));
  EXPECT_EQ(got, asked);
}

TEST(BudgetedGrid, UsesTheNearestLargerCellsThatFit) {
  const GaitParams params;
  const CellGrid asked(640, 480, 16, 12, 0.5);
  const size_t budget = CellMemoryBytes(asked, params) / 3;
  const CellGrid got = BudgetedGrid(640, 480, 16, 12, 0.5, params, budget);
  ASSERT_FALSE(got.empty());
  EXPECT_LE(CellMemoryBytes(got, params), budget);
  EXPECT_GT(got.cell_width(), 16);
  // Same aspect (to the pixel) and the same overlap.
  EXPECT_EQ(got.cell_height(), static_cast<int>(std::lround(got.cell_width() * 12.0 / 16.0)));
  EXPECT_EQ(got.step_x(), static_cast<int>(std::lround(got.cell_width() * 0.5)));
  // Nearest: one pixel less wide does not fit.
  const int w = got.cell_width() - 1;
  const CellGrid smaller(640, 480, w, static_cast<int>(std::lround(w * 12.0 / 16.0)), 0.5);
  EXPECT_GT(CellMemoryBytes(smaller, params), budget);
}

TEST(BudgetedGrid, TallCellsKeepTheirAspect) {
  const GaitParams params;
  const CellGrid asked(640, 480, 10, 20, 0.5);
  const CellGrid got =
      BudgetedGrid(640, 480, 10, 20, 0.5, params, CellMemoryBytes(asked, params) / 2);
  ASSERT_FALSE(got.empty());
  EXPECT_GT(got.cell_height(), 20);
  EXPECT_EQ(got.cell_width(), static_cast<int>(std::lround(got.cell_height() * 0.5)));
}

TEST(FourierTracker, TinyDenseCellsStayWithinTheBudget) {
  // The probe: 4x4 px cells overlapping by 0.9 at 640x480 asked for 867 MB.
  CellLayout layout;
  layout.cell_width = 4;
  layout.cell_height = 4;
  layout.overlap = 0.9;
  const GaitParams params;
  ASSERT_GT(CellMemoryBytes(CellGrid(640, 480, 4, 4, 0.9), params), kCellMemoryBudget);
  FourierTracker tracker;
  ASSERT_TRUE(tracker.Configure(640, 480, layout, params));
  EXPECT_GT(tracker.grid().cell_width(), 4);
  EXPECT_EQ(tracker.grid().cell_width(), tracker.grid().cell_height());
  EXPECT_LE(CellMemoryBytes(tracker.grid(), params), kCellMemoryBudget);
}
