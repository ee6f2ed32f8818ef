#pragma once
// Reads one YAML mapping into typed values, checking type and range and remembering which keys were
// read, so that finish() can reject every key nobody asked for (with a "did you mean" suggestion).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/common/config_fields.hpp"
#include "sim/scenario/scenario_error.hpp"

namespace smartobj::sim::scenario {

// Accepted interval of a number (core/common/config_fields.hpp).
using Range = core::config::Range;

class MapReader {
 public:
  // `path` names the mapping in messages ("robot.odometry_error"); `file` is the scenario file.
  MapReader(const YAML::Node& node, std::string path, const std::string& file);

  bool has(const std::string& key) const;
  double number(const std::string& key, double fallback, Range range = {});
  double required_number(const std::string& key, Range range = {});
  std::int64_t integer(const std::string& key, std::int64_t fallback, Range range = {});
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, const std::string& fallback);
  std::string required_string(const std::string& key);
  // The child node (marks the key as read); an undefined node when absent.
  YAML::Node child(const std::string& key);
  YAML::Node required_child(const std::string& key);
  // Throws unless at least one of `keys` is given; a misspelling of one of them is named as the unknown key.
  void require_one_of(const std::vector<std::string>& keys) const;

  std::string path_of(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  SourceLocation location() const;
  SourceLocation location_of(const std::string& key) const;

  // Throws on the first key that was never read.
  void finish() const;

 private:
  // A required key (or one of several) is absent: names an unread key that is a likely misspelling of one,
  // else the missing key.
  [[noreturn]] void missing(const std::vector<std::string>& keys) const;

  YAML::Node node_;
  std::string path_;
  std::string file_;
  std::vector<std::string> known_;
};

SourceLocation location_of(const YAML::Node& node, const std::string& file);
[[noreturn]] void fail_at(const YAML::Node& node, const std::string& file, const std::string& message);

// Scalar conversions with precise messages; `what` names the value ("robot.wheel_base_m").
double to_number(const YAML::Node& node, const std::string& what, const std::string& file, Range range = {});
std::int64_t to_integer(const YAML::Node& node, const std::string& what, const std::string& file, Range range = {});
bool to_boolean(const YAML::Node& node, const std::string& what, const std::string& file);
std::string to_string(const YAML::Node& node, const std::string& what, const std::string& file);
// A sequence node (the error says what was expected if it is not one).
void expect_sequence(const YAML::Node& node, const std::string& what, const std::string& file);
std::string describe_node(const YAML::Node& node);

}  // namespace smartobj::sim::scenario
