#pragma once
// What the building generator is asked for: one definition per setting (core/common/config_fields.hpp), read by
// the `generator:` section of a scenario file, by `smartobj generate`'s flags and by the schema tables.
#include <array>
#include <cstddef>
#include <utility>

#include "core/common/config_fields.hpp"

namespace smartobj::sim::generator {

enum class LightingLevel { kNormal, kDim };

struct GeneratorConfig {
  std::size_t seed = 1;
  double width_m = 14.0;
  double height_m = 9.0;
  int rooms = 4;
  int objects = 8;  // smart objects: the 12 built-in smart designs, then variants of them
  int dummies = 12;
  LightingLevel lighting = LightingLevel::kNormal;

  static constexpr const char* kDefinedIn = "sim/generator/generator_config.hpp";
  template <class Self, class V>
  static void fields(Self& c, V& v) {
    using core::config::Range;
    v.field(c.seed, {"seed", "", Range::non_negative(), "the building's seed: the same settings and seed give the same file byte for byte"});
    v.field(c.width_m, {"width_m", "m", Range::between(6, 40), "outer width of the building (x)"});
    v.field(c.height_m, {"height_m", "m", Range::between(5, 40), "outer depth of the building (y)"});
    v.field(c.rooms, {"rooms", "", Range::between(1, 16), "rooms of the recursive partition, each at least 2.4 m wide, joined by 1.2 m doors"});
    v.field(c.objects, {"objects", "", Range::between(1, 60), "smart objects (mote ids 1..N): the 12 built-in smart designs, then variants of them"});
    v.field(c.dummies, {"dummies", "", Range::between(0, 40), "dummy objects without a mote, some look-alikes of the smart ones"});
    v.field(c.lighting, {"lighting", "", {}, "normal: the default ceiling lights; dim: weaker lights, a darker scene"});
  }
};

}  // namespace smartobj::sim::generator

template <>
struct smartobj::core::config::EnumNames<smartobj::sim::generator::LightingLevel> {
  static constexpr std::array values{std::pair{sim::generator::LightingLevel::kNormal, "normal"},
                                     std::pair{sim::generator::LightingLevel::kDim, "dim"}};
};
