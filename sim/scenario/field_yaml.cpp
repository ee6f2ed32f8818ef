#include "sim/scenario/field_yaml.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>

#include "core/common/config_text.hpp"
#include "core/common/pose2d.hpp"

namespace smartobj::sim::scenario {

namespace {

core::config::Range in_degrees(const core::config::Range& r) {
  core::config::Range d = r;
  if (r.min > -1e299) d.min = core::common::rad_to_deg(r.min);
  if (r.max < 1e299) d.max = core::common::rad_to_deg(r.max);
  return d;
}

}  // namespace

void YamlFieldReader::field(double& v, const core::config::Field& f) {
  if (!f.is_angle()) {
    v = map_.number(f.key, v, f.range);
    return;
  }
  // An angle in radians as `key`, or in degrees as `key_deg`, not both; the range is checked in the unit given.
  const std::string key = f.key, deg = key + "_deg";
  const bool rad_given = map_.has(key), deg_given = map_.has(deg);
  if (rad_given && deg_given)
    throw ScenarioError(map_.location_of(deg),
                        map_.path_of(key) + ": give either '" + key + "' (radians) or '" + deg + "', not both");
  const double r = map_.number(key, v, f.range);
  const double d = map_.number(deg, core::common::rad_to_deg(v), in_degrees(f.range));
  v = deg_given ? core::common::deg_to_rad(d) : r;
}

namespace {
// A field's range narrowed to what its integer type holds, so no value is cut on the way in.
template <class Int>
core::config::Range within_type(core::config::Range r) {
  r.min = std::max(r.min, static_cast<double>(std::numeric_limits<Int>::min()));
  r.max = std::min(r.max, static_cast<double>(std::numeric_limits<Int>::max()));
  return r;
}
}  // namespace

void YamlFieldReader::field(int& v, const core::config::Field& f) {
  v = static_cast<int>(map_.integer(f.key, v, within_type<int>(f.range)));
}
void YamlFieldReader::field(std::size_t& v, const core::config::Field& f) {
  v = static_cast<std::size_t>(
      map_.integer(f.key, static_cast<std::int64_t>(v), within_type<std::int64_t>(within_type<std::size_t>(f.range))));
}
void YamlFieldReader::field(std::uint16_t& v, const core::config::Field& f) {
  v = static_cast<std::uint16_t>(map_.integer(f.key, v, within_type<std::uint16_t>(f.range)));
}
void YamlFieldReader::field(bool& v, const core::config::Field& f) { v = map_.boolean(f.key, v); }

void YamlFieldReader::field(core::common::Time& v, const core::config::Field& f) {
  if (!map_.has(f.key)) return (void)map_.child(f.key);
  v = core::common::Time::from_seconds(map_.number(f.key, 0.0, f.range));
}

void YamlFieldReader::field(std::string& v, const core::config::Field& f) { v = map_.string(f.key, v); }

void YamlFieldReader::field(std::vector<std::string>& v, const core::config::Field& f) {
  const YAML::Node list = map_.child(f.key);
  if (!list) return;
  const std::string what = map_.path_of(f.key);
  expect_sequence(list, what, map_.file());
  v.clear();
  for (const auto& item : list) v.push_back(to_string(item, what, map_.file()));
}

void YamlFieldReader::field(std::vector<double>& v, const core::config::Field& f) {
  const YAML::Node list = map_.child(f.key);
  if (!list) return;
  const std::string what = map_.path_of(f.key);
  expect_sequence(list, what, map_.file());
  if (list.size() == 0) fail_at(list, map_.file(), what + ": expected at least one value");
  v.clear();
  for (const auto& item : list) v.push_back(to_number(item, what, map_.file(), f.range));
}

namespace {
// Shortest decimal that parses back to exactly `v`: yaml-cpp's own double output is lossy or noisy.
std::string number(double v) { return core::config::shortest(v); }
}  // namespace

void YamlFieldWriter::field(const double& v, const core::config::Field& f) {
  out_ << YAML::Key << f.key << YAML::Value << number(v);
}
void YamlFieldWriter::field(const int& v, const core::config::Field& f) {
  out_ << YAML::Key << f.key << YAML::Value << std::to_string(v);
}
void YamlFieldWriter::field(const std::size_t& v, const core::config::Field& f) {
  out_ << YAML::Key << f.key << YAML::Value << std::to_string(v);
}
void YamlFieldWriter::field(const std::uint16_t& v, const core::config::Field& f) {
  out_ << YAML::Key << f.key << YAML::Value << std::to_string(v);
}
void YamlFieldWriter::field(const bool& v, const core::config::Field& f) {
  out_ << YAML::Key << f.key << YAML::Value << YAML::TrueFalseBool << YAML::LowerCase << v;
}
void YamlFieldWriter::field(const core::common::Time& v, const core::config::Field& f) {
  out_ << YAML::Key << f.key << YAML::Value << number(v.seconds());
}
// User text always double-quoted: a name such as "null", "true" or "1e3" must stay a string.
void YamlFieldWriter::field(const std::string& v, const core::config::Field& f) {
  out_ << YAML::Key << f.key << YAML::Value << YAML::DoubleQuoted << v;
}
void YamlFieldWriter::field(const std::vector<std::string>& v, const core::config::Field& f) {
  out_ << YAML::Key << f.key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const auto& s : v) out_ << YAML::DoubleQuoted << s;
  out_ << YAML::EndSeq;
}
void YamlFieldWriter::field(const std::vector<double>& v, const core::config::Field& f) {
  out_ << YAML::Key << f.key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (double d : v) out_ << number(d);
  out_ << YAML::EndSeq;
}

}  // namespace smartobj::sim::scenario
