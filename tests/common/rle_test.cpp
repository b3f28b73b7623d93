#include "common/rle.hpp"

#include <gtest/gtest.h>

namespace pe {
namespace {

TEST(Rle, RoundTripKeepsEveryCell) {
  OccupancyGrid g(30, 17, 0.1, Vec2(0, 0), Cell::kUnknown);
  for (int i = 0; i < 30; ++i) g.Set(i, i % 17, i % 3 == 0 ? Cell::kOccupied : Cell::kFree);
  const CellRuns runs = EncodeRuns(g);
  OccupancyGrid back(30, 17, 0.1, Vec2(0, 0));
  ASSERT_TRUE(DecodeRuns(runs, back));
  EXPECT_EQ(back.cells(), g.cells());
}

TEST(Rle, RejectsRunsThatDoNotCoverTheGrid) {
  OccupancyGrid g(4, 4, 0.1, Vec2(0, 0));
  EXPECT_FALSE(DecodeRuns({{15}, {1}}, g));
  EXPECT_FALSE(DecodeRuns({{17}, {1}}, g));
  EXPECT_FALSE(DecodeRuns({{16}, {7}}, g));
  EXPECT_FALSE(DecodeRuns({{16, 0}, {1, 1}}, g));
  EXPECT_TRUE(DecodeRuns({{16}, {2}}, g));
}

}  // namespace
}  // namespace pe
