#pragma once
// A configuration struct's field list (core/common/config_fields.hpp) read from, and written to, a YAML mapping:
// one reader and one writer for every section that has a field list, so a setting added to a struct is a
// scenario key at once, with its type, range and location in every error.
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/common/config_fields.hpp"
#include "core/common/quoted_value.hpp"
#include "core/common/time.hpp"
#include "sim/scenario/map_reader.hpp"

namespace smartobj::sim::scenario {

// Reads every listed field present in `map` (absent ones keep their defaults), sections as nested mappings.
// Angles (unit "rad", "rad/s") may be given in degrees as key_deg. Does not call map.finish(): the caller
// may read keys of its own from the same mapping first.
class YamlFieldReader {
 public:
  explicit YamlFieldReader(MapReader& map) : map_(map) {}

  void field(double& v, const core::config::Field& f);
  void field(int& v, const core::config::Field& f);
  void field(std::size_t& v, const core::config::Field& f);
  void field(std::uint16_t& v, const core::config::Field& f);
  void field(bool& v, const core::config::Field& f);
  void field(core::common::Time& v, const core::config::Field& f);
  void field(std::string& v, const core::config::Field& f);
  void field(std::vector<std::string>& v, const core::config::Field& f);
  void field(std::vector<double>& v, const core::config::Field& f);
  template <core::config::NamedEnum E>
  void field(E& v, const core::config::Field& f) {
    if (!map_.has(f.key)) return (void)map_.child(f.key);
    const std::string text = map_.string(f.key, "");
    if (const auto parsed = core::config::enum_from_name<E>(text)) v = *parsed;
    else
      throw ScenarioError(map_.location_of(f.key), map_.path_of(f.key) + ": expected " + core::config::enum_choices<E>() +
                                                       ", got " + core::common::quoted_value(text));
  }
  // A text setting as a scalar, or as a sequence of scalars read as their comma-separated list (an item that
  // does not parse on its own is the error's location).
  template <core::config::TextSetting T>
  void field(T& v, const core::config::Field& f) {
    const YAML::Node node = map_.child(f.key);
    if (!node) return;
    const std::string what = map_.path_of(f.key);
    std::string text;
    if (node.IsSequence()) {
      for (const auto& item : node) {
        const std::string one = to_string(item, what, map_.file());
        T probe = v;
        if (const auto error = T::parse(one, probe)) fail_at(item, map_.file(), what + ": " + *error);
        text += (text.empty() ? "" : ",") + one;
      }
    } else {
      text = to_string(node, what, map_.file());
    }
    if (const auto error = T::parse(text, v)) throw ScenarioError(map_.location_of(f.key), what + ": " + *error);
  }
  template <core::config::Configurable C>
  void section(const char* key, C& sub) {
    const YAML::Node node = map_.child(key);
    if (!node) return;
    MapReader inner(node, map_.path_of(key), map_.file());
    YamlFieldReader reader(inner);
    core::config::visit_fields(sub, reader);
    inner.finish();
  }
  template <core::config::Configurable C>
  void base(C& b) {
    core::config::visit_fields(b, *this);
  }

 private:
  MapReader& map_;
};

template <core::config::Configurable C>
void read_fields(MapReader& map, C& config) {
  YamlFieldReader reader(map);
  core::config::visit_fields(config, reader);
}

// Emits every listed field as `key: value` into the open mapping of `out`, sections as nested mappings.
class YamlFieldWriter {
 public:
  explicit YamlFieldWriter(YAML::Emitter& out) : out_(out) {}

  void field(const double& v, const core::config::Field& f);
  void field(const int& v, const core::config::Field& f);
  void field(const std::size_t& v, const core::config::Field& f);
  void field(const std::uint16_t& v, const core::config::Field& f);
  void field(const bool& v, const core::config::Field& f);
  void field(const core::common::Time& v, const core::config::Field& f);
  void field(const std::string& v, const core::config::Field& f);
  void field(const std::vector<std::string>& v, const core::config::Field& f);
  void field(const std::vector<double>& v, const core::config::Field& f);
  template <core::config::NamedEnum E>
  void field(const E& v, const core::config::Field& f) {
    out_ << YAML::Key << f.key << YAML::Value << core::config::enum_name(v);
  }
  template <core::config::TextSetting T>
  void field(const T& v, const core::config::Field& f) {
    out_ << YAML::Key << f.key << YAML::Value << v.text();
  }
  template <core::config::Configurable C>
  void section(const char* key, const C& sub) {
    out_ << YAML::Key << key << YAML::Value << YAML::BeginMap;
    core::config::visit_fields(sub, *this);
    out_ << YAML::EndMap;
  }
  template <core::config::Configurable C>
  void base(const C& b) {
    core::config::visit_fields(b, *this);
  }

 private:
  YAML::Emitter& out_;
};

template <core::config::Configurable C>
void write_fields(YAML::Emitter& out, const C& config) {
  YamlFieldWriter writer(out);
  core::config::visit_fields(config, writer);
}

}  // namespace smartobj::sim::scenario
