#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/slam/odometry_bias.hpp"
#include "sim/world/odometry_port.hpp"
#include "sim/world/world.hpp"
#include "tests/sim/world/test_scenarios.hpp"

namespace smartobj::sim::world {
namespace {
using core::common::Time;
using testing::DeadReckoning;
using testing::open_floor;

struct RunResult {
  Pose2D truth;
  Pose2D odometry;
  std::vector<WheelTicks> ticks;
};

// A square-ish loop: straight, in-place quarter turn, straight; odometry taken at 50 Hz.
RunResult run_route(const scenario::Scenario& s, std::uint64_t seed) {
  World w(s, core::common::Rng::stream(seed, "encoders"));
  DeadReckoning dr;
  dr.pose = s.robot.start;
  RunResult r;
  const struct {
    double left, right, seconds;
  } legs[] = {{0.5, 0.5, 6.0}, {-0.2, 0.2, 1.3}, {0.5, 0.5, 6.0}, {0.0, 0.0, 1.0}};
  int step = 0;
  for (const auto& leg : legs) {
    w.set_wheel_speeds(leg.left, leg.right);
    for (int i = 0; i < static_cast<int>(std::lround(leg.seconds / 0.01)); ++i) {
      w.step(0.01);
      if (++step % 2 == 0) {
        dr.add(w.take_odometry(w.now()));
        r.ticks.push_back(w.encoder_ticks());
      }
    }
  }
  r.truth = w.pose();
  r.odometry = dr.pose;
  return r;
}

double position_error(const RunResult& r) { return std::hypot(r.truth.x - r.odometry.x, r.truth.y - r.odometry.y); }

TEST(WheelEncoders, TravelErrorVarianceGrowsLinearlyWithDistance) {
  // sigma is the std dev after 1 m of rolling; after 4 m it must be 2 sigma, whatever the step size.
  scenario::Robot robot;
  robot.odometry_error.wheel_sigma_per_sqrt_m = 0.01;
  const int trials = 2000;
  double sq_1m = 0.0, sq_4m = 0.0;
  for (int t = 0; t < trials; ++t) {
    WheelEncoders enc(robot, core::common::Rng::stream(static_cast<std::uint64_t>(t), "encoders"));
    for (int i = 0; i < 100; ++i) enc.add_travel(0.01, -0.01);
    const double e1 = enc.measured_left_m() - 1.0;
    for (int i = 0; i < 150; ++i) enc.add_travel(0.02, -0.02);
    const double e4 = enc.measured_right_m() + 4.0;
    sq_1m += e1 * e1;
    sq_4m += e4 * e4;
  }
  // 2000 samples: the std dev estimate is within about +-5 % (3 sigma of its sampling error: 4.7 %).
  EXPECT_NEAR(std::sqrt(sq_1m / trials), 0.01, 0.0005);
  EXPECT_NEAR(std::sqrt(sq_4m / trials), 0.02, 0.001);
}

TEST(WheelEncoders, TicksQuantiseTheTrueRevolutions) {
  scenario::Robot robot;  // 500 ticks per revolution of a 0.0825 m wheel
  robot.odometry_error.left_radius_scale = 1.01;
  WheelEncoders enc(robot, core::common::Rng(1));
  const double rev_left = 2.0 * M_PI * robot.wheel_radius_m * 1.01;
  enc.add_travel(rev_left * 0.999, -2.0 * M_PI * robot.wheel_radius_m / 500.0 * 0.5);
  EXPECT_EQ(enc.ticks().left, 499);
  EXPECT_EQ(enc.ticks().right, -1);
  // One true revolution reads as one nominal circumference: the radius error stays in the odometry.
  const auto inc = enc.take_odometry(core::common::Time::ms(10));
  EXPECT_NEAR(inc.delta_distance_m, (499.0 - 1.0) / 2.0 * 2.0 * M_PI * robot.wheel_radius_m / 500.0, 1e-12);
}

TEST(Odometry, WithoutErrorItMatchesTheTruthToTheTickResolution) {
  const RunResult r = run_route(open_floor(), 1);
  EXPECT_LT(position_error(r), 0.01);
  EXPECT_NEAR(core::common::wrap_angle(r.truth.theta - r.odometry.theta), 0.0, 0.01);
}

TEST(Odometry, ErrorGrowsWithTheConfiguredNoise) {
  double sum_low = 0.0, sum_high = 0.0;
  const int seeds = 6;
  for (int seed = 1; seed <= seeds; ++seed) {
    scenario::Scenario s = open_floor();
    s.robot.odometry_error.wheel_sigma_per_sqrt_m = 0.002;
    sum_low += position_error(run_route(s, static_cast<std::uint64_t>(seed)));
    s.robot.odometry_error.wheel_sigma_per_sqrt_m = 0.02;
    sum_high += position_error(run_route(s, static_cast<std::uint64_t>(seed)));
  }
  EXPECT_GT(sum_high / seeds, 0.02);
  EXPECT_GT(sum_high, 3.0 * sum_low) << "low " << sum_low / seeds << " high " << sum_high / seeds;
}

TEST(Odometry, NoiseDoesNotMoveTheTruth) {
  scenario::Scenario s = open_floor();
  const RunResult clean = run_route(s, 3);
  s.robot.odometry_error.wheel_sigma_per_sqrt_m = 0.05;
  const RunResult noisy = run_route(s, 3);
  EXPECT_DOUBLE_EQ(clean.truth.x, noisy.truth.x);
  EXPECT_DOUBLE_EQ(clean.truth.theta, noisy.truth.theta);
}

TEST(Odometry, SameSeedSameTicksOtherSeedOtherTicks) {
  scenario::Scenario s = open_floor();
  s.robot.odometry_error.wheel_sigma_per_sqrt_m = 0.01;
  const RunResult a = run_route(s, 7), b = run_route(s, 7), c = run_route(s, 8);
  ASSERT_EQ(a.ticks.size(), b.ticks.size());
  bool differs = false;
  for (std::size_t i = 0; i < a.ticks.size(); ++i) {
    EXPECT_EQ(a.ticks[i].left, b.ticks[i].left);
    EXPECT_EQ(a.ticks[i].right, b.ticks[i].right);
    differs |= a.ticks[i].left != c.ticks[i].left || a.ticks[i].right != c.ticks[i].right;
  }
  EXPECT_EQ(a.odometry.x, b.odometry.x);
  EXPECT_EQ(a.odometry.theta, b.odometry.theta);
  EXPECT_TRUE(differs);
}

TEST(Odometry, RightWheelTooLargeGivesTheExpectedHeadingDrift) {
  // Equal commands: the larger right wheel rolls further, so the robot curves left, while the encoders
  // count equal revolutions and the odometry believes it went straight.
  scenario::Scenario s = open_floor();
  s.robot.odometry_error.right_radius_scale = 1.02;
  World w(s, core::common::Rng(1));
  testing::drive(w, 0.4, 0.4, 5.0);
  const auto inc = w.take_odometry(w.now());
  const double left_travel = 0.4 * 5.0 - 0.4 * 0.4 / 2.0;  // minus the ramp
  const double expected_drift = 0.02 * left_travel / s.robot.wheel_base_m;
  EXPECT_NEAR(w.pose().theta, expected_drift, 0.03 * expected_drift);
  EXPECT_NEAR(inc.delta_theta_rad, 0.0, 2.0 * (2.0 * M_PI * s.robot.wheel_radius_m / 500.0) / s.robot.wheel_base_m);
  EXPECT_NEAR(inc.delta_distance_m, left_travel, 0.01);
}

TEST(Odometry, WiderTrueBaseMakesOdometryOverestimateTurns) {
  scenario::Scenario s = open_floor();
  s.robot.odometry_error.wheel_base_scale = 1.1;
  World w(s, core::common::Rng(1));
  testing::drive(w, -0.2, 0.2, 2.0);
  testing::drive(w, 0.0, 0.0, 0.5);
  const double true_turn = w.pose().theta;
  EXPECT_NEAR(true_turn, 0.8 / (1.1 * s.robot.wheel_base_m), 2e-3);
  EXPECT_NEAR(w.take_odometry(w.now()).delta_theta_rad, 1.1 * true_turn, 0.01);
}

// The filter's bias model (core/slam/odometry_bias.hpp) against the simulated wheels: from the odometry's
// increments and the scenario's scales it must give the heading the base really turned.
TEST(Odometry, TheFiltersBiasModelGivesTheTrueTurnFromTheOdometry) {
  scenario::Scenario s = open_floor();
  s.robot.odometry_error.left_radius_scale = 1.01;
  s.robot.odometry_error.right_radius_scale = 0.99;
  s.robot.odometry_error.wheel_base_scale = 1.05;
  const core::slam::OdometryBias bias = core::slam::odometry_bias_of(1.01, 0.99, 1.05, s.robot.wheel_base_m);
  World w(s, core::common::Rng(1));
  testing::drive(w, 0.3, 0.4, 3.0);   // a left curve
  testing::drive(w, -0.2, 0.2, 1.0);  // a turn on the spot
  testing::drive(w, 0.0, 0.0, 0.5);
  const auto inc = w.take_odometry(w.now());
  const double predicted = (1.0 + bias.turn_scale) * inc.delta_theta_rad + bias.curvature_rad_per_m * inc.delta_distance_m;
  // Without the bias the odometry is 0.145 rad off here; with it 0.002 rad, the ticks' resolution (3 mrad).
  EXPECT_GT(std::abs(core::common::wrap_angle(w.pose().theta - inc.delta_theta_rad)), 0.1);
  EXPECT_NEAR(core::common::wrap_angle(w.pose().theta - predicted), 0.0, 0.005);
}

TEST(Odometry, IncrementsCarryTheirTimeAndSumToTheTotal) {
  World w(open_floor(), core::common::Rng(1));
  w.set_wheel_speeds(0.3, 0.3);
  double sum = 0.0;
  for (int i = 0; i < 300; ++i) {
    w.step(0.01);
    if (i % 5 == 4) {
      const auto inc = w.take_odometry(w.now());
      EXPECT_EQ(inc.time, w.now());
      sum += inc.delta_distance_m;
    }
  }
  EXPECT_NEAR(sum, w.pose().x - 5.0, 0.002);
  EXPECT_DOUBLE_EQ(w.take_odometry(w.now()).delta_distance_m, 0.0);
}

TEST(Odometry, PortHandsIncrementsToTheHandler) {
  World w(open_floor(), core::common::Rng(1));
  OdometryPort port(w);
  w.set_wheel_speeds(0.3, 0.3);
  for (int i = 0; i < 100; ++i) w.step(0.01);
  port.publish(w.now());  // no handler yet: taken and dropped
  std::vector<core::ports::OdometryIncrement> seen;
  port.set_handler([&](const core::ports::OdometryIncrement& inc) { seen.push_back(inc); });
  for (int i = 0; i < 100; ++i) w.step(0.01);
  port.publish(w.now());
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].time, Time::s(2));
  EXPECT_NEAR(seen[0].delta_distance_m, 0.3, 0.002);
}

}  // namespace
}  // namespace smartobj::sim::world
