// The robot's own re-localisation (core/slam/robot_relocaliser.hpp, pose_consistency_monitor.hpp): a synthetic
// robot drives a circle among six mapped motes; carried to the opposite side of the circle (a kidnapping, its
// odometry unaware), it is declared lost and found again from the motes; left alone, it never is.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/common/rng.hpp"
#include "core/slam/pose_consistency_monitor.hpp"
#include "core/slam/range_only_slam.hpp"

namespace smartobj::core::slam {
namespace {

constexpr double kSigmaDb = 4.0;
constexpr double kSpeed = 0.4, kTurnRate = 0.4 / 3.0;  // a circle of radius 3 m about (5, 4)
constexpr double kDt = 0.1;

struct CircleRun {
  int times_lost = 0;
  int relocalisations = 0;
  double lost_after_s = -1.0;   // from the kidnapping
  double found_after_s = -1.0;
  double final_error_m = 0.0;
  double worst_error_after_found_m = 0.0;
  double lost_again_after_found_s = -1.0;
};

// `kidnap_at_s` < 0: no kidnapping. The robot's truth and its odometry share the increments; the kidnapping
// turns the truth by half a circle about the centre (position and heading), which the odometry never sees.
// `again_when_found`: carried off once more at the moment the first pose is found (the rearm test).
CircleRun drive_circle(double kidnap_at_s, double duration_s, std::uint64_t seed, const RelocalisationConfig& r = {},
                       bool again_when_found = false) {
  RangeOnlySlamConfig c;
  c.relocalisation = r;
  c.bounds = EnvironmentBounds(0, 0, 10, 8);
  common::Pose2D truth{5.0, 1.0, 0.0};
  c.initial_pose = truth;
  RangeOnlySlam slam(c, common::Rng::stream(seed, "slam"));
  const std::vector<Eigen::Vector2d> motes{{1, 1}, {9, 1}, {9, 7}, {1, 7}, {5, 4}, {3, 5}};
  for (std::size_t i = 0; i < motes.size(); ++i)
    slam.add_known_mote(static_cast<std::uint16_t>(i + 1), motes[i], Eigen::Matrix2d::Identity() * 0.01,
                        common::Time::zero());
  common::Rng noise(seed);
  CircleRun out;
  bool kidnapped = false;
  const int steps = static_cast<int>(duration_s / kDt);
  for (int k = 1; k <= steps; ++k) {
    const double t = k * kDt;
    const common::Time now = common::Time::from_seconds(t);
    if (kidnap_at_s >= 0 && !kidnapped && t >= kidnap_at_s) {
      kidnapped = true;
      truth = {10.0 - truth.x, 8.0 - truth.y, common::wrap_angle(truth.theta + std::numbers::pi)};
    }
    ports::OdometryIncrement u;
    u.time = now;
    u.delta_distance_m = kSpeed * kDt;
    u.delta_theta_rad = kTurnRate * kDt;
    const double mid = truth.theta + 0.5 * u.delta_theta_rad;
    truth = {truth.x + u.delta_distance_m * std::cos(mid), truth.y + u.delta_distance_m * std::sin(mid),
             common::wrap_angle(truth.theta + u.delta_theta_rad)};
    slam.predict(u);
    if (k % 10 == 0) {  // every mote once a second, and the compass
      for (std::size_t i = 0; i < motes.size(); ++i) {
        const double d = (motes[i] - Eigen::Vector2d(truth.x, truth.y)).norm();
        slam.observe({now, static_cast<std::uint16_t>(i + 1), c.path_loss.expected_dbm(d) + noise.normal(0.0, kSigmaDb)});
      }
      slam.observe_heading({now, common::wrap_angle(truth.theta + noise.normal(0.0, 0.02)), 0.02});
    }
    const double error = std::hypot(slam.pose().x - truth.x, slam.pose().y - truth.y);
    if (slam.times_lost() > out.times_lost && out.lost_after_s < 0 && kidnapped) out.lost_after_s = t - kidnap_at_s;
    if (slam.times_lost() > out.times_lost && out.found_after_s >= 0) out.lost_again_after_found_s = t - kidnap_at_s - out.found_after_s;
    if (slam.relocalisations() > out.relocalisations && out.found_after_s < 0 && kidnapped) {
      out.found_after_s = t - kidnap_at_s;
      if (again_when_found) truth = {10.0 - truth.x, 8.0 - truth.y, common::wrap_angle(truth.theta + std::numbers::pi)};
    }
    out.times_lost = slam.times_lost();
    out.relocalisations = slam.relocalisations();
    if (out.found_after_s >= 0 && !slam.robot_lost()) out.worst_error_after_found_m = std::max(out.worst_error_after_found_m, error);
    out.final_error_m = error;
  }
  return out;
}

TEST(RobotRelocaliser, AKidnappedRobotIsFoundAgainFromItsMappedMotes) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const CircleRun r = drive_circle(60.0, 260.0, seed);
    EXPECT_GE(r.times_lost, 1) << "seed " << seed;
    EXPECT_GE(r.lost_after_s, 0.0) << "seed " << seed;
    EXPECT_LE(r.lost_after_s, 60.0) << "seed " << seed;
    EXPECT_GE(r.found_after_s, 0.0) << "seed " << seed;
    EXPECT_LE(r.found_after_s, 120.0) << "seed " << seed;
    EXPECT_LT(r.final_error_m, 1.0) << "seed " << seed;
  }
}

