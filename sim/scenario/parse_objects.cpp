#include <algorithm>
#include <filesystem>

#include "core/common/did_you_mean.hpp"
#include "core/common/quoted_value.hpp"
#include "sim/scenario/parse_helpers.hpp"
#include "sim/scenario/section_parsers.hpp"
#include "sim/scenario/size_limits.hpp"

namespace smartobj::sim::scenario {

void parse_texture(MapReader& map, const ParseContext& ctx, std::string& name, std::string& file, int& variant,
                   bool required) {
  const bool has_name = map.has("texture"), has_file = map.has("texture_file");
  if (has_name && has_file)
    throw ScenarioError(map.location_of("texture_file"),
                        map.path() + ": give either 'texture' (a built-in name) or 'texture_file', not both");
  if (required) map.require_one_of({"texture", "texture_file"});
  if (has_name) {
    name = map.string("texture", "");
    const auto& known = ctx.options->known_textures;
    if (!known.empty() && std::find(known.begin(), known.end(), name) == known.end()) {
      std::string message = map.path_of("texture") + ": unknown built-in texture " + core::common::quoted_value(name);
      if (const auto s = core::common::closest_match(name, known)) message += " (did you mean '" + *s + "'?)";
      else {
        message += "; expected one of:";
        for (const auto& k : known) message += " " + k;
      }
      throw ScenarioError(map.location_of("texture"), message);
    }
  } else {
    map.child("texture");
  }
  if (has_file) {
    const std::string given = map.string("texture_file", "");
    const std::filesystem::path resolved = std::filesystem::path(given).is_absolute() ? std::filesystem::path(given) : ctx.base_dir / given;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(resolved, ec))
      throw ScenarioError(map.location_of("texture_file"), map.path_of("texture_file") + ": file not found: '" +
                                                                given + "' (looked for " + resolved.string() + ")");
    // The camera reads the file only when a mission starts: a file it cannot read would fail that run late.
    const std::string looked = given == resolved.string() ? "" : " (looked at " + resolved.string() + ")";
    if (std::filesystem::file_size(resolved, ec) == 0)
      throw ScenarioError(map.location_of("texture_file"), map.path_of("texture_file") + ": " + core::common::quoted_value(given) + " is empty" + looked);
    if (ctx.options->decodes_image && !ctx.options->decodes_image(resolved.string()))
      throw ScenarioError(map.location_of("texture_file"), map.path_of("texture_file") + ": '" + given +
                                                                "' is not an image the camera can decode (PNG, JPEG, ...)" + looked);
    file = std::filesystem::weakly_canonical(resolved).string();
  } else {
    map.child("texture_file");
  }
  // A variant is a seed of a built-in design; an image file has none, so the key there is a mistake.
  if (map.has("texture_variant")) {
    if (!has_name)
      throw ScenarioError(map.location_of("texture_variant"),
                          map.path_of("texture_variant") + ": only a built-in 'texture' has variants" +
                              (has_file ? " (this one is a texture_file)" : ""));
    variant = static_cast<int>(map.integer("texture_variant", 0, Range{0, kMaxTextureVariant}));
  } else {
    map.child("texture_variant");
  }
}

namespace {

SceneObject parse_object(const YAML::Node& node, const std::string& what, const ParseContext& ctx) {
  MapReader map(node, what, ctx.file);
  SceneObject o;
  o.where = map.location();
  o.name = map.required_string("name");
  if (map.has("mote_id"))
    o.mote_id = static_cast<std::uint16_t>(map.integer("mote_id", 0, Range{1, 65534}));
  else
    map.child("mote_id");
  o.pose = parse_pose(map.required_child("pose"), what + ".pose", ctx.file);
  o.base_z_m = map.number("base_z_m", 0.0, Range{0.0, 3.0});
  const std::string shape = map.string("shape", "box");
  if (shape == "box") {
    o.shape = Shape::kBox;
    const YAML::Node size = map.required_child("size_m");
    const Point2D s = parse_point(size, what + ".size_m", ctx.file, kObjectSizeRange);
    o.size_x_m = s.x;
    o.size_y_m = s.y;
    if (map.has("diameter_m"))
      throw ScenarioError(map.location_of("diameter_m"), what + ".diameter_m: only a cylinder has a diameter");
    map.child("diameter_m");
  } else if (shape == "cylinder") {
    o.shape = Shape::kCylinder;
    o.size_x_m = o.size_y_m = map.required_number("diameter_m", kObjectSizeRange);
    if (map.has("size_m"))
      throw ScenarioError(map.location_of("size_m"), what + ".size_m: a cylinder takes 'diameter_m', not 'size_m'");
    map.child("size_m");
  } else {
    throw ScenarioError(map.location_of("shape"), what + ".shape: expected 'box' or 'cylinder', got " + core::common::quoted_value(shape));
  }
  o.height_m = map.required_number("height_m", Range{0.01, 3.0});
  parse_texture(map, ctx, o.texture, o.texture_file, o.texture_variant, true);
  if (map.has("descriptor_method")) {
    if (!o.mote_id)
      throw ScenarioError(map.location_of("descriptor_method"),
                          what + ".descriptor_method: only a smart object (with a mote_id) carries descriptors");
    const std::string method = map.string("descriptor_method", "");
    const auto m = core::config::enum_from_name<core::vision::Method>(method);
    if (!m)
      throw ScenarioError(map.location_of("descriptor_method"), what + ".descriptor_method: expected " +
                                                                    core::config::enum_choices<core::vision::Method>() +
                                                                    ", got " + core::common::quoted_value(method));
    o.descriptor_method = *m;
  } else {
    map.child("descriptor_method");
  }
  map.finish();
  return o;
}

}  // namespace

void parse_objects(const YAML::Node& node, const ParseContext& ctx, Scenario& out) {
  expect_sequence(node, "objects", ctx.file);
  for (std::size_t i = 0; i < node.size(); ++i)
    out.objects.push_back(parse_object(node[i], "objects[" + std::to_string(i) + "]", ctx));
}

}  // namespace smartobj::sim::scenario
