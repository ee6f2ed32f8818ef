// `smartobj validate` refuses what `smartobj run` would fail on, with the same message and its location, and
// prints the warnings of a scenario that loads.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/run_smartobj.hpp"
#include "tests/support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;

using smartobj::test::Result;
using smartobj::test::smartobj;

// A room whose one object wears `texture_file`, in a fresh folder with a text file and an empty file named .png.
class TextureFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ofstream(dir_ / "text.png") << "not an image\n";
    std::ofstream(dir_ / "empty.png");
  }

  std::string scenario(const std::string& texture_file) {
    const fs::path path = dir_ / "room.yaml";
    std::ofstream(path) << "world:\n  bounds: {min: [0, 0], max: [6, 5]}\nrobot:\n  start: {x: 1, y: 1}\nobjects:\n"
                           "  - {name: a, pose: {x: 2, y: 4}, size_m: [0.2, 0.2], height_m: 0.3, texture_file: "
                        << texture_file << "}\nmission: {}\n";
    return path.string();
  }
  // What validate prints, checked to be what run prints too (and both exit 2, the scenario's fault).
  std::string validate_and_run_agree(const std::string& path) {
    const Result v = smartobj("validate " + path);
    const Result r = smartobj("run " + path + " --duration 5 --out " + (dir_ / "run").string());
    EXPECT_EQ(v.exit_code, 2) << v.output;
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_EQ(r.output, v.output);
    EXPECT_FALSE(fs::exists(dir_ / "run"));
    return v.output;
  }

  // One folder per test and process: ctest runs the tests of this file side by side.
  const smartobj::test::ScratchDir scratch_;
  const fs::path dir_ = scratch_.path();
};

TEST_F(TextureFiles, ATextFileNamedPngIsNotAnImage) {
  const std::string path = scenario("text.png");
  EXPECT_EQ(validate_and_run_agree(path), path + ":6:70: error: objects[0].texture_file: 'text.png' is not an image the "
                                                 "camera can decode (PNG, JPEG, ...) (looked at " +
                                              (dir_ / "text.png").string() + ")\n");
}

TEST_F(TextureFiles, AnEmptyFileIsEmpty) {
  const std::string path = scenario("empty.png");
  EXPECT_EQ(validate_and_run_agree(path),
            path + ":6:70: error: objects[0].texture_file: 'empty.png' is empty (looked at " + (dir_ / "empty.png").string() + ")\n");
}

TEST_F(TextureFiles, ASystemFileIsNotAnImage) {
  const std::string path = scenario("/etc/passwd");
  EXPECT_EQ(validate_and_run_agree(path),
            path + ":6:70: error: objects[0].texture_file: '/etc/passwd' is not an image the camera can decode (PNG, JPEG, ...)\n");
}

TEST_F(TextureFiles, AMissingFileIsNotFound) {
  const std::string path = scenario("no_such.png");
  EXPECT_EQ(validate_and_run_agree(path), path + ":6:70: error: objects[0].texture_file: file not found: 'no_such.png' "
                                                 "(looked for " + (dir_ / "no_such.png").string() + ")\n");
}

TEST(Validate, PrintsTheWarningsOfAScenarioThatLoads) {
  const Result r = smartobj("validate scenarios/office.yaml");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("scenarios/office.yaml:54:5: warning: objects[21] 'toolbox': stands under the top of "
                          "world.furniture[6] 'ne_desk', which is a solid block: the camera cannot see it nor the robot "
                          "reach it\n"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("14 waypoints, 1 warning)\n"), std::string::npos) << r.output;
}

}  // namespace
