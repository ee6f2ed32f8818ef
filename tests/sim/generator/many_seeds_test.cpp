// A thousand buildings: each loads through the scenario loader and what the loader read passes every geometric
// check (sim/generator/building_checks.hpp). About 10 s in Release on one core.
#include <gtest/gtest.h>

#include <set>

#include "sim/generator/building_checks.hpp"
#include "sim/generator/generate_scenario.hpp"
#include "sim/scenario/load_scenario.hpp"
#include "sim/textures/texture_catalog.hpp"
#include "tests/sim/generator/scenario_building.hpp"

namespace smartobj::sim::generator {
namespace {

TEST(GeneratorSeeds, AThousandBuildingsLoadAndPassEveryCheck) {
  scenario::LoadConfig options;
  options.known_textures = textures::builtin_texture_names();
  int failures = 0;
  for (std::size_t seed = 1; seed <= 1000 && failures < 5; ++seed) {
    GeneratorConfig c;
    c.seed = seed;
    // Small buildings as well as the default, every lighting.
    if (seed % 4 == 1) {
      c.width_m = 9;
      c.height_m = 7;
      c.rooms = 3;
      c.objects = 6;
      c.dummies = 6;
    }
    if (seed % 5 == 0) c.lighting = LightingLevel::kDim;
    SCOPED_TRACE(generate_command(c));
    const Building generated = generate_building(c);
    const scenario::Scenario s = scenario::load_scenario_from_string(scenario_text(generated, c), "generated.yaml", options);
    for (const auto& w : s.warnings) ADD_FAILURE() << w.to_string();  // a generated building hides nothing
    Building loaded = testing::building_of(s);
    ASSERT_EQ(loaded.walls.size(), generated.walls.size());
    loaded.rooms = generated.rooms;  // the file has no rooms: the checks take them from the generator
    const auto problems = check_building(loaded);
    for (const std::string& p : problems) ADD_FAILURE() << p;
    failures += !problems.empty();
    // Every room is at least the least room size, the doors at least 1.1 m wide.
    EXPECT_EQ(static_cast<int>(generated.rooms.size()), c.rooms);
    for (const Rect& r : generated.rooms) EXPECT_GE(std::min(r.width(), r.depth()), 2.4 - 1e-9);
    for (const Door& d : generated.doors) EXPECT_GE(d.to - d.from, 1.1);
    std::set<int> motes;
    for (const Item& o : loaded.objects)
      if (o.mote_id) motes.insert(o.mote_id);
    EXPECT_EQ(static_cast<int>(motes.size()), c.objects);
    EXPECT_EQ(*motes.rbegin(), c.objects);
  }
}

}  // namespace
}  // namespace smartobj::sim::generator
