// The `generator:` section: a scenario file that names a building by its generator settings instead of giving
// world, objects and robot. The generated text is the base; every other section of the file is laid over it,
// mapping by mapping (a key of the file replaces the generated one; nested mappings merge), so
// `run: {duration_s: 60}` keeps the generated seed and `mission: {viewpoints: 2}` the generated mission.
#include "sim/generator/generate_scenario.hpp"
#include "sim/scenario/field_yaml.hpp"
#include "sim/scenario/section_parsers.hpp"

namespace smartobj::sim::scenario {

namespace {

}  // namespace

void overlay(YAML::Node file, const YAML::Node& under, NodeOrigins& origins, const std::string& under_file) {
  for (const auto& kv : under) {
    const std::string key = kv.first.Scalar();
    const YAML::Node& const_file = file;
    const YAML::Node mine = const_file[key];
    if (!mine.IsDefined()) {
      file[key] = kv.second;
      origins.add_subtree(kv.second, under_file);
      // The key itself is made anew in `file`, without a position: it stands for `under`'s key.
      const YAML::Mark m = kv.first.Mark();
      const SourceLocation* deeper = origins.find(kv.first);
      const SourceLocation key_where = deeper ? *deeper : SourceLocation{under_file, m.line + 1, m.column + 1};
      for (const auto& made : file)
        if (made.first.IsScalar() && made.first.Scalar() == key) origins.add_key(made.first, key_where);
    } else if (mine.IsMap() && kv.second.IsMap()) {
      overlay(file[key], kv.second, origins, under_file);
    }
  }
}

YAML::Node expand_generator(const YAML::Node& root, const ParseContext& ctx) {
  if (!root.IsMap()) return root;
  const YAML::Node section = root["generator"];
  if (!section.IsDefined()) return root;
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    if (key == "world" || key == "objects")
      throw ScenarioError(location_of(kv.first, ctx.file),
                          key + ": given beside generator:, which makes the building's world and objects; give "
                                "either generator or world and objects, not both");
  }
  generator::GeneratorConfig config;
  if (!section.IsNull()) {
    MapReader map(section, "generator", ctx.file);
    read_fields(map, config);
    map.finish();
  }
  std::string text;
  try {
    text = generator::generate_scenario(config);
  } catch (const generator::GeneratorError& e) {
    throw ScenarioError(location_of(section, ctx.file), std::string("generator: ") + e.what());
  }
  YAML::Node generated = YAML::Load(text);
  generated.remove("name");  // the scenario is named after its own file, not after the seed
  // The file's own tree (a handle to it: its nodes keep their locations), without the section.
  YAML::Node out = root;
  out.remove("generator");
  overlay(out, generated, *ctx.origins, ctx.file + " (its generator: section's building)");
  return out;
}

}  // namespace smartobj::sim::scenario
