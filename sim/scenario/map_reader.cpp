#include "sim/scenario/map_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>

#include "core/common/config_text.hpp"
#include "core/common/did_you_mean.hpp"
#include "core/common/quoted_value.hpp"
#include "sim/scenario/node_origins.hpp"

namespace smartobj::sim::scenario {

namespace {

bool is_quoted(const YAML::Node& node) { return node.Tag() == "!"; }

// Keys now named as their structs name them: an error on an old key names the new one.
const std::map<std::string, std::string>& renamed_keys() {
  static const std::map<std::string, std::string> moved{
      {"slam.particles", "slam.particle_filter.particles"},
      {"slam.ambiguity_margin", "slam.particle_filter.ambiguity_margin"},
      {"slam.reinitialise", "slam.reinitialisation.enabled"},
      {"slam.curvature_bias_sigma_rad_per_m", "slam.odometry_bias.curvature_sigma_rad_per_m"},
      {"slam.turn_scale_bias_sigma", "slam.odometry_bias.turn_scale_sigma"},
      {"slam.hello_period_s", "discovery.hello_period_s"},
  };
  return moved;
}

}  // namespace

SourceLocation location_of(const YAML::Node& node, const std::string& file) {
  if (const NodeOrigins* origins = NodeOrigins::active())
    if (const SourceLocation* where = origins->find(node)) return *where;
  const YAML::Mark mark = node.Mark();
  return {file, mark.line + 1, mark.column + 1};
}

void fail_at(const YAML::Node& node, const std::string& file, const std::string& message) {
  throw ScenarioError(location_of(node, file), message);
}

std::string describe_node(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Null: return "nothing (null)";
    case YAML::NodeType::Scalar:
      return (is_quoted(node) ? "the string " : "") + core::common::quoted_value(node.Scalar());
    default: return "an undefined value";
  }
}

double to_number(const YAML::Node& node, const std::string& what, const std::string& file, Range range) {
  double v = 0.0;
  if (!node.IsScalar() || is_quoted(node) || !YAML::convert<double>::decode(node, v) || !std::isfinite(v))
    fail_at(node, file, what + ": expected " + range.describe() + ", got " + describe_node(node));
  if (!range.contains(v))
    fail_at(node, file, what + ": expected " + range.describe() + ", got " + core::config::exact_number(v));
  return v;
}

std::int64_t to_integer(const YAML::Node& node, const std::string& what, const std::string& file, Range range) {
  std::int64_t v = 0;
  const std::string& s = node.IsScalar() ? node.Scalar() : std::string();
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  const std::string expected = range.describe_integer();
  if (!node.IsScalar() || is_quoted(node) || ec != std::errc() || end != s.data() + s.size())
    fail_at(node, file, what + ": expected " + expected + ", got " + describe_node(node));
  if (!range.contains(static_cast<double>(v)))
    fail_at(node, file, what + ": expected " + expected + ", got " + std::to_string(v));
  return v;
}

bool to_boolean(const YAML::Node& node, const std::string& what, const std::string& file) {
  bool v = false;
  if (!node.IsScalar() || is_quoted(node) || !YAML::convert<bool>::decode(node, v))
    fail_at(node, file, what + ": expected true or false, got " + describe_node(node));
  return v;
}

std::string to_string(const YAML::Node& node, const std::string& what, const std::string& file) {
  if (!node.IsScalar()) fail_at(node, file, what + ": expected a string, got " + describe_node(node));
  return node.Scalar();
}

void expect_sequence(const YAML::Node& node, const std::string& what, const std::string& file) {
  if (!node.IsSequence()) fail_at(node, file, what + ": expected a list, got " + describe_node(node));
}

MapReader::MapReader(const YAML::Node& node, std::string path, const std::string& file)
    : node_(node), path_(std::move(path)), file_(file) {
  if (!node_.IsMap())
    fail_at(node_, file_, (path_.empty() ? std::string("scenario") : path_) + ": expected a mapping, got " +
                              describe_node(node_));
}

bool MapReader::has(const std::string& key) const { return static_cast<bool>(node_[key]); }

