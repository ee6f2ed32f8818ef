#include <algorithm>

#include "sim/scenario/parse_helpers.hpp"
#include "core/common/config_text.hpp"
#include "sim/scenario/section_parsers.hpp"
#include "sim/scenario/size_limits.hpp"

namespace smartobj::sim::scenario {

namespace {

// Typical 2.4 GHz losses of one crossing (PAPER.md, "Published radio facts").
const std::map<std::string, Material> kBuiltinMaterials = {
    {"drywall", {4.0}}, {"concrete", {12.0}}, {"brick", {8.0}}, {"glass", {2.0}}, {"wood", {3.0}}, {"metal", {20.0}},
};

Wall parse_wall(const YAML::Node& node, const std::string& what, const ParseContext& ctx) {
  MapReader map(node, what, ctx.file);
  Wall wall;
  wall.where = map.location();
  const bool has_points = map.has("points"), has_polygon = map.has("polygon");
  if (has_points == has_polygon)
    throw ScenarioError(map.location(), what + ": give exactly one of 'points' (a polyline) or 'polygon' (closed)");
  const std::string key = has_points ? "points" : "polygon";
  const YAML::Node points = map.child(key);
  wall.points = parse_points(points, what + "." + key, ctx.file, has_points ? 2 : 3);
  wall.closed = has_polygon;
  check_wall_shape(points, wall.points, wall.closed, what + "." + key, ctx.file);
  map.child(has_points ? "polygon" : "points");  // the other spelling is known too, for suggestions
  wall.material = map.string("material", wall.material);
  wall.thickness_m = map.number("thickness_m", wall.thickness_m, Range{0.01, 2.0});
  wall.height_m = map.number("height_m", wall.height_m, Range{0.1, 10.0});
  map.finish();
  return wall;
}

Furniture parse_furniture(const YAML::Node& node, const std::string& what, const ParseContext& ctx) {
  MapReader map(node, what, ctx.file);
  Furniture f;
  f.where = map.location();
  f.name = map.string("name", "");
  f.pose = parse_pose(map.required_child("pose"), what + ".pose", ctx.file);
  const YAML::Node size = map.required_child("size_m");
  const Point2D s = parse_point(size, what + ".size_m", ctx.file, kFurnitureSizeRange);
  f.size_x_m = s.x;
  f.size_y_m = s.y;
  f.height_m = map.number("height_m", f.height_m, Range{0.01, 5.0});
  parse_texture(map, ctx, f.texture, f.texture_file, f.texture_variant, false);
  if (!f.texture_file.empty()) f.texture.clear();
  map.finish();
  return f;
}

}  // namespace

void parse_world(const YAML::Node& node, const ParseContext& ctx, Scenario& out) {
  MapReader map(node, "world", ctx.file);
  const YAML::Node bounds_node = map.required_child("bounds");
  {
    MapReader bounds(bounds_node, "world.bounds", ctx.file);
    out.bounds.min = parse_point(bounds.required_child("min"), "world.bounds.min", ctx.file, kCoordinateRange);
    out.bounds.max = parse_point(bounds.required_child("max"), "world.bounds.max", ctx.file, kCoordinateRange);
    bounds.finish();
    const Point2D side{out.bounds.max.x - out.bounds.min.x, out.bounds.max.y - out.bounds.min.y};
    if (side.x <= 0.0 || side.y <= 0.0) fail_at(bounds_node, ctx.file, "world.bounds: expected max > min on both axes");
    if (side.x > kMaxBoundsSideM || side.y > kMaxBoundsSideM)
      fail_at(bounds_node, ctx.file, "world.bounds: " + core::config::exact_number(side.x) + " m x " +
                                         core::config::exact_number(side.y) + " m, expected at most " +
                                         core::config::exact_number(kMaxBoundsSideM) + " m on each side");
  }
  out.materials = kBuiltinMaterials;
  if (const YAML::Node materials = map.child("materials")) {
    MapReader list(materials, "world.materials", ctx.file);
    for (const auto& kv : materials) {
      // A material is named by its key: a null, empty or non-scalar key names nothing a wall could use.
      if (!kv.first.IsScalar() || kv.first.Scalar().empty())
        fail_at(kv.first, ctx.file, "world.materials: a material needs a name (its key), got " + describe_node(kv.first));
      const std::string name = kv.first.Scalar();
      MapReader m(list.child(name), "world.materials." + name, ctx.file);
      out.materials[name].loss_db = m.required_number("loss_db", Range{0.0, 100.0});
      m.finish();
    }
    list.finish();
  }
  if (const YAML::Node walls = map.child("walls")) {
    expect_sequence(walls, "world.walls", ctx.file);
    for (std::size_t i = 0; i < walls.size(); ++i)
      out.walls.push_back(parse_wall(walls[i], "world.walls[" + std::to_string(i) + "]", ctx));
  }
  if (const YAML::Node furniture = map.child("furniture")) {
    expect_sequence(furniture, "world.furniture", ctx.file);
    for (std::size_t i = 0; i < furniture.size(); ++i)
      out.furniture.push_back(parse_furniture(furniture[i], "world.furniture[" + std::to_string(i) + "]", ctx));
  }
  if (const YAML::Node lighting = map.child("lighting")) parse_lighting(lighting, ctx, out.lighting);
  map.finish();
}

}  // namespace smartobj::sim::scenario