TEST(RobotRelocaliser, AConsistentRunIsNeverDeclaredLost) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const CircleRun r = drive_circle(-1.0, 600.0, seed);
    EXPECT_EQ(r.times_lost, 0) << "seed " << seed;
    EXPECT_LT(r.final_error_m, 1.0) << "seed " << seed;
  }
}

// A pose found is not judged again for rearm_s: carried off once more the moment it is found, the robot is not
// declared lost again within rearm_s (here, not at all: meanwhile the EKF has pulled the map onto the wrong pose,
// which is why rearm_s is 0 by default); with 0 it is declared lost again within seconds.
TEST(RobotRelocaliser, AFoundPoseIsNotJudgedAgainForRearmS) {
  RelocalisationConfig r;
  r.rearm_s = 40.0;
  const CircleRun held = drive_circle(60.0, 400.0, 1, r, true);
  ASSERT_GE(held.found_after_s, 0.0);
  EXPECT_TRUE(held.lost_again_after_found_s < 0.0 || held.lost_again_after_found_s >= r.rearm_s)
      << held.lost_again_after_found_s;
  r.rearm_s = 0.0;
  const CircleRun at_once = drive_circle(60.0, 400.0, 1, r, true);
  EXPECT_GE(at_once.lost_again_after_found_s, 0.0);
  EXPECT_LT(at_once.lost_again_after_found_s, 40.0);
}

// Four motes at the corners of a square around a robot at its centre look the same turned by a quarter turn, and
// the compass reads the heading modulo a quarter turn: the search settles on one of four headings by chance
// (wrong in some of four seeds). Camera fixes of one mote's object (range and bearing) pick the right one in all.
TEST(RobotRelocaliser, ACameraFixResolvesTheQuarterTurnTheCompassCannot) {
  const std::vector<Eigen::Vector2d> motes{{1, 1}, {7, 1}, {7, 7}, {1, 7}};
  const common::Pose2D truth{4.0, 4.0, 0.3};
  const ranging::PathLossModel path_loss;
  const auto heading_error = [&](std::uint64_t seed, bool fixes) {
    RelocalisationConfig cfg;
    cfg.particles = 1000;
    RobotRelocaliser r(cfg, EnvironmentBounds(0, 0, 8, 8));
    common::Rng rng(seed), noise(seed + 100);
    r.start(rng);
    for (int k = 0; k < 15; ++k) {
      for (std::size_t i = 0; i < motes.size(); ++i) {
        const double z = path_loss.expected_dbm((motes[i] - Eigen::Vector2d(truth.x, truth.y)).norm()) + noise.normal(0, 1);
        r.observe(static_cast<int>(i), [&](const Eigen::Vector2d& at) {
          const double e = z - path_loss.expected_dbm((motes[i] - at).norm());
          return -0.5 * e * e;
        }, rng);
      }
      r.observe_heading(truth.theta + noise.normal(0, 0.02), 0.02, rng);
    }
    const Eigen::Vector2d d = motes[0] - Eigen::Vector2d(truth.x, truth.y);
    const double range = d.norm(), bearing = common::wrap_angle(std::atan2(d.y(), d.x()) - truth.theta);
    for (int k = 0; fixes && k < 5; ++k)
      r.observe_pose(0, [&](const common::Pose2D& p) {
        const Eigen::Vector2d e = motes[0] - Eigen::Vector2d(p.x, p.y);
        const double er = range - e.norm(), eb = common::wrap_angle(bearing - (std::atan2(e.y(), e.x()) - p.theta));
        return -0.5 * (er * er / 0.01 + eb * eb / 0.0025);
      }, rng);
    EXPECT_TRUE(r.found()) << "seed " << seed;
    return std::abs(common::wrap_angle(r.estimate().pose.theta - truth.theta));
  };
  int wrong_without = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    EXPECT_LT(heading_error(seed, true), 0.35) << "seed " << seed;  // the right quarter turn, within the found sigma
    wrong_without += heading_error(seed, false) > 1.0 ? 1 : 0;
  }
  EXPECT_GE(wrong_without, 1);
}

