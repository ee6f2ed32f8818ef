#include <gtest/gtest.h>

#include <cmath>

#include "sim/world/world.hpp"
#include "tests/sim/world/test_scenarios.hpp"

namespace smartobj::sim::world {
namespace {
using testing::drive;
using testing::open_floor;

// Distance lost to the ramp from rest to v at acceleration a: v^2 / (2a) (continuous limit).
double ramp_loss(double v, double a) { return v * v / (2.0 * a); }

TEST(WorldDrive, StraightDriveCoversSpeedTimesTimeMinusRamp) {
  const scenario::Scenario s = open_floor();
  World w(s, core::common::Rng(1));
  drive(w, 0.5, 0.5, 4.0);
  const Pose2D p = w.pose();
  const double expected = 0.5 * 4.0 - ramp_loss(0.5, s.robot.max_wheel_accel_mps2);
  EXPECT_NEAR(p.x - 5.0, expected, 0.01);
  EXPECT_NEAR(p.y, 5.0, 1e-4);
  EXPECT_NEAR(p.theta, 0.0, 1e-4);
  EXPECT_NEAR(w.velocity().v_mps, 0.5, 1e-3);
  EXPECT_NEAR(w.velocity().omega_rps, 0.0, 1e-4);
  EXPECT_NEAR(w.distance_travelled_m(), p.x - 5.0, 1e-4);
  EXPECT_EQ(w.contact_count(), 0u);
  EXPECT_EQ(w.now(), core::common::Time::s(4));
}

TEST(WorldDrive, SpeedCommandsSaturateAtTheMotorLimit) {
  const scenario::Scenario s = open_floor();
  World w(s, core::common::Rng(1));
  drive(w, 5.0, 5.0, 3.0);
  EXPECT_NEAR(w.velocity().v_mps, s.robot.max_wheel_speed_mps, 1e-3);
  EXPECT_DOUBLE_EQ(w.motor_left_mps(), s.robot.max_wheel_speed_mps);
}

TEST(WorldDrive, InPlaceTurnGivesTheExpectedAngle) {
  const scenario::Scenario s = open_floor();
  World w(s, core::common::Rng(1));
  drive(w, -0.2, 0.2, 2.0);
  drive(w, 0.0, 0.0, 1.0);
  // Ramp up and ramp down cancel: each wheel rolls 0.2 m/s * 2 s.
  const double expected = 2.0 * 0.2 * 2.0 / s.robot.wheel_base_m;
  const Pose2D p = w.pose();
  EXPECT_NEAR(p.theta, expected, 2e-3);
  EXPECT_NEAR(p.x, 5.0, 1e-3);
  EXPECT_NEAR(p.y, 5.0, 1e-3);
  EXPECT_NEAR(w.velocity().omega_rps, 0.0, 1e-4);
}

TEST(WorldDrive, ArcFollowsTheWheelBase) {
  // Left 0.2, right 0.4: turn rate (vr - vl) / b, radius b/2 * (vr + vl) / (vr - vl) = 1.5 b.
  const scenario::Scenario s = open_floor();
  World w(s, core::common::Rng(1));
  const double radius = 1.5 * s.robot.wheel_base_m;
  const auto centre = [&] {
    const Pose2D p = w.pose();
    return Point2D{p.x - radius * std::sin(p.theta), p.y + radius * std::cos(p.theta)};
  };
  drive(w, 0.2, 0.4, 1.0);  // past the ramp
  const Point2D c1 = centre();
  drive(w, 0.2, 0.4, 5.0);
  const Point2D c2 = centre();
  EXPECT_NEAR(core::common::distance(c1, c2), 0.0, 1e-4);
  EXPECT_NEAR(w.velocity().omega_rps, 0.2 / s.robot.wheel_base_m, 1e-3);
}

TEST(WorldDrive, StopsAtAWallWithoutPenetrating) {
  scenario::Scenario s = open_floor();
  scenario::Wall wall;
  wall.points = {{7.0, 0.0}, {7.0, 20.0}};
  wall.thickness_m = 0.1;
  s.walls.push_back(wall);
  World w(s, core::common::Rng(1));
  drive(w, 0.75, 0.75, 6.0);
  const double face = 7.0 - 0.05;
  const double half_length = s.robot.body_length_m / 2.0;
  const Pose2D p = w.pose();
  EXPECT_LE(p.x, face - half_length + 0.02);  // Box2D's skin and slop
  EXPECT_GE(p.x, face - half_length - 0.03);  // it did reach the wall
  EXPECT_NEAR(w.velocity().v_mps, 0.0, 0.01);
  EXPECT_GE(w.contact_count(), 1u);
  EXPECT_TRUE(w.in_contact());
  // No wheel spin on a stall: the odometry shows the distance actually covered.
  EXPECT_NEAR(w.take_odometry(w.now()).delta_distance_m, p.x - 5.0, 0.01);
}

TEST(WorldDrive, DiagonalApproachNeverCrossesTheWall) {
  scenario::Scenario s = open_floor();
  scenario::Wall wall;
  wall.points = {{7.0, 0.0}, {7.0, 20.0}};
  s.walls.push_back(wall);
  s.robot.start = {5.0, 5.0, 0.5};
  World w(s, core::common::Rng(1));
  w.set_wheel_speeds(0.75, 0.75);
  double max_x = 0.0;
  for (int i = 0; i < 1000; ++i) {
    w.step(0.01);
    max_x = std::max(max_x, w.pose().x);
  }
  // A corner of the rotated body is further out than the half length; the centre stays behind the face.
  EXPECT_LE(max_x, 6.95 - s.robot.body_width_m / 2.0 + 0.02);
  EXPECT_TRUE(w.in_contact());
}

TEST(WorldDrive, ObliqueStallTurnsTheBodyAndOdometryFollowsIt) {
  // Pushing a wall at an angle: the traction-limited push at the leading corner pivots the body square
  // to the wall. The wheels turn with the body, so the odometry sees that turn.
  scenario::Scenario s = open_floor();
  scenario::Wall wall;
  wall.points = {{7.0, 0.0}, {7.0, 20.0}};
  s.walls.push_back(wall);
  s.robot.start = {5.0, 5.0, 0.5};
  World w(s, core::common::Rng(1));
  drive(w, 0.5, 0.5, 8.0);
  EXPECT_NEAR(w.pose().theta, 0.0, 0.02);
  EXPECT_NEAR(w.take_odometry(w.now()).delta_theta_rad, w.pose().theta - 0.5, 0.02);
}

TEST(WorldDrive, SameScenarioGivesBitIdenticalTruthThroughContacts) {
  scenario::Scenario s = open_floor();
  scenario::Wall wall;
  wall.points = {{7.0, 0.0}, {7.0, 20.0}};
  s.walls.push_back(wall);
  s.robot.start = {5.0, 5.0, 0.7};
  World a(s, core::common::Rng(4)), b(s, core::common::Rng(4));
  for (int i = 0; i < 800; ++i) {
    const double l = 0.5 + 0.2 * std::sin(i * 0.01), r = 0.5 - 0.1 * std::cos(i * 0.013);
    a.set_wheel_speeds(l, r);
    b.set_wheel_speeds(l, r);
    a.step(0.01);
    b.step(0.01);
  }
  EXPECT_GE(a.contact_count(), 1u);
  EXPECT_EQ(a.pose().x, b.pose().x);
  EXPECT_EQ(a.pose().y, b.pose().y);
  EXPECT_EQ(a.pose().theta, b.pose().theta);
  EXPECT_EQ(a.encoder_ticks().left, b.encoder_ticks().left);
}

TEST(WorldDrive, FloorObjectsBlockAndDeskObjectsDoNot) {
  scenario::Scenario s = open_floor();
  scenario::SceneObject bin;
  bin.name = "bin";
  bin.shape = scenario::Shape::kCylinder;
  bin.size_x_m = 0.3;
  bin.pose = {7.0, 5.0, 0.0};
  s.objects.push_back(bin);
  scenario::SceneObject mug = bin;
  mug.name = "mug on a desk";
  mug.pose = {7.0, 8.0, 0.0};
  mug.base_z_m = 0.75;
  s.objects.push_back(mug);

  World blocked(s, core::common::Rng(1));
  drive(blocked, 0.5, 0.5, 8.0);
  EXPECT_LE(blocked.pose().x, 7.0 - 0.15 - s.robot.body_length_m / 2.0 + 0.02);
  EXPECT_GE(blocked.contact_count(), 1u);

  s.robot.start = {5.0, 8.0, 0.0};
  World free(s, core::common::Rng(1));
  drive(free, 0.5, 0.5, 8.0);
  EXPECT_GT(free.pose().x, 8.0);
  EXPECT_EQ(free.contact_count(), 0u);
}

TEST(WorldDrive, StepRejectsNonPositiveDt) {
  World w(open_floor(), core::common::Rng(1));
  EXPECT_THROW(w.step(0.0), std::invalid_argument);
  EXPECT_THROW(w.step(-0.01), std::invalid_argument);
}

TEST(WorldDrive, InvalidRobotParametersNameTheField) {
  scenario::Scenario s = open_floor();
  s.robot.mass_kg = 0.0;
  try {
    World w(s, core::common::Rng(1));
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("robot.mass_kg"), std::string::npos) << e.what();
  }
}

TEST(WorldDrive, AStartInsideAnObstacleIsAnErrorNamingIt) {
  scenario::Scenario s = open_floor();
  scenario::Furniture desk;
  desk.name = "desk";
  desk.pose = {5.6, 5.0, 0.0};  // its edge at 5.1 cuts the body (front at 5.22)
  s.furniture.push_back(desk);
  try {
    World w(s, core::common::Rng(1));
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("furniture 'desk'"), std::string::npos) << e.what();
  }
  s.furniture[0].pose.x = 5.75;  // edge at 5.25: 3 cm clear
  EXPECT_NO_THROW(World(s, core::common::Rng(1)));
  s.furniture.clear();
  s.robot.start = {0.1, 5.0, 0.0};  // through the left bound
  EXPECT_THROW(World(s, core::common::Rng(1)), std::invalid_argument);
}

