// Every scenario shipped in scenarios/ loads, and its geometry is physically possible: nothing stands inside
// a wall, no floor object inside furniture, an object lifted off the floor stands on furniture of exactly
// that height, and the robot starts clear of everything. The loader checks most of this itself
// (sim/scenario/check_geometry.cpp); these are checked here again, independently, with the mistakes it does not
// catch (furniture across a wall, an object lifted onto nothing), and an object under a desk, invisible to the
// camera and never recognised, is allowed only with the loader's warning.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "sim/scenario/load_scenario.hpp"
#include "tests/support/scenario_files.hpp"

namespace smartobj::sim::scenario {
namespace {

namespace fs = std::filesystem;

using test::scenario_files;

double distance_to_segment(const Point2D& p, const Point2D& a, const Point2D& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

// Each segment of each wall with its half thickness.
struct Segment {
  Point2D a, b;
  double half_thickness;
};
std::vector<Segment> wall_segments(const Scenario& s) {
  std::vector<Segment> out;
  for (const Wall& w : s.walls) {
    const std::size_t n = w.closed ? w.points.size() : w.points.size() - 1;
    for (std::size_t k = 0; k < n; ++k) out.push_back({w.points[k], w.points[(k + 1) % w.points.size()], w.thickness_m / 2});
  }
  return out;
}

// A point inside a furniture footprint grown by margin (negative: shrunk).
bool inside(const Furniture& f, const Point2D& p, double margin) {
  const Point2D local = f.pose.inverse().transform(p);
  return std::abs(local.x) < f.size_x_m / 2 + margin && std::abs(local.y) < f.size_y_m / 2 + margin;
}

// Radius of the circle around an object's footprint: conservative for a box.
double footprint_radius(const SceneObject& o) {
  return o.shape == Shape::kCylinder ? o.size_x_m / 2 : std::hypot(o.size_x_m, o.size_y_m) / 2;
}
// The half-size of the footprint along its shorter side: the least it reaches out from its centre.
double inner_radius(const SceneObject& o) { return std::min(o.size_x_m, o.size_y_m) / 2; }

class ScenarioFamily : public ::testing::TestWithParam<std::string> {};

TEST_P(ScenarioFamily, LoadsAndNothingStandsInsideAnythingElse) {
  const std::string path = GetParam();
  const Scenario s = load_scenario(path);
  const std::string file = fs::path(path).filename().string();
  const auto walls = wall_segments(s);
  // Touching is allowed (a cabinet against a wall), a centimetre into it is not.
  constexpr double kSlack = 0.01;

  // Furniture may reach into a wall's thickness (office.yaml's west cabinet sits 5 cm into the outer wall,
  // harmless), not across its axis: that puts it in two rooms at once, or through a door's frame.
  for (const Furniture& f : s.furniture)
    for (const Segment& w : walls)
      for (int i = 0; i <= 200; ++i) {  // the wall's axis, sampled every half percent of its length
        const double t = i / 200.0;
        const Point2D p{w.a.x + t * (w.b.x - w.a.x), w.a.y + t * (w.b.y - w.a.y)};
        ASSERT_FALSE(inside(f, p, 0.0)) << file << ": furniture " << f.name << " crosses a wall at (" << p.x << ", " << p.y
                                        << ")";
      }

  for (const SceneObject& o : s.objects) {
    const Point2D c{o.pose.x, o.pose.y};
    const std::string what = file + ": object " + o.name;
    for (const Segment& w : walls)
      EXPECT_GE(distance_to_segment(c, w.a, w.b), inner_radius(o) + w.half_thickness - kSlack) << what << " is inside a wall";
    std::vector<const Furniture*> under;
    for (const Furniture& f : s.furniture)
      if (inside(f, c, o.base_z_m > 0 ? 0.0 : footprint_radius(o) - kSlack)) under.push_back(&f);
    if (o.base_z_m == 0.0) {
      // Under a desk is a sensible place (office.yaml's toolbox), but the desk is a solid block: the loader warns.
      const bool warned = std::any_of(s.warnings.begin(), s.warnings.end(), [&](const ScenarioWarning& w) {
        return w.message.find("'" + o.name + "': stands under the top of") != std::string::npos;
      });
      EXPECT_TRUE(under.empty() || warned) << what << " stands on the floor inside furniture " << under.front()->name
                                           << " and the loader does not warn";
    } else {
      const bool on_top = std::any_of(under.begin(), under.end(), [&](const Furniture* f) {
        return std::abs(f->height_m - o.base_z_m) < 1e-9 && inside(*f, c, -inner_radius(o) + kSlack);
      });
      EXPECT_TRUE(on_top) << what << " has base_z_m " << o.base_z_m << " but stands on no furniture of that height";
    }
  }

  const Point2D start{s.robot.start.x, s.robot.start.y};
  const double robot_radius = std::hypot(s.robot.body_length_m, s.robot.body_width_m) / 2;
  for (const SceneObject& o : s.objects)
    EXPECT_GE(std::hypot(o.pose.x - start.x, o.pose.y - start.y), robot_radius + footprint_radius(o))
        << file << ": the robot starts on object " << o.name;
  for (const Furniture& f : s.furniture) EXPECT_FALSE(inside(f, start, robot_radius)) << file << ": the robot starts on " << f.name;
  for (const Segment& w : walls)
    EXPECT_GE(distance_to_segment(start, w.a, w.b), robot_radius + w.half_thickness) << file << ": the robot starts in a wall";
}

std::string file_name(const ::testing::TestParamInfo<std::string>& info) {
  return fs::path(info.param).stem().string();
}

INSTANTIATE_TEST_SUITE_P(Scenarios, ScenarioFamily, ::testing::ValuesIn(scenario_files()), file_name);

// The family covers the kinds of building the project claims to handle; a file lost from it fails here.
TEST(ScenarioFamilyFiles, HoldTheBuildingsOfEveryKind) {
  std::set<std::string> names;
  for (const auto& f : scenario_files()) names.insert(fs::path(f).stem().string());
  for (const char* n : {"office", "mission_small", "hall", "corridor", "large_floor", "storeroom", "home"})
    EXPECT_TRUE(names.count(n)) << n;
}

}  // namespace
}  // namespace smartobj::sim::scenario
