// The `base:` key: a scenario file that is another one with a few sections changed (scenarios/faults/ are the
// office with a fault schedule). The base file (relative to this one's folder) is expanded first, its own base and
// generator included; this file's sections are laid over it as over a generated building (expand_generator.cpp):
// a key of the file replaces the base's, nested mappings merge, lists are replaced whole.
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/common/quoted_value.hpp"
#include "sim/scenario/section_parsers.hpp"

namespace smartobj::sim::scenario {

namespace {

constexpr int kMaxBaseDepth = 8;

// The base file as its messages name it: relative to the working directory when it lies below it
// ("scenarios/office.yaml", not "/home/u/smartobj/scenarios/faults/../office.yaml").
std::string display_path(const std::filesystem::path& path) {
  const std::filesystem::path normal = path.lexically_normal();
  std::error_code ec;
  const std::filesystem::path here = std::filesystem::current_path(ec);
  if (ec) return normal.string();
  const std::filesystem::path relative = normal.lexically_relative(here);
  const bool below = !relative.empty() && *relative.begin() != "..";
  return below ? relative.string() : normal.string();
}

YAML::Node expand(const YAML::Node& root, const ParseContext& ctx, int depth) {
  if (!root.IsMap() || !root["base"].IsDefined()) return expand_generator(root, ctx);
  const YAML::Node key = root["base"];
  const std::string given = to_string(key, "base", ctx.file);
  if (depth >= kMaxBaseDepth) fail_at(key, ctx.file, "base: more than " + std::to_string(kMaxBaseDepth) + " files deep (a cycle?)");
  const std::filesystem::path path = std::filesystem::path(given).is_absolute() ? std::filesystem::path(given) : ctx.base_dir / given;
  // Checked before opening: opening a FIFO or a device would block or never end.
  std::error_code ec;
  const bool regular = std::filesystem::is_regular_file(path, ec);
  std::ifstream in;
  if (regular) in.open(path, std::ios::binary);
  if (!regular || !in)
    fail_at(key, ctx.file, "base: file not found: " + core::common::quoted_value(given) + " (looked for " + path.string() + ")");
  std::ostringstream text;
  text << in.rdbuf();
  const ParseContext base_ctx{display_path(path), std::filesystem::absolute(path).parent_path(), ctx.options, ctx.origins};
  YAML::Node base = load_single_document(text.str(), base_ctx.file);
  if (!base.IsMap()) fail_at(key, ctx.file, "base: " + core::common::quoted_value(given) + " is not a scenario (a YAML mapping)");
  base = expand(base, base_ctx, depth + 1);
  base.remove("name");  // the scenario is named after its own file
  YAML::Node out = root;
  out.remove("base");
  overlay(out, base, *ctx.origins, base_ctx.file);
  return expand_generator(out, ctx);
}

}  // namespace

YAML::Node expand_base(const YAML::Node& root, const ParseContext& ctx) { return expand(root, ctx, 0); }

}  // namespace smartobj::sim::scenario