TEST(WorldDrive, RayCastReportsWallCrossingsNearestFirst) {
  scenario::Scenario s = open_floor();
  scenario::Wall a;
  a.points = {{8.0, 0.0}, {8.0, 20.0}};
  a.material = "brick";
  scenario::Wall b;
  b.points = {{12.0, 0.0}, {12.0, 20.0}};
  s.walls = {b, a};
  World w(s, core::common::Rng(1));
  const auto hits = w.ray_cast({6.0, 10.0}, {14.0, 10.0});
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_NEAR(hits[0].point.x, 7.95, 1e-4);
  EXPECT_EQ(w.obstacles()[hits[0].obstacle].material, "brick");
  EXPECT_NEAR(hits[1].point.x, 11.95, 1e-4);
  EXPECT_LT(hits[0].fraction, hits[1].fraction);
  // The robot's own body is not a hit.
  EXPECT_TRUE(w.ray_cast({4.0, 5.0}, {6.0, 5.0}).empty());
  EXPECT_TRUE(w.ray_cast({6.0, 5.0}, {6.0, 5.0}).empty());
}

TEST(WorldDrive, RayThroughAWallCornerIsOneCrossing) {
  scenario::Scenario s = open_floor();
  scenario::Wall corner;
  corner.points = {{10.0, 10.0}, {14.0, 10.0}, {14.0, 14.0}};
  corner.thickness_m = 0.2;
  s.walls.push_back(corner);
  World w(s, core::common::Rng(1));
  // Diagonally through the corner box where the two segments overlap.
  const auto hits = w.ray_cast({13.0, 9.0}, {15.0, 11.0});
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_EQ(w.obstacles()[hits[0].obstacle].kind, ObstacleKind::kWall);
  // A ray crossing both legs away from the corner crosses twice.
  EXPECT_EQ(w.ray_cast({12.0, 9.0}, {15.0, 12.0}).size(), 2u);
  // Out of a corner of the bounds: one boundary crossing.
  EXPECT_EQ(w.ray_cast({19.5, 19.5}, {20.5, 20.5}).size(), 1u);
}

}  // namespace
}  // namespace smartobj::sim::world
