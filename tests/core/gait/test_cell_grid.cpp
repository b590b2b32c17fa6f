#include <gtest/gtest.h>

#include "gait/cell_grid.h"
#include "gait/fourier_tracker.h"

using divertrack::CellExtent;
using divertrack::CellGrid;

TEST(CellGrid, PaperLayoutIsSevenBySevenOn720x480) {
  CellGrid g(720, 480, 180, 120, 0.5);
  EXPECT_EQ(g.columns(), 7);
  EXPECT_EQ(g.rows(), 7);
  EXPECT_EQ(g.step_x(), 90);
  EXPECT_EQ(g.step_y(), 60);
  EXPECT_EQ(g.origin_x(), 0);
  EXPECT_EQ(g.origin_y(), 0);
  const auto last = g.cell(6, 6);
  EXPECT_EQ(last.x + last.width, 720);
  EXPECT_EQ(last.y + last.height, 480);
}

TEST(CellGrid, LeftoverPixelsAreSplitEvenly) {
  CellGrid g(730, 480, 180, 120, 0.5);
  EXPECT_EQ(g.columns(), 7);
  EXPECT_EQ(g.origin_x(), 5);
}

TEST(CellGrid, CellLargerThanFrameGivesEmptyGrid) {
  EXPECT_TRUE(CellGrid(100, 100, 120, 50, 0.5).empty());
  EXPECT_TRUE(CellGrid(100, 100, 0, 50, 0.5).empty());
}

TEST(CellGrid, NoOverlapTilesTheFrame) {
  CellGrid g(100, 60, 20, 20, 0.0);
  EXPECT_EQ(g.columns(), 5);
  EXPECT_EQ(g.rows(), 3);
  EXPECT_EQ(g.cell(1, 0).x, 20);
}

TEST(CellExtent, FractionPixelsAndMinimum) {
  EXPECT_EQ(CellExtent(720, 0, 0.25), 180);
  EXPECT_EQ(CellExtent(720, 64, 0.25), 64);
  EXPECT_EQ(CellExtent(12, 0, 0.25), 0);   // 3 px: below the minimum cell size
  EXPECT_EQ(CellExtent(50, 80, 0.25), 0);  // does not fit
}
