// What an error says about the input: where it is (the file it is in, when a scenario is made of several), and
// the bad value itself, short enough to read.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "core/common/quoted_value.hpp"
#include "tests/support/load_error.hpp"
#include "tests/support/scratch_dir.hpp"

namespace smartobj::sim::scenario {
namespace {

using test::load_error;
using test::room_with;

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

TEST(QuotedValue, QuotesAShortValueWholeAndCutsALongOneOnACharacterBoundary) {
  EXPECT_EQ(core::common::quoted_value("wide"), "'wide'");
  const std::string ue = "\xC3\xBC";  // one two-byte character
  const std::string text = std::string(79, 'a') + ue + std::string(100, 'b');
  // The 80-byte budget ends inside the character: the excerpt stops before it, and gives the whole length.
  EXPECT_EQ(core::common::quoted_value(text), "'" + std::string(79, 'a') + "...' (181 bytes)");
}

TEST(ErrorMessages, AHugeBadValueIsEchoedCutShortWithItsLength) {
  const std::string error = load_error(room_with("run:\n  seed: " + std::string(5'000'000, 'x') + "\n"));
  EXPECT_LT(error.size(), 300u) << error.substr(0, 300);
  EXPECT_NE(error.find("test.yaml:8:9: error: run.seed: expected an integer"), std::string::npos) << error.substr(0, 300);
  EXPECT_NE(error.find("...' (5000000 bytes)"), std::string::npos) << error.substr(0, 300);
}

TEST(ErrorMessages, AMaterialWithoutANameIsAnErrorAtItsKey) {
  EXPECT_EQ(load_error("world:\n  bounds: {min: [0, 0], max: [6, 5]}\n  materials:\n    : {loss_db: 3}\n"
                       "robot:\n  start: {x: 1, y: 1}\n"),
            "test.yaml:4:5: error: world.materials: a material needs a name (its key), got nothing (null)");
}

TEST(ErrorMessages, APlaceOutsideTheBuildingSaysWhereTheBuildingEnds) {
  EXPECT_EQ(load_error("world:\n  bounds: {min: [0, 0], max: [10, 8]}\nrobot:\n  start: {x: 10.00001, y: 1}\n"),
            "test.yaml:4:10: error: robot.start: (10.00001, 1) is outside world.bounds (0, 0) .. (10, 8)");
}

TEST(ErrorMessages, ANumberJustOutsideItsRangePrintsExactly) {
  const std::string error = load_error(room_with("").replace(room_with("").find("robot:\n"), 7, "robot:\n  wheel_base_m: 2.0000001\n"));
  EXPECT_NE(error.find("robot.wheel_base_m: expected a number in [0.05, 2], got 2.0000001"), std::string::npos) << error;
}

TEST(ErrorMessages, AFaultTimePrintsExactlySoItsDistanceToTheLimitShows) {
  const std::string error = load_error(room_with(
      "objects:\n  - {name: lamp, mote_id: 3, pose: {x: 5, y: 4}, size_m: [0.2, 0.2], height_m: 0.3, texture: metal}\n"
      "run: {duration_s: 100000}\n"
      "faults:\n  - {kind: mote_off, at_s: 100000.5, mote: lamp}\n"));
  EXPECT_NE(error.find("at_s: 100000.5 s is not before the run's end (run.duration_s 100000 s)"), std::string::npos)
      << error;
}

TEST(ErrorMessages, TheKeysASectionTakesAreListedOnceEach) {
  const std::string error = load_error(room_with("").replace(room_with("").find("robot:\n"), 7, "robot:\n  trunk: 1\n"));
  EXPECT_NE(error.find("expected one of: start wheel_base_m"), std::string::npos) << error;
}

// A scenario built on another (`base:`): an error in a node the base file gave names the base file at its line,
// however deep the chain; an error in the file's own nodes names the file.
class BaseFileErrors : public ::testing::Test {
 protected:
  test::ScratchDir dir;
  void SetUp() override {
    std::filesystem::create_directories(dir.path() / "parts");
    write(dir / "parts/room.yaml",
          "world:\n  bounds: {min: [0, 0], max: [6, 5]}\nrobot:\n  start: {x: 1, y: 1, tilt: 2}\n");
    write(dir / "parts/middle.yaml", "base: room.yaml\nrun: {duration_s: 30}\n");
    write(dir / "parts/extra_key.yaml",
          "world:\n  bounds: {min: [0, 0], max: [6, 5]}\nrobot:\n  start: {x: 1, y: 1}\nweather: sunny\n");
  }
  std::string error_of(const std::string& text) {
    write(dir / "child.yaml", text);
    try {
      load_scenario(dir / "child.yaml");
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(BaseFileErrors, AnErrorInTheBaseNamesTheBaseFileAndItsLine) {
  const std::string error = error_of("base: parts/room.yaml\nname: child\n");
  EXPECT_NE(error.find("parts/room.yaml:4:23: error: robot.start: unknown key 'tilt'"), std::string::npos) << error;
  EXPECT_EQ(error.find("child.yaml"), std::string::npos) << error;
}

TEST_F(BaseFileErrors, AnErrorTwoBasesDownNamesTheFileItIsIn) {
  const std::string error = error_of("base: parts/middle.yaml\n");
  EXPECT_NE(error.find("parts/room.yaml:4:23: error: robot.start: unknown key 'tilt'"), std::string::npos) << error;
}

TEST_F(BaseFileErrors, AnUnknownSectionOfTheBaseIsLocatedInTheBase) {
  const std::string error = error_of("base: parts/extra_key.yaml\n");
  EXPECT_NE(error.find("parts/extra_key.yaml:5:1: error: scenario: unknown key 'weather'"), std::string::npos) << error;
}

TEST_F(BaseFileErrors, AnErrorInTheFilesOwnKeysNamesTheFile) {
  const std::string error = error_of("base: parts/extra_key.yaml\nweather: rainy\n");
  EXPECT_NE(error.find("child.yaml:2:1: error: scenario: unknown key 'weather'"), std::string::npos) << error;
  const std::string own = error_of("base: parts/room.yaml\nrobot:\n  start: {x: 1, y: 1, yaw: 0}\n");
  EXPECT_NE(own.find("child.yaml:3:23: error: robot.start: unknown key 'yaw'"), std::string::npos) << own;
}

}  // namespace
}  // namespace smartobj::sim::scenario
