// The shipped default scenario builds into a world: every wall segment, furniture piece and floor
// object becomes an obstacle, and the robot starts free.
#include <gtest/gtest.h>

#include "sim/scenario/load_scenario.hpp"
#include "sim/world/world.hpp"

namespace smartobj::sim::world {
namespace {

TEST(OfficeScenario, BuildsAndTheRobotStartsFree) {
  const scenario::Scenario s = scenario::load_scenario("scenarios/office.yaml");
  World w(s, core::common::Rng(1));
  std::size_t segments = 0;
  for (const auto& wall : s.walls) segments += wall.points.size() - 1 + (wall.closed && wall.points.size() > 2 ? 1 : 0);
  std::size_t floor_objects = 0;
  for (const auto& o : s.objects) floor_objects += o.base_z_m < 0.5 ? 1 : 0;
  EXPECT_EQ(w.obstacles().size(), 4 + segments + s.furniture.size() + floor_objects);
  w.step(s.run.physics_step_s);
  EXPECT_FALSE(w.in_contact());
  EXPECT_EQ(w.contact_count(), 0u);
  EXPECT_NEAR(w.pose().x, s.robot.start.x, 1e-6);
}

}  // namespace
}  // namespace smartobj::sim::world
