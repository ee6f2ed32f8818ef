#include "sim/scenario/load_scenario.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/scenario/section_parsers.hpp"

namespace smartobj::sim::scenario {

namespace {

Scenario parse_document(const YAML::Node& root, const ParseContext& ctx) {
  if (!root || root.IsNull()) throw ScenarioError({ctx.file, 1, 1}, "scenario: the file is empty");
  MapReader top(root, "", ctx.file);
  Scenario s;
  s.source_file = ctx.file;
  s.name = top.string("name", std::filesystem::path(ctx.file).stem().string());
  parse_world(top.required_child("world"), ctx, s);
  if (const YAML::Node objects = top.child("objects")) parse_objects(objects, ctx, s);
  parse_robot(top.required_child("robot"), ctx, s.robot);
  if (const YAML::Node route = top.child("route")) parse_route(route, ctx, s.route);
  if (const YAML::Node run = top.child("run")) parse_run(run, ctx, s.run);
  if (const YAML::Node radio = top.child("radio")) parse_radio(radio, ctx, s.radio);
  if (const YAML::Node discovery = top.child("discovery")) parse_discovery(discovery, ctx, s.discovery);
  if (const YAML::Node slam = top.child("slam")) parse_slam(slam, ctx, s.slam);
  if (const YAML::Node camera = top.child("camera")) parse_camera(camera, ctx, s.camera);
  if (top.has("mission")) parse_mission(top.child("mission"), ctx, s.mission.emplace());
  top.finish();
  const YAML::Node run = root["run"];
  if (s.mission && !(run && run.IsMap() && run["duration_s"])) s.run.duration_s = mission_duration_s(s);
  check_consistency(s, ctx);
  return s;
}

Scenario load_text(const std::string& yaml, const std::string& file, const LoadConfig& options) {
  ParseContext ctx{file, std::filesystem::absolute(std::filesystem::path(file)).parent_path(), &options};
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError({file, e.mark.line + 1, e.mark.column + 1}, "invalid YAML: " + e.msg);
  }
  return parse_document(expand_generator(root, ctx), ctx);
}

}  // namespace

double mission_duration_s(const Scenario& s) {
  int smart = 0;
  for (const auto& o : s.objects) smart += o.is_smart() ? 1 : 0;
  const auto& b = s.bounds;
  const double seconds = 240.0 + 3.0 * (b.max.x - b.min.x) * (b.max.y - b.min.y) + 60.0 * smart;
  return 60.0 * std::ceil(seconds / 60.0 - 1e-9);  // a whole minute stays one whatever the rounding of the area
}

Scenario load_scenario(const std::string& path, const LoadConfig& options) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw ScenarioError({path, 0, 0}, "scenario file not found");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError({path, 0, 0}, "cannot read the scenario file");
  std::ostringstream text;
  text << in.rdbuf();
  return load_text(text.str(), path, options);
}

Scenario load_scenario_from_string(const std::string& yaml, const std::string& file, const LoadConfig& options) {
  return load_text(yaml, file, options);
}

}  // namespace smartobj::sim::scenario
