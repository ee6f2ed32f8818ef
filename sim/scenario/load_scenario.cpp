#include "sim/scenario/load_scenario.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "sim/scenario/section_parsers.hpp"

namespace smartobj::sim::scenario {

namespace {

// The top-level sections, declared once: what is read, in this order, and so every key an unknown one is
// compared with ("did you mean"), whichever sections a file happens to give.
struct Section {
  const char* key;
  bool required;
  void (*parse)(const YAML::Node&, const ParseContext&, Scenario&);
};

constexpr Section kSections[] = {
    {"world", true, [](const YAML::Node& n, const ParseContext& c, Scenario& s) { parse_world(n, c, s); }},
    {"objects", false, [](const YAML::Node& n, const ParseContext& c, Scenario& s) { parse_objects(n, c, s); }},
    {"robot", true, [](const YAML::Node& n, const ParseContext& c, Scenario& s) { parse_robot(n, c, s.robot); }},
    {"route", false,
     [](const YAML::Node& n, const ParseContext& c, Scenario& s) {
       parse_route(n, c, s.route);
       for (const YAML::Node& p : n["waypoints"]) s.route.waypoint_where.push_back(location_of(p, c.file));
     }},
    {"run", false, [](const YAML::Node& n, const ParseContext& c, Scenario& s) { parse_run(n, c, s.run); }},
    {"radio", false, [](const YAML::Node& n, const ParseContext& c, Scenario& s) { parse_radio(n, c, s.radio); }},
    {"discovery", false,
     [](const YAML::Node& n, const ParseContext& c, Scenario& s) { parse_discovery(n, c, s.discovery); }},
    {"slam", false, [](const YAML::Node& n, const ParseContext& c, Scenario& s) { parse_slam(n, c, s.slam); }},
    {"camera", false, [](const YAML::Node& n, const ParseContext& c, Scenario& s) { parse_camera(n, c, s.camera); }},
    // `mission:` with nothing under it is a mission with every default, so presence is what counts.
    {"mission", false,
     [](const YAML::Node& n, const ParseContext& c, Scenario& s) { parse_mission(n, c, s.mission.emplace()); }},
    {"faults", false, [](const YAML::Node& n, const ParseContext& c, Scenario& s) { parse_faults(n, c, s); }},
};

Scenario parse_document(const YAML::Node& root, const ParseContext& ctx) {
  if (!root || root.IsNull()) throw ScenarioError({ctx.file, 1, 1}, "scenario: the file is empty");
  MapReader top(root, "", ctx.file);
  Scenario s;
  s.source_file = ctx.file;
  s.name = top.string("name", std::filesystem::path(ctx.file).stem().string());
  top.child("generator");  // expanded before parsing (expand_generator), still a key of the file
  top.child("base");       // likewise (expand_base)
  for (const Section& section : kSections) {
    const YAML::Node node = section.required ? top.required_child(section.key) : top.child(section.key);
    if (node) section.parse(node, ctx, s);
  }
  top.finish();
  const YAML::Node run = root["run"];
  if (s.mission && !(run && run.IsMap() && run["duration_s"])) s.run.duration_s = mission_duration_s(s);
  check_consistency(s, ctx);
  s.warnings = check_geometry(s);
  check_faults(s);
  return s;
}

Scenario load_text(const std::string& yaml, const std::string& file, const LoadConfig& options) {
  NodeOrigins origins;
  const NodeOrigins::Scope scope(origins);  // errors at nodes of a base file name that file
  ParseContext ctx{file, std::filesystem::absolute(std::filesystem::path(file)).parent_path(), &options, &origins};
  const YAML::Node root = load_single_document(yaml, file);
  return parse_document(expand_base(root, ctx), ctx);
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
