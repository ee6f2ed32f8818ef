#include "core/ranging/wall_loss_model.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

namespace smartobj::core::ranging {
namespace {

WallLossModel two_walls() {
  // A drywall at x = 4 (y 0..8) and a concrete wall at y = 5 (x 4..10).
  return WallLossModel({{{4, 0}, {4, 8}, 4.0}, {{4, 5}, {10, 5}, 12.0}});
}

TEST(WallLossModel, EmptyModelIsFreeSpace) {
  const WallLossModel m;
  EXPECT_TRUE(m.empty());
  EXPECT_EQ(m.loss_db({0, 0}, {10, 10}), 0.0);
}

TEST(WallLossModel, SumsTheWallsCrossed) {
  const WallLossModel m = two_walls();
  EXPECT_EQ(m.loss_db({1, 1}, {2, 7}), 0.0);     // same room
  EXPECT_EQ(m.loss_db({1, 1}, {6, 2}), 4.0);     // through the drywall
  EXPECT_EQ(m.loss_db({1, 1}, {8, 7}), 16.0);    // drywall then concrete
  EXPECT_EQ(m.loss_db({6, 2}, {8, 7}), 12.0);    // concrete only
}

TEST(WallLossModel, IsSymmetric) {
  const WallLossModel m = two_walls();
  EXPECT_EQ(m.loss_db({1, 1}, {8, 7}), m.loss_db({8, 7}, {1, 1}));
}

TEST(WallLossModel, TouchingOrRunningAlongIsNotCrossing) {
  const WallLossModel m = two_walls();
  EXPECT_EQ(m.loss_db({1, 1}, {4, 1}), 0.0);   // ends on the wall: a mote against the wall is in this room
  EXPECT_EQ(m.loss_db({4, 1}, {4, 3}), 0.0);   // along the wall
  EXPECT_EQ(m.loss_db({2, 9}, {6, 9}), 0.0);   // passes beyond the wall's end
}

TEST(WallLossModel, RejectsDegenerateWallsNamingThem) {
  try {
    WallLossModel({{{0, 0}, {1, 0}, 3.0}, {{2, 2}, {2, 2}, 3.0}});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wall 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(WallLossModel({{{0, 0}, {1, 0}, -1.0}}), std::invalid_argument);
}

}  // namespace
}  // namespace smartobj::core::ranging
