#include "core/slam/range_only_slam.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace smartobj::core::slam {
namespace {

using common::Time;

// Square route in a 12 m room; motes 1 and 2 exist, only mote 1 ever answers.
void drive(RangeOnlySlam& slam, int steps, common::Rng& noise, const Eigen::Vector2d& mote, std::uint16_t id) {
  const ranging::PathLossModel model;
  common::Pose2D truth = slam.config().initial_pose;
  for (int k = 1; k <= steps; ++k) {
    const double dth = (k % 40 == 0) ? std::numbers::pi / 2 : 0.0;
    const double d = dth == 0.0 ? 0.2 : 0.0;
    truth = apply_odometry(truth, d, dth);
    slam.predict({Time::ms(100 * k), d, dth});
    const double dist = (mote - Eigen::Vector2d(truth.x, truth.y)).norm();
    slam.observe({Time::ms(100 * k), id, model.expected_dbm(dist) + noise.normal(0, 3.0)});
  }
}

TEST(RangeOnlySlam, MoteNeverHeardNeverEntersTheState) {
  RangeOnlySlamConfig cfg;
  cfg.bounds = {0, 0, 12, 12};
  cfg.initial_pose = {2, 2, 0};
  RangeOnlySlam slam(cfg, common::Rng::stream(1, "slam"));
  common::Rng noise(2);
  drive(slam, 400, noise, {6, 7}, 1);
  const auto motes = slam.motes();
  ASSERT_EQ(motes.size(), 1u);
  EXPECT_EQ(motes[0].id, 1);
  EXPECT_FALSE(slam.mote(2).has_value());
  EXPECT_FALSE(slam.ekf().has_mote(2));
  EXPECT_TRUE(motes[0].initialized);
  EXPECT_EQ(slam.ekf().dimension(), 5u);
  EXPECT_LT((motes[0].mean - Eigen::Vector2d(6, 7)).norm(), 1.0);
  EXPECT_TRUE(slam.particle_clouds().empty());  // the cloud is gone once the mote joined
}

TEST(RangeOnlySlam, CloudIsVisibleWhileInitialising) {
  RangeOnlySlamConfig cfg;
  cfg.bounds = {0, 0, 12, 12};
  cfg.initial_pose = {2, 2, 0};
  RangeOnlySlam slam(cfg, common::Rng::stream(1, "slam"));
  common::Rng noise(2);
  drive(slam, 3, noise, {6, 7}, 4);
  const auto clouds = slam.particle_clouds();
  ASSERT_EQ(clouds.size(), 1u);
  EXPECT_EQ(clouds[0].id, 4);
  EXPECT_EQ(clouds[0].particles.size(), static_cast<std::size_t>(cfg.particle_filter.num_particles));
  EXPECT_FALSE(slam.mote(4)->initialized);
}

TEST(RangeOnlySlam, TrilaterationBaselineInitialises) {
  RangeOnlySlamConfig cfg;
  cfg.bounds = {0, 0, 12, 12};
  cfg.initial_pose = {2, 2, 0};
  cfg.init = InitMethod::kTrilateration;
  RangeOnlySlam slam(cfg, common::Rng::stream(1, "slam"));
  common::Rng noise(3);
  drive(slam, 400, noise, {6, 7}, 1);
  const auto m = slam.mote(1);
  ASSERT_TRUE(m.has_value());
  EXPECT_TRUE(m->initialized);
  EXPECT_TRUE(slam.particle_clouds().empty());
}

}  // namespace
}  // namespace smartobj::core::slam
