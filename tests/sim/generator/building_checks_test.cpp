// The checks fail on the bugs they exist for: each test breaks a valid generated building in one way.
#include "sim/generator/building_checks.hpp"

#include <gtest/gtest.h>

#include "sim/generator/generate_scenario.hpp"

namespace smartobj::sim::generator {
namespace {

Building valid_building() {
  GeneratorConfig c;
  c.seed = 11;
  Building b = generate_building(c);
  EXPECT_TRUE(check_building(b).empty());
  return b;
}

bool mentions(const std::vector<std::string>& problems, const std::string& text) {
  for (const std::string& p : problems)
    if (p.find(text) != std::string::npos) return true;
  return false;
}

std::string joined(const std::vector<std::string>& problems) {
  std::string out;
  for (const std::string& p : problems) out += p + "\n";
  return out;
}

TEST(BuildingChecks, FurnitureIntoAWallIsFound) {
  Building b = valid_building();
  Piece& f = b.furniture.front();
  // Slide it 5 cm past the outer wall's inner face (0.1 m from its centre line).
  const double dx = f.footprint.x0 - 0.05;
  f.footprint.x0 -= dx;
  f.footprint.x1 -= dx;
  const auto problems = check_building(b);
  EXPECT_TRUE(mentions(problems, "furniture " + f.name + " overlaps wall")) << joined(problems);
}

TEST(BuildingChecks, TwoPiecesOverlappingAreFound) {
  Building b = valid_building();
  ASSERT_GE(b.furniture.size(), 2u);
  b.furniture[1].footprint = b.furniture[0].footprint;
  EXPECT_TRUE(mentions(check_building(b), "overlaps furniture " + b.furniture[1].name));
}

TEST(BuildingChecks, AClosedDoorLeavesFloorUnreachable) {
  Building b = valid_building();
  ASSERT_FALSE(b.doors.empty());
  for (const Door& d : b.doors) {
    const Point2D a = d.along_x ? Point2D{d.from, d.at} : Point2D{d.at, d.from};
    const Point2D e = d.along_x ? Point2D{d.to, d.at} : Point2D{d.at, d.to};
    b.walls.push_back({a, e, 0.1, "drywall"});
  }
  const auto problems = check_building(b);
  EXPECT_TRUE(mentions(problems, "cannot be reached from the start")) << joined(problems);
  EXPECT_TRUE(mentions(problems, "has no floor reachable from the start")) << joined(problems);
}

TEST(BuildingChecks, ADoorNarrowerThanTheRobotNeedsIsClosed) {
  Building b = valid_building();
  // Narrow every door to 0.65 m: the robot's 2 x 0.35 m clearance no longer passes.
  for (const Door& d : b.doors) {
    const double mid = (d.from + d.to) / 2;
    for (double end : {d.from, d.to}) {
      const double inner = end < mid ? mid - 0.325 : mid + 0.325;
      const Point2D a = d.along_x ? Point2D{end, d.at} : Point2D{d.at, end};
      const Point2D e = d.along_x ? Point2D{inner, d.at} : Point2D{d.at, inner};
      b.walls.push_back({a, e, 0.1, "drywall"});
    }
  }
  EXPECT_TRUE(mentions(check_building(b), "cannot be reached from the start"));
}

TEST(BuildingChecks, AnObjectFloatingOffItsFurnitureIsFound) {
  Building b = valid_building();
  Item* floor_item = nullptr;
  for (Item& o : b.objects)
    if (o.base_z_m == 0) floor_item = &o;
  ASSERT_NE(floor_item, nullptr);
  floor_item->base_z_m = 0.75;  // in the air where it stands
  EXPECT_TRUE(mentions(check_building(b), "object " + floor_item->name + " stands at base_z_m"));
}

TEST(BuildingChecks, AnObjectWalledInIsSeenFromNowhere) {
  Building b = valid_building();
  Item& o = b.objects.front();
  // Four furniture-height boxes around it (the sight line may not cross furniture).
  const Rect r = o.footprint;
  b.furniture.push_back({"box_w", {r.x0 - 0.3, r.y0 - 0.3, r.x0 - 0.02, r.y1 + 0.3}, 1.2, "wood"});
  b.furniture.push_back({"box_e", {r.x1 + 0.02, r.y0 - 0.3, r.x1 + 0.3, r.y1 + 0.3}, 1.2, "wood"});
  b.furniture.push_back({"box_s", {r.x0 - 0.02, r.y0 - 0.3, r.x1 + 0.02, r.y0 - 0.02}, 1.2, "wood"});
  b.furniture.push_back({"box_n", {r.x0 - 0.02, r.y1 + 0.02, r.x1 + 0.02, r.y1 + 0.3}, 1.2, "wood"});
  const auto problems = check_building(b);
  EXPECT_TRUE(mentions(problems, "object " + o.name + " at")) << joined(problems);
}

TEST(BuildingChecks, AStartInsideFurnitureOrOutOfBoundsIsFound) {
  Building b = valid_building();
  b.start = b.furniture.front().footprint.centre();
  auto problems = check_building(b);
  EXPECT_TRUE(mentions(problems, "overlaps " + b.furniture.front().name)) << joined(problems);
  EXPECT_TRUE(mentions(problems, "is not free at the planner's clearance")) << joined(problems);
  b = valid_building();
  b.start = {b.bounds.x1 + 1, 1};
  EXPECT_TRUE(mentions(check_building(b), "is too near the bounds"));
}

TEST(BuildingChecks, AnObjectOutsideTheBoundsIsFound) {
  Building b = valid_building();
  Item& o = b.objects.back();
  o.base_z_m = 0;
  o.footprint = {b.bounds.x1 + 0.5, 1, b.bounds.x1 + 0.8, 1.3};
  EXPECT_TRUE(mentions(check_building(b), "object " + o.name + " leaves the bounds"));
}

}  // namespace
}  // namespace smartobj::sim::generator
