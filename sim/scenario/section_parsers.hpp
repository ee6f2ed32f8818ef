#pragma once
// One parser per top-level section of a scenario file; internal to sim/scenario.
#include <filesystem>
#include <string>

#include <yaml-cpp/yaml.h>

#include "sim/scenario/load_scenario.hpp"
#include "sim/scenario/map_reader.hpp"
#include "sim/scenario/node_origins.hpp"
#include "sim/scenario/scenario.hpp"

namespace smartobj::sim::radio {
struct RadioConfig;
}
namespace smartobj::sim::camera {
struct CameraConfig;
struct Lighting;
}

namespace smartobj::sim::scenario {

struct ParseContext {
  std::string file;
  std::filesystem::path base_dir;  // relative files are resolved against the scenario's folder
  const LoadConfig* options = nullptr;
  NodeOrigins* origins = nullptr;  // where the nodes an overlay brings in came from (node_origins.hpp)
};

void parse_world(const YAML::Node& node, const ParseContext& ctx, Scenario& out);
void parse_objects(const YAML::Node& node, const ParseContext& ctx, Scenario& out);
void parse_robot(const YAML::Node& node, const ParseContext& ctx, Robot& out);
void parse_route(const YAML::Node& node, const ParseContext& ctx, Route& out);
void parse_run(const YAML::Node& node, const ParseContext& ctx, Run& out);
void parse_radio(const YAML::Node& node, const ParseContext& ctx, radio::RadioConfig& out);
void parse_slam(const YAML::Node& node, const ParseContext& ctx, Slam& out);
void parse_discovery(const YAML::Node& node, const ParseContext& ctx, core::robot::DiscoveryConfig& out);
void parse_camera(const YAML::Node& node, const ParseContext& ctx, camera::CameraConfig& out);
void parse_mission(const YAML::Node& node, const ParseContext& ctx, Mission& out);
void parse_faults(const YAML::Node& node, const ParseContext& ctx, Scenario& out);
void parse_lighting(const YAML::Node& node, const ParseContext& ctx, camera::Lighting& out);
// A file with a generator: section as the generated scenario with the file's other sections laid over it;
// any other file as it is (sim/scenario/expand_generator.cpp).
YAML::Node expand_generator(const YAML::Node& root, const ParseContext& ctx);
// Adds to `file` (the user's nodes, which keep their locations for messages) what `under` has and it lacks:
// a key of the file wins, nested mappings merge, lists are taken whole (a generated building, a base: file).
// Lays `file` over `under`: keys of `file` win, nested mappings merge. The nodes taken from `under` are recorded
// in `origins` as read from `under_file`.
void overlay(YAML::Node file, const YAML::Node& under, NodeOrigins& origins, const std::string& under_file);
// The one YAML document of a scenario file's text; a syntax error or a second document (after '---') is a
// ScenarioError at its line in `file`.
YAML::Node load_single_document(const std::string& text, const std::string& file);
// A file with a base: key as that file (expanded) with this file's sections laid over it, then its generator
// expanded (sim/scenario/expand_base.cpp); any other file as expand_generator makes it.
YAML::Node expand_base(const YAML::Node& root, const ParseContext& ctx);
// A wall's points (the YAML list `points_node`, for locations) make segments Box2D and the camera can build:
// no repeated point, and a polygon with an area that does not cross itself.
void check_wall_shape(const YAML::Node& points_node, const std::vector<Point2D>& points, bool closed,
                      const std::string& what, const std::string& file);
// Checks that need the whole scenario: ids, names, things inside the bounds, known materials.
void check_consistency(const Scenario& scenario, const ParseContext& ctx);

// The fault schedule against the rest of the scenario: names that exist, areas and poses inside the bounds (a
// pose clear of solids), times inside run.duration_s (sim/scenario/check_faults.cpp).
void check_faults(const Scenario& scenario);

// Whether the scene can stand as written (sim/scenario/check_geometry.cpp): throws for a solid inside another
// and the robot's start or a waypoint inside one; returns what loads but the model hides (an object under a desk).
std::vector<ScenarioWarning> check_geometry(const Scenario& scenario);
// The robot's body at `pose` is inside the bounds and clear of every solid, else a ScenarioError at `where`
// beginning with `at` (the start, a kidnapping's destination).
void check_body_clear(const Scenario& s, const Pose2D& pose, const SourceLocation& where, const std::string& at);

// Largest `texture_variant`: far more than a building needs, small enough to stay a readable seed.
inline constexpr double kMaxTextureVariant = 1000;

// Texture name or file (and the built-in's variant) of a furniture or object entry, validated.
void parse_texture(MapReader& map, const ParseContext& ctx, std::string& name, std::string& file, int& variant,
                   bool required);

}  // namespace smartobj::sim::scenario
