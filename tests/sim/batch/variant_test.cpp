#include "sim/batch/variant.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "sim/batch/load_variant.hpp"

namespace smartobj::sim::batch {
namespace {

std::string message_of(const std::string& vary) {
  try {
    parse_vary(vary);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(Vary, ParsesKeysAndValuesWithBracketedLists) {
  const VarySpec s = parse_vary("robot.odometry_error.wheel_sigma_per_sqrt_m=0.002,0.01");
  EXPECT_EQ(s.key, "robot.odometry_error.wheel_sigma_per_sqrt_m");
  EXPECT_EQ(s.values, (std::vector<std::string>{"0.002", "0.01"}));
  EXPECT_EQ(parse_vary("robot.start=[1, 2],{x: 1, y: 3}").values, (std::vector<std::string>{"[1, 2]", "{x: 1, y: 3}"}));
}

TEST(Vary, RejectsMalformedFlagsNamingThem) {
  EXPECT_NE(message_of("robot.mass_kg").find("expected KEY=V1,V2"), std::string::npos);
  EXPECT_NE(message_of("=1,2").find("expected KEY=V1,V2"), std::string::npos);
  EXPECT_NE(message_of("robot..mass_kg=1").find("empty segment"), std::string::npos);
  EXPECT_NE(message_of("robot.mass_kg=1,,2").find("empty value"), std::string::npos);
  EXPECT_NE(message_of("robot.mass_kg=").find("empty value"), std::string::npos);
  EXPECT_NE(message_of("robot.mass_kg=3,3").find("listed twice"), std::string::npos);
  EXPECT_THROW(expand_variants({parse_vary("a.b=1"), parse_vary("a.b=2")}), UsageError);
}

TEST(Vary, IntegerRangesExpandInOrderBesideListedValues) {
  const VarySpec spec = parse_vary("generator.seed=1..4,10,-2..-1");
  EXPECT_EQ(spec.key, "generator.seed");
  EXPECT_EQ(spec.values, (std::vector<std::string>{"1", "2", "3", "4", "10", "-2", "-1"}));
  EXPECT_EQ(parse_vary("generator.seed=7..7").values, (std::vector<std::string>{"7"}));
  EXPECT_EQ(parse_vary("generator.seed=1..10000").values.size(), 10000u);
  // A list value keeps its dots: it is one value, not a range.
  EXPECT_EQ(parse_vary("robot.start=[1..2]").values, (std::vector<std::string>{"[1..2]"}));
  EXPECT_EQ(parse_vary("slam.calibration_file=../bench/radio/calibration_default.csv").values,
            (std::vector<std::string>{"../bench/radio/calibration_default.csv"}));
}

TEST(Vary, RejectsBackwardNonIntegerAndHugeRanges) {
  EXPECT_NE(message_of("generator.seed=5..1").find("ends before it starts"), std::string::npos);
  EXPECT_NE(message_of("generator.seed=1.5..3").find("two integers"), std::string::npos);
  EXPECT_NE(message_of("generator.seed=1..x").find("two integers"), std::string::npos);
  EXPECT_NE(message_of("generator.seed=..3").find("two integers"), std::string::npos);
  EXPECT_NE(message_of("generator.seed=1..10001").find("at most 10000"), std::string::npos);
  EXPECT_NE(message_of("generator.seed=1..6000,7000..12000").find("at most 10000"), std::string::npos);
  // A range that repeats a listed value is a value listed twice.
  EXPECT_NE(message_of("generator.seed=1..3,2").find("listed twice"), std::string::npos);
}

TEST(Vary, CartesianProductFirstFlagOutermostWithStableNames) {
  const auto v = expand_variants({parse_vary("a.x=1,2"), parse_vary("b=p,q")});
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[0].name, "a.x=1+b=p");
  EXPECT_EQ(v[1].name, "a.x=1+b=q");
  EXPECT_EQ(v[3].name, "a.x=2+b=q");
  EXPECT_EQ(v[3].index, 3);
  EXPECT_EQ(expand_variants({}).at(0).name, "base");
  // The name depends on the settings only, not on where the variant sits in the product.
  EXPECT_EQ(expand_variants({parse_vary("b=q")}).at(0).name, variant_name({{"b", "q"}}));
}

TEST(Vary, UnsafeCharactersAreReplacedAndAHashKeepsNamesDistinct) {
  const std::string a = variant_name({{"robot.start", "[1, 2]"}});
  const std::string b = variant_name({{"robot.start", "[1,_2]"}});
  EXPECT_EQ(a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._=+-"), std::string::npos) << a;
  EXPECT_NE(a, b);
  EXPECT_EQ(a, variant_name({{"robot.start", "[1, 2]"}}));
  EXPECT_NE(a.front(), '.');
  EXPECT_LE(variant_name({{"k", std::string(500, 'x')}}).size(), 140u);
}

TEST(ApplySettings, ReplacesAValueInPlaceKeepingEveryOtherByte) {
  const std::string yaml = "# comment\nrobot:\n  start: {x: 0.8, y: 0.9}\n  mass_kg: 9.0  # heavy\nname: t\n";
  const EditedScenario e = apply_settings(yaml, {{"robot.mass_kg", "12.5"}, {"robot.start.y", "1.25"}}, "t.yaml");
  EXPECT_TRUE(e.lines_preserved);
  EXPECT_EQ(e.yaml, "# comment\nrobot:\n  start: {x: 0.8, y: 1.25}\n  mass_kg: 12.5  # heavy\nname: t\n");
}

TEST(ApplySettings, AddsAMissingKeyByReEmitting) {
  const EditedScenario e = apply_settings("robot:\n  mass_kg: 9\n", {{"robot.odometry_error.wheel_sigma_per_sqrt_m", "0.01"}}, "t.yaml");
  EXPECT_FALSE(e.lines_preserved);
  EXPECT_EQ(e.added_keys, (std::vector<std::string>{"robot.odometry_error.wheel_sigma_per_sqrt_m"}));
  EXPECT_NE(e.yaml.find("wheel_sigma_per_sqrt_m: 0.01"), std::string::npos) << e.yaml;
  EXPECT_NE(e.yaml.find("mass_kg: 9"), std::string::npos) << e.yaml;
}

TEST(ApplySettings, AKeyThroughAValueOrPastAListIsAUsageErrorNamingIt) {
  const std::string yaml = "robot:\n  mass_kg: 9\nroute:\n  waypoints: [[1, 2], [3, 4]]\n";
  try {
    apply_settings(yaml, {{"robot.mass_kg.x", "1"}}, "t.yaml");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.mass_kg.x"), std::string::npos) << e.what();
  }
  EXPECT_THROW(apply_settings(yaml, {{"route.waypoints.5.0", "1"}}, "t.yaml"), UsageError);
  EXPECT_THROW(apply_settings(yaml, {{"route.waypoints.a", "1"}}, "t.yaml"), UsageError);
  EXPECT_EQ(apply_settings(yaml, {{"route.waypoints.1.0", "7"}}, "t.yaml").yaml,
            "robot:\n  mass_kg: 9\nroute:\n  waypoints: [[1, 2], [7, 4]]\n");
}

int line_of(const std::string& path, const std::string& needle) {
  std::ifstream in(path);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.find(needle) != std::string::npos) return n;
  return -1;
}

TEST(LoadVariant, AGeneratorSeedSweepGivesOneBuildingPerSeed) {
  std::set<double> starts;
  for (const std::string& seed : parse_vary("generator.seed=1..3").values) {
    const scenario::Scenario s = load_variant("scenarios/generated.yaml", {{"generator.seed", seed}}, {});
    EXPECT_EQ(s.name, "generated");
    starts.insert(s.robot.start.x * 1000 + s.robot.start.y);
  }
  EXPECT_EQ(starts.size(), 3u);
  // Other generator settings, absent from the file, are added to its section.
  const scenario::Scenario two = load_variant("scenarios/generated.yaml", {{"generator.rooms", "2"}}, {});
  EXPECT_EQ(two.walls.size(), 1u + 2u);
}

TEST(LoadVariant, ABadValueIsReportedAtItsLineInTheOriginalFile) {
  const std::string office = "scenarios/office.yaml";
  try {
    load_variant(office, {{"robot.wheel_base_m", "-1"}}, {});
    FAIL();
  } catch (const scenario::ScenarioError& e) {
    EXPECT_EQ(e.where().file, office);
    EXPECT_EQ(e.where().line, line_of(office, "wheel_base_m:")) << e.what();
  }
}

TEST(LoadVariant, AKeyTheSchemaDoesNotKnowIsAUsageErrorNamingTheKey) {
  try {
    load_variant("scenarios/office.yaml", {{"robot.wheel_bse_m", "0.3"}}, {});
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.wheel_bse_m"), std::string::npos) << e.what();
  }
  const scenario::Scenario s = load_variant("scenarios/office.yaml", {{"robot.wheel_base_m", "0.35"}}, {});
  EXPECT_DOUBLE_EQ(s.robot.wheel_base_m, 0.35);
}

}  // namespace
}  // namespace smartobj::sim::batch
