// A scene that cannot stand as written is refused at the entry that makes it so, with the solid it runs into;
// an object under a desk loads with a warning (the desk is a solid block).
#include <gtest/gtest.h>

#include "tests/support/load_error.hpp"

namespace smartobj::sim::scenario {
namespace {

using test::load_error;
using test::room_with;

// The room of room_with (a wall from (3, 0) to (3, 3), 0.2 m thick; the robot at (1, 1)) with a desk at (4.5, 4).
std::string room_with_desk(const std::string& extra) {
  return "world:\n"
         "  bounds: {min: [0, 0], max: [6, 5]}\n"
         "  walls:\n"
         "    - {points: [[3, 0], [3, 3]], thickness_m: 0.2}\n"
         "  furniture:\n"
         "    - {name: desk, pose: {x: 4.5, y: 4}, size_m: [1.4, 0.7], height_m: 0.75}\n"
         "robot:\n"
         "  start: {x: 1.0, y: 1.0}\n" +
         extra;
}

std::string object(const std::string& name, double x, double y, const std::string& more = "") {
  return "  - {name: " + name + ", pose: {x: " + std::to_string(x) + ", y: " + std::to_string(y) +
         "}, size_m: [0.4, 0.2], height_m: 0.3, texture: metal" + more + "}\n";
}

TEST(CheckGeometry, AnObjectInsideAWallIsRefused) {
  EXPECT_EQ(load_error(room_with("objects:\n" + object("crate", 3.1, 1.5))),
            "test.yaml:8:5: error: objects[0] 'crate': stands 0.20 m inside world.walls[0]");
  // Against the wall's face is allowed.
  EXPECT_EQ(load_error(room_with("objects:\n" + object("crate", 3.3, 1.5))), "");
}

TEST(CheckGeometry, ObjectsThatOverlapAreRefusedAndStackedOnesLoad) {
  EXPECT_EQ(load_error(room_with("objects:\n" + object("a", 1.5, 4) + object("b", 1.7, 4))),
            "test.yaml:9:5: error: objects[1] 'b': overlaps objects[0] 'a' by 0.20 m");
  EXPECT_EQ(load_error(room_with("objects:\n" + object("a", 1.5, 4) + object("b", 1.5, 4, ", base_z_m: 0.3"))), "");
}

TEST(CheckGeometry, AnObjectThroughAFurnitureTopIsRefused) {
  EXPECT_EQ(load_error(room_with_desk("objects:\n  - {name: lamp, pose: {x: 4.5, y: 4}, size_m: [0.2, 0.2], "
                                      "height_m: 1.0, texture: metal}\n")),
            "test.yaml:10:5: error: objects[0] 'lamp': reaches 0.20 m into world.furniture[0] 'desk' and through its top "
            "(base_z_m 0.00 m, furniture 0.75 m high)");
}

TEST(CheckGeometry, AnObjectUnderAFurnitureTopLoadsWithAWarningAndOneOnTopWithout) {
  const Scenario under = load_scenario_from_string(room_with_desk("objects:\n" + object("toolbox", 4.5, 4)), "test.yaml");
  ASSERT_EQ(under.warnings.size(), 1u);
  EXPECT_EQ(under.warnings[0].to_string(),
            "test.yaml:10:5: warning: objects[0] 'toolbox': stands under the top of world.furniture[0] 'desk', which is "
            "a solid block: the camera cannot see it nor the robot reach it");
  const Scenario on = load_scenario_from_string(room_with_desk("objects:\n" + object("mug", 4.5, 4, ", base_z_m: 0.75")),
                                                "test.yaml");
  EXPECT_TRUE(on.warnings.empty());
}

TEST(CheckGeometry, TheRobotsBodyMustStartClearOfEverything) {
  // The body is 0.44 m long: at x = 2.7 facing the wall its front reaches 2.92, past the wall's face at 2.9.
  EXPECT_EQ(load_error(room_with_desk("").replace(room_with_desk("").find("x: 1.0, y: 1.0"), 14, "x: 2.7, y: 1.0")),
            "test.yaml:8:10: error: robot.start: (2.7, 1) overlaps world.walls[0]");
  EXPECT_EQ(load_error(room_with_desk("").replace(room_with_desk("").find("x: 1.0, y: 1.0"), 14, "x: 4.5, y: 3.5")),
            "test.yaml:8:10: error: robot.start: (4.5, 3.5) overlaps world.furniture[0] 'desk'");
  EXPECT_EQ(load_error(room_with_desk("").replace(room_with_desk("").find("x: 1.0, y: 1.0"), 14, "x: 0.1, y: 1.0")),
            "test.yaml:8:10: error: robot.start: (0.1, 1): the robot's body reaches outside world.bounds (0, 0) .. (6, 5)");
  EXPECT_EQ(load_error(room_with("objects:\n" + object("box", 1.3, 1.0))),
            "test.yaml:6:10: error: robot.start: (1, 1) overlaps objects[0] 'box'");
  // An object on a desk is above the body: only the desk counts, and it is elsewhere.
  EXPECT_EQ(load_error(room_with_desk("objects:\n" + object("mug", 4.5, 4, ", base_z_m: 0.75"))), "");
}

TEST(CheckGeometry, AWaypointInsideASolidIsRefusedAtTheWaypoint) {
  EXPECT_EQ(load_error(room_with_desk("route:\n  waypoints: [[2, 2], [3.05, 1]]\n")),
            "test.yaml:10:23: error: route.waypoints[1]: (3.05, 1) is inside world.walls[0]");
  EXPECT_EQ(load_error(room_with_desk("route:\n  waypoints:\n    - [2, 2]\n    - [4.5, 4.2]\n")),
            "test.yaml:12:7: error: route.waypoints[1]: (4.5, 4.2) is inside world.furniture[0] 'desk'");
  EXPECT_EQ(load_error(room_with_desk("objects:\n" + object("crate", 1.5, 4) + "route:\n  waypoints: [[1.5, 4]]\n")),
            "test.yaml:12:15: error: route.waypoints[0]: (1.5, 4) is inside objects[0] 'crate'");
}

TEST(CheckGeometry, TheOfficeToolboxUnderItsDeskIsTheOnlyWarningOfTheOffice) {
  const Scenario office = load_scenario("scenarios/office.yaml");
  ASSERT_EQ(office.warnings.size(), 1u);
  EXPECT_NE(office.warnings[0].message.find("'toolbox': stands under the top of world.furniture["), std::string::npos)
      << office.warnings[0].message;
  EXPECT_NE(office.warnings[0].message.find("'ne_desk'"), std::string::npos) << office.warnings[0].message;
}

}  // namespace
}  // namespace smartobj::sim::scenario
