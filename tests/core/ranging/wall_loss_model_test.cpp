#include "core/ranging/wall_loss_model.hpp"

#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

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

// The crossing test written the other way, with the crossing point's parameters (t along the segment, s along
// the wall), for points not on a wall's line.
double reference_loss(const WallLossModel& m, const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
  double loss = 0.0;
  for (const auto& w : m.walls()) {
    const Eigen::Vector2d r = to - from, e = w.b - w.a, q = w.a - from;
    const double denom = cross(r, e);
    if (denom == 0.0) continue;
    const double t = cross(q, e) / denom, s = cross(q, r) / denom;
    if (t > 0.0 && t < 1.0 && s > 0.0 && s < 1.0) loss += w.loss_db;
  }
  return loss;
}

TEST(WallLossModel, ManyPointsAtOnceAreEachPointAlone) {
  const WallLossModel m = two_walls();
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(-1.0, 11.0);
  std::vector<double> xs, ys;
  for (int i = 0; i < 500; ++i) {
    xs.push_back(u(gen));
    ys.push_back(u(gen));
  }
  // On a wall, at its ends, on its line beyond it: the cases where only the exact test is right.
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{4, 3}, {4, 0}, {4, 8}, {4, 9.5}, {7, 5}, {10, 5}, {11, 5}}) {
    xs.push_back(x);
    ys.push_back(y);
  }
  for (const Eigen::Vector2d& from : {Eigen::Vector2d(1, 1), Eigen::Vector2d(6, 2), Eigen::Vector2d(8, 7), Eigen::Vector2d(4, 2)}) {
    std::vector<double> batch(xs.size(), -1.0);
    m.loss_db(from, xs.data(), ys.data(), xs.size(), batch.data());
    for (std::size_t i = 0; i < xs.size(); ++i) {
      const Eigen::Vector2d to(xs[i], ys[i]);
      ASSERT_EQ(batch[i], m.loss_db(from, to)) << "point " << i;
      if (i < 500) {
        ASSERT_EQ(batch[i], reference_loss(m, from, to)) << "point " << i;
      }
    }
  }
  // The edge cases' values: to a point on a wall, at its end, on its line beyond it, nothing is crossed...
  EXPECT_EQ(m.loss_db({1, 1}, {4, 3}), 0.0);
  EXPECT_EQ(m.loss_db({8, 7}, {7, 5}), 0.0);
  EXPECT_EQ(m.loss_db({8, 7}, {11, 5}), 0.0);
  EXPECT_EQ(m.loss_db({1, 1}, {4, 8}), 0.0);
  // ...and from a point on a wall's line (the drywall's, x = 4) nothing crosses that wall.
  EXPECT_EQ(m.loss_db({4, 2}, {8, 2}), 0.0);
  EXPECT_EQ(m.loss_db({4, 2}, {8, 7}), 12.0);
}

}  // namespace
}  // namespace smartobj::core::ranging
