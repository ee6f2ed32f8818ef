// The docs' key tables are the code's field lists: scenarios/README.md and core/slam/REPLAY_FORMAT.md hold
// exactly what `smartobj schema` generates, and every key's "declared in" header exists and names it.
#include "sim/scenario/schema_doc.hpp"

#include "sim/scenario/load_scenario.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace smartobj::sim::scenario {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SchemaDoc, TheScenarioReadmeHoldsTheGeneratedKeyTables) {
  EXPECT_EQ(generated_block(read("scenarios/README.md")), scenario_keys_markdown())
      << "scenarios/README.md is out of date: run `build/release/sim/cli/smartobj schema --update`";
}

TEST(SchemaDoc, TheReplayFormatHoldsTheGeneratedMetaKeys) {
  EXPECT_EQ(generated_block(read("core/slam/REPLAY_FORMAT.md")), replay_meta_keys_markdown())
      << "core/slam/REPLAY_FORMAT.md is out of date: run `build/release/sim/cli/smartobj schema --update`";
}

// One hop from the README: the header a key links to declares it (its field list names the key).
TEST(SchemaDoc, EveryKeyLinksToTheHeaderThatDeclaresIt) {
  const std::string table = scenario_keys_markdown();
  const std::regex row(R"(\| `[a-z_.]*?([a-z_]+)` \|.*\[([a-z_/]+\.hpp)\]\(\.\./)");
  int rows = 0;
  for (auto it = std::sregex_iterator(table.begin(), table.end(), row); it != std::sregex_iterator(); ++it) {
    ++rows;
    const std::string key = (*it)[1], header = (*it)[2];
    ASSERT_TRUE(std::filesystem::is_regular_file(header)) << header;
    EXPECT_NE(read(header).find("\"" + key + "\""), std::string::npos) << key << " is not named in " << header;
  }
  EXPECT_GT(rows, 60);
}

// The README's example scenario is a valid scenario (its one user image swapped for a built-in texture).
TEST(SchemaDoc, TheReadmeExampleScenarioLoads) {
  const std::string readme = read("scenarios/README.md");
  const auto begin = readme.find("```yaml\n"), end = readme.find("```", begin + 8);
  ASSERT_NE(begin, std::string::npos);
  std::string yaml = readme.substr(begin + 8, end - begin - 8);
  const std::string photo = "texture_file: my_photo.png";
  ASSERT_NE(yaml.find(photo), std::string::npos);
  yaml.replace(yaml.find(photo), photo.size(), "texture: wood");
  EXPECT_NO_THROW((void)load_scenario_from_string(yaml, "scenarios/README.md"));
}

TEST(SchemaDoc, ABlockIsReplacedBetweenItsMarkersOnly) {
  const std::string doc = std::string("a\n") + kGeneratedBegin + "old" + kGeneratedEnd + "\nb\n";
  EXPECT_EQ(replace_generated_block(doc, "new"), std::string("a\n") + kGeneratedBegin + "new" + kGeneratedEnd + "\nb\n");
  EXPECT_THROW(replace_generated_block("no markers", "x"), std::runtime_error);
}

}  // namespace
}  // namespace smartobj::sim::scenario
