// ocTreeOfGrid: a 2-D occupancy grid becomes voxel columns that sliceOcTree
// reads back as the same grid (the Python bindings' World.from_grid rests on it).
#include "maps/grid_octree.h"

#include <gtest/gtest.h>

#include "maps/map_error.h"

namespace s2t::maps {
namespace {

// A 40 x 30 grid of 5 cm cells at (-1, 0.5): free, with an occupied block and an unknown strip.
OccupancyGrid exampleGrid() {
  OccupancyGrid grid({-1.0, 0.5}, 0.05, 40, 30);
  for (int iy = 0; iy < grid.height(); ++iy)
    for (int ix = 0; ix < grid.width(); ++ix)
      grid.set(ix, iy,
               ix >= 10 && ix < 16 && iy >= 5 && iy < 12 ? Cell::kOccupied
               : ix >= 35                                ? Cell::kUnknown
                                                         : Cell::kFree);
  return grid;
}

TEST(GridOcTree, SlicingTheTreeGivesTheGridBack) {
  const OccupancyGrid grid = exampleGrid();
  const auto tree = ocTreeOfGrid(grid, 0.4);
  ASSERT_DOUBLE_EQ(tree->getResolution(), 0.05);
  const OccupancyGrid back = sliceOcTree(*tree, 0.05, 0.4, grid.bounds());
  ASSERT_EQ(back.width(), grid.width());
  ASSERT_EQ(back.height(), grid.height());
  EXPECT_NEAR(back.origin().x(), grid.origin().x(), 1e-9);
  EXPECT_NEAR(back.origin().y(), grid.origin().y(), 1e-9);
  for (int iy = 0; iy < grid.height(); ++iy)
    for (int ix = 0; ix < grid.width(); ++ix)
      ASSERT_EQ(back.at(ix, iy), grid.at(ix, iy)) << "cell " << ix << ", " << iy;
}

TEST(GridOcTree, ColumnsReachTheHeightAndNoHigher) {
  const auto tree = ocTreeOfGrid(exampleGrid(), 0.4);
  const OccupancyGrid grid = exampleGrid();
  const Eigen::Vector2d c = grid.center(12, 8);  // inside the occupied block
  const auto* low = tree->search(c.x(), c.y(), 0.02);
  const auto* high = tree->search(c.x(), c.y(), 0.38);
  ASSERT_TRUE(low && high);
  EXPECT_TRUE(tree->isNodeOccupied(low));
  EXPECT_TRUE(tree->isNodeOccupied(high));
  EXPECT_EQ(tree->search(c.x(), c.y(), 0.45), nullptr);
}

TEST(GridOcTree, AGridWithNothingKnownOrNoHeightIsAMapError) {
  const OccupancyGrid unknown({0.0, 0.0}, 0.1, 5, 5);
  EXPECT_THROW(ocTreeOfGrid(unknown, 0.4), MapError);
  EXPECT_THROW(ocTreeOfGrid(exampleGrid(), 0.0), MapError);
  EXPECT_THROW(ocTreeOfGrid(exampleGrid(), std::nan("")), MapError);
}

}  // namespace
}  // namespace s2t::maps
