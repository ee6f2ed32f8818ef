#pragma once
// One definition per setting (Box2D's b2WorldDef: one def, one default). A configuration struct declares each
// setting once, as a member with its default, and lists its settings once, in a static member template
//
//   static constexpr const char* kDefinedIn = "core/slam/range_only_slam.hpp";
//   template <class Self, class V> static void fields(Self& c, V& v) {
//     v.field(c.sigma_db, {"sigma_db", "dB", Range::between(0.1, 30.0), "shadowing sigma the filter assumes"});
//     v.section("particle_filter", c.particle_filter);
//   }
//
// Every reader and writer walks that list: the scenario's YAML (sim/scenario/field_yaml.hpp), the replay log's
// meta rows (core/slam/replay_meta.hpp), `--set KEY=VALUE` overrides and the generated key tables of
// scenarios/README.md. `Self` is the struct or the const struct, so one list serves reading and writing.
// Members a host derives from its world (bounds, walls, the robot's start) are not listed: they are no setting.
// A visitor has field(member, Field) for each setting type, section(key, sub) for a nested struct (a nested
// mapping, a dotted key) and base(b) for the fields of a base class (at the same level).
#include <algorithm>
#include <array>
#include <concepts>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

namespace smartobj::core::config {

// Accepted interval of a number; open ends are infinite.
struct Range {
  double min = -1e300;
  double max = 1e300;
  bool min_exclusive = false;
  bool max_exclusive = false;
  static constexpr Range any() { return {}; }
  static constexpr Range positive() { return {0.0, 1e300, true, false}; }
  static constexpr Range non_negative() { return {0.0, 1e300, false, false}; }
  static constexpr Range between(double lo, double hi) { return {lo, hi, false, false}; }
  bool contains(double v) const {
    if (min_exclusive ? v <= min : v < min) return false;
    if (max_exclusive ? v >= max : v > max) return false;
    return true;
  }
  // "a number in [0.1, 30]", "a number > 0", "a number".
  std::string describe() const;
  // The same for an integer: "an integer in [1, 100]".
  std::string describe_integer() const;
};

// What a reader needs to know of one setting besides its type and default (the member itself).
struct Field {
  const char* key;        // its name in every file: YAML key, replay meta key (dotted below a section)
  const char* unit = "";  // "" for a plain number; "rad" or "rad/s": YAML also takes degrees as key_deg
  Range range = {};
  const char* doc = "";   // one line: what it does
  // An angle or an angular rate: YAML takes it in degrees too, as key_deg.
  bool is_angle() const { return std::string_view(unit) == "rad" || std::string_view(unit) == "rad/s"; }
};

// The names of an enum's values in files. Specialise with
//   static constexpr std::array<std::pair<E, const char*>, N> values{...};
template <class E>
struct EnumNames;

template <class E>
concept NamedEnum = std::is_enum_v<E> && requires { EnumNames<E>::values; };

template <NamedEnum E>
const char* enum_name(E v) {
  for (const auto& [value, name] : EnumNames<E>::values)
    if (value == v) return name;
  return "?";
}

template <NamedEnum E>
std::optional<E> enum_from_name(std::string_view text) {
  for (const auto& [value, name] : EnumNames<E>::values)
    if (text == name) return value;
  return std::nullopt;
}

// "'db' or 'range'", "'mobif', 'sift', 'orb' or 'akaze'".
template <NamedEnum E>
std::string enum_choices() {
  std::string out;
  const auto& values = EnumNames<E>::values;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += i + 1 == values.size() ? " or " : ", ";
    out += std::string("'") + values[i].second + "'";
  }
  return out;
}

// A setting with a text form of its own (a set of names, say): T::parse(text, out) sets `out` or says what was
// expected, text() is the form that parses back to the same value, T::accepted() what the key tables list.
template <class T>
concept TextSetting = requires(const T& t, std::string_view text, T& out) {
  { t.text() } -> std::convertible_to<std::string>;
  { T::parse(text, out) } -> std::same_as<std::optional<std::string>>;
  { T::accepted() } -> std::convertible_to<std::string>;
};

// A type with a field list.
template <class C>
concept Configurable = requires { std::remove_const_t<C>::kDefinedIn; };

// `c` as its base class `Base`, const if `c` is: a struct that extends another lists the base's fields with
// v.base(as_base<Base>(c)), so they keep the base's header as where they are declared.
template <class Base, class Self>
auto& as_base(Self& c) {
  if constexpr (std::is_const_v<Self>) return static_cast<const Base&>(c);
  else return static_cast<Base&>(c);
}

template <Configurable C, class V>
void visit_fields(C& config, V& visitor) {
  std::remove_const_t<C>::fields(config, visitor);
}

// Calls fn(dotted_key, member, field, defined_in) for every setting of `config` and of its sections, in
// declaration order; `defined_in` is the header of the struct that declares the member.
template <class Fn>
class Flattener {
 public:
  Flattener(Fn& fn, std::string prefix, const char* defined_in)
      : fn_(fn), prefix_(std::move(prefix)), defined_in_(defined_in) {}
  template <class T>
  void field(T& value, const Field& f) {
    fn_(prefix_ + f.key, value, f, defined_in_);
  }
  template <Configurable C>
  void section(const char* key, C& sub) {
    Flattener inner(fn_, prefix_ + key + ".", std::remove_const_t<C>::kDefinedIn);
    visit_fields(sub, inner);
  }
  template <Configurable C>
  void base(C& b) {
    Flattener inner(fn_, prefix_, std::remove_const_t<C>::kDefinedIn);
    visit_fields(b, inner);
  }

 private:
  Fn& fn_;
  std::string prefix_;
  const char* defined_in_;
};

template <Configurable C, class Fn>
void for_each_field(C& config, Fn&& fn, const std::string& prefix = "") {
  Flattener<std::remove_reference_t<Fn>> flat(fn, prefix, std::remove_const_t<C>::kDefinedIn);
  visit_fields(config, flat);
}

}  // namespace smartobj::core::config
