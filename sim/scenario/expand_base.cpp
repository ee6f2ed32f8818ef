// The `base:` key: a scenario file that is another one with a few sections changed (scenarios/faults/ are the
// office with a fault schedule). The base file (relative to this one's folder) is expanded first, its own base and
// generator included; this file's sections are laid over it as over a generated building (expand_generator.cpp):
// a key of the file replaces the base's, nested mappings merge, lists are replaced whole.
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/scenario/section_parsers.hpp"

namespace smartobj::sim::scenario {

namespace {

constexpr int kMaxBaseDepth = 8;

YAML::Node expand(const YAML::Node& root, const ParseContext& ctx, int depth) {
  if (!root.IsMap() || !root["base"].IsDefined()) return expand_generator(root, ctx);
  const YAML::Node key = root["base"];
  const std::string given = to_string(key, "base", ctx.file);
  if (depth >= kMaxBaseDepth) fail_at(key, ctx.file, "base: more than " + std::to_string(kMaxBaseDepth) + " files deep (a cycle?)");
  const std::filesystem::path path = std::filesystem::path(given).is_absolute() ? std::filesystem::path(given) : ctx.base_dir / given;
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec) || !in)
    fail_at(key, ctx.file, "base: file not found: '" + given + "' (looked for " + path.string() + ")");
  std::ostringstream text;
  text << in.rdbuf();
  const ParseContext base_ctx{path.string(), std::filesystem::absolute(path).parent_path(), ctx.options};
  YAML::Node base = load_single_document(text.str(), path.string());
  if (!base.IsMap()) fail_at(key, ctx.file, "base: '" + given + "' is not a scenario (a YAML mapping)");
  base = expand(base, base_ctx, depth + 1);
  base.remove("name");  // the scenario is named after its own file
  YAML::Node out = root;
  out.remove("base");
  overlay(out, base);
  return expand_generator(out, ctx);
}

}  // namespace

YAML::Node expand_base(const YAML::Node& root, const ParseContext& ctx) { return expand(root, ctx, 0); }

}  // namespace smartobj::sim::scenario