YAML::Node MapReader::child(const std::string& key) {
  known_.push_back(key);
  return node_[key];
}

YAML::Node MapReader::required_child(const std::string& key) {
  YAML::Node n = child(key);
  if (!n) missing({key});
  return n;
}

double MapReader::number(const std::string& key, double fallback, Range range) {
  const YAML::Node n = child(key);
  return n ? to_number(n, path_of(key), file_, range) : fallback;
}

double MapReader::required_number(const std::string& key, Range range) {
  return to_number(required_child(key), path_of(key), file_, range);
}

std::int64_t MapReader::integer(const std::string& key, std::int64_t fallback, Range range) {
  const YAML::Node n = child(key);
  return n ? to_integer(n, path_of(key), file_, range) : fallback;
}

bool MapReader::boolean(const std::string& key, bool fallback) {
  const YAML::Node n = child(key);
  return n ? to_boolean(n, path_of(key), file_) : fallback;
}

std::string MapReader::string(const std::string& key, const std::string& fallback) {
  const YAML::Node n = child(key);
  return n ? to_string(n, path_of(key), file_) : fallback;
}

std::string MapReader::required_string(const std::string& key) {
  return to_string(required_child(key), path_of(key), file_);
}

SourceLocation MapReader::location() const { return scenario::location_of(node_, file_); }

SourceLocation MapReader::location_of(const std::string& key) const {
  for (const auto& kv : node_)
    if (kv.first.Scalar() == key) return scenario::location_of(kv.first, file_);
  return location();
}

void MapReader::require_one_of(const std::vector<std::string>& keys) const {
  if (std::none_of(keys.begin(), keys.end(), [&](const std::string& k) { return has(k); })) missing(keys);
}

void MapReader::missing(const std::vector<std::string>& keys) const {
  const std::string where = path_.empty() ? std::string("scenario") : path_;
  std::string required = "'" + keys.front() + "'", others;
  for (std::size_t i = 1; i < keys.size(); ++i) {
    others += (i > 1 ? " or '" : "'") + keys[i] + "'";
    required += " or '" + keys[i] + "'";
  }
  // A required key is most often "missing" because it was misspelled: point at the typo instead.
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar() || std::find(known_.begin(), known_.end(), kv.first.Scalar()) != known_.end()) continue;
    const std::string& candidate = kv.first.Scalar();
    if (const auto meant = core::common::closest_match(candidate, keys))
      throw ScenarioError(location_of(candidate), where + ": unknown key " + core::common::quoted_value(candidate) + " (did you mean '" + *meant +
                                                      "'?); " + required + " is required");
  }
  throw ScenarioError(location(), where + ": missing required key '" + keys.front() + "'" +
                                      (others.empty() ? "" : " (or " + others + ")"));
}

void MapReader::finish() const {
  std::vector<std::string> seen;
  for (const auto& kv : node_) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("<non-scalar key>");
    // yaml-cpp keeps the first of two equal keys silently; a scenario with both is ambiguous.
    if (std::find(seen.begin(), seen.end(), key) != seen.end())
      throw ScenarioError(scenario::location_of(kv.first, file_),
                          (path_.empty() ? std::string("scenario") : path_) + ": duplicate key " + core::common::quoted_value(key));
    seen.push_back(key);
    if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
    std::string message = (path_.empty() ? std::string("scenario") : path_) + ": unknown key " + core::common::quoted_value(key);
    if (const auto moved = renamed_keys().find(path_of(key)); moved != renamed_keys().end())
      throw ScenarioError(scenario::location_of(kv.first, file_), message + " (it is now '" + moved->second + "')");
    if (const auto suggestion = core::common::closest_match(key, known_)) message += " (did you mean '" + *suggestion + "'?)";
    else {
      message += "; expected one of:";
      std::vector<std::string> listed;  // a key read twice (has() then child()) is listed once
      for (const auto& k : known_)
        if (std::find(listed.begin(), listed.end(), k) == listed.end()) listed.push_back(k);
      for (const auto& k : listed) message += " " + k;
    }
    throw ScenarioError(scenario::location_of(kv.first, file_), message);
  }
}

}  // namespace smartobj::sim::scenario