// The cloud must hold converged on found_updates measurements in a row: with more, it is found later, on the
// same draws.
TEST(RobotRelocaliser, FoundUpdatesDelaysTheVerdictOnTheSameDraws) {
  const auto packets_when_found = [](int found_updates) {
    RelocalisationConfig cfg;
    cfg.found_updates = found_updates;
    RobotRelocaliser r(cfg, EnvironmentBounds(0, 0, 10, 8));
    common::Rng rng(9), noise(10);
    r.start(rng);
    const std::vector<Eigen::Vector2d> motes{{1, 1}, {9, 1}, {9, 7}, {1, 7}, {5, 4}, {3, 5}};
    const Eigen::Vector2d truth(6.0, 2.5);
    ranging::PathLossModel path_loss;
    for (int k = 0; k < 2000 && !r.found(); ++k) {
      const std::size_t i = static_cast<std::size_t>(k) % motes.size();
      const double z = path_loss.expected_dbm((motes[i] - truth).norm()) + noise.normal(0, 2);
      r.observe(static_cast<int>(i), [&](const Eigen::Vector2d& at) {
        const double e = z - path_loss.expected_dbm((motes[i] - at).norm());
        return -0.5 * e * e / 4.0;
      }, rng);
      if (k % 6 == 5) r.observe_heading(0.2, 0.02, rng);
    }
    return r.found() ? r.packets() : -1;
  };
  const int once = packets_when_found(1);
  ASSERT_GT(once, 0);
  EXPECT_GE(packets_when_found(10), once + 7);  // 9 more measurements, at most 2 of them heading fixes
}

TEST(PoseConsistencyMonitor, OneMoteFarOffCannotDeclareTheRobotLostAlone) {
  const RelocalisationConfig cfg;
  PoseConsistencyMonitor m(cfg);
  common::Rng rng(5);
  for (int k = 0; k < 600; ++k) {
    const common::Time t = common::Time::from_seconds(k * 0.2);
    const auto mote = static_cast<std::uint16_t>(1 + k % 5);
    m.add(t, mote, rng.normal(mote == 1 ? 30.0 : 0.0, kSigmaDb), kSigmaDb * kSigmaDb, 1.0, kSigmaDb * kSigmaDb);
    ASSERT_FALSE(m.robot_lost(t)) << "packet " << k << ", statistic " << m.consistency(t).statistic;
  }
  // All five biased a little at once is another matter.
  for (int k = 0; k < 100; ++k) {
    const common::Time t = common::Time::from_seconds(200 + k * 0.2);
    m.add(t, static_cast<std::uint16_t>(1 + k % 5), rng.normal(8.0, kSigmaDb), kSigmaDb * kSigmaDb, 1.0, kSigmaDb * kSigmaDb);
  }
  EXPECT_TRUE(m.robot_lost(common::Time::from_seconds(220)));
}

TEST(PoseConsistencyMonitor, ChiSquareQuantilesAreNearTheTables) {
  // chi^2 upper quantiles from the tables: (dof, p, value).
  EXPECT_NEAR(chi_square_quantile(3, 1e-3), 16.27, 0.3);
  EXPECT_NEAR(chi_square_quantile(5, 1e-3), 20.52, 0.3);
  EXPECT_NEAR(chi_square_quantile(8, 1e-5), 37.33, 1.2);  // Wilson-Hilferty errs high in the far tail
  EXPECT_NEAR(normal_upper_quantile(0.025), 1.95996, 1e-4);
}

}  // namespace
}  // namespace smartobj::core::slam
