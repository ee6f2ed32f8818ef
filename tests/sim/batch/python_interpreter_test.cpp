#include "sim/batch/python_interpreter.hpp"
#include "tests/support/scratch_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace smartobj::sim::batch {
namespace {

namespace fs = std::filesystem;

// A folder holding an executable `python3` and a non-executable one in another folder.
struct Pythons {
  // One folder per test: ctest runs the tests of this file as parallel processes.
  fs::path root = smartobj::test::temp_path(std::string("smartobj-python-choice-") +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::path good = root / "bin", plain = root / "plain", empty = root / "empty";
  Pythons() {
    fs::remove_all(root);
    for (const fs::path& d : {good, plain, empty}) fs::create_directories(d);
    for (const fs::path& d : {good, plain}) std::ofstream(d / "python3") << "#!/bin/sh\n";
    fs::permissions(good / "python3", fs::perms::owner_all);
    fs::permissions(plain / "python3", fs::perms::owner_read | fs::perms::owner_write);
  }
  ~Pythons() { fs::remove_all(root); }
};

TEST(PythonChoice, SmartobjPythonWinsOverPath) {
  const Pythons p;
  const std::string chosen = (p.good / "python3").string();
  const PythonChoice c = choose_python(chosen.c_str(), p.empty.c_str());
  EXPECT_EQ(c.path, chosen);
  EXPECT_EQ(c.problem, "");
}

TEST(PythonChoice, ABareSmartobjPythonNameIsLookedUpOnPath) {
  const Pythons p;
  const std::string path = p.plain.string() + ":" + p.good.string();
  EXPECT_EQ(choose_python("python3", path.c_str()).path, (p.good / "python3").string());
  EXPECT_EQ(choose_python("python9", path.c_str()).problem, "SMARTOBJ_PYTHON=python9 is not found on PATH");
}

TEST(PythonChoice, ASmartobjPythonThatIsNotExecutableIsNamedNotSkipped) {
  const Pythons p;
  const std::string not_executable = (p.plain / "python3").string();
  const std::string path = p.good.string();
  const PythonChoice c = choose_python(not_executable.c_str(), path.c_str());
  EXPECT_EQ(c.path, "");
  EXPECT_EQ(c.problem, "SMARTOBJ_PYTHON=" + not_executable + " is not an executable file");
  EXPECT_EQ(choose_python("/no/such/python", path.c_str()).path, "");
}

TEST(PythonChoice, WithoutSmartobjPythonTheFirstExecutablePython3OnPath) {
  const Pythons p;
  const std::string path = p.empty.string() + ":" + p.plain.string() + ":" + p.good.string();
  EXPECT_EQ(choose_python(nullptr, path.c_str()).path, (p.good / "python3").string());
  EXPECT_EQ(choose_python("", path.c_str()).path, (p.good / "python3").string());  // set but empty: unset
}

TEST(PythonChoice, WithoutSmartobjPythonTheFirstPython3OnPathThatCanDrawElseTheFirst) {
  const Pythons p;
  const fs::path second = p.root / "second";
  fs::create_directories(second);
  std::ofstream(second / "python3") << "#!/bin/sh\n";
  fs::permissions(second / "python3", fs::perms::owner_all);
  const std::string path = p.good.string() + ":" + second.string();
  const auto only_second = [&](const std::string& python) { return python == (second / "python3").string(); };
  EXPECT_EQ(choose_python(nullptr, path.c_str(), only_second).path, (second / "python3").string());
  const auto none = [](const std::string&) { return false; };
  EXPECT_EQ(choose_python(nullptr, path.c_str(), none).path, (p.good / "python3").string());
  // SMARTOBJ_PYTHON is taken as given, whether or not it can draw.
  const std::string chosen = (p.good / "python3").string();
  EXPECT_EQ(choose_python(chosen.c_str(), path.c_str(), none).path, chosen);
}

TEST(PythonChoice, ImportsMatplotlibRunsThePython) {
  const Pythons p;
  // A stand-in that exits 0 for any arguments, and one that exits 1.
  std::ofstream(p.good / "python3") << "#!/bin/sh\nexit 0\n";
  const fs::path failing = p.root / "failing";
  std::ofstream(failing) << "#!/bin/sh\nexit 1\n";
  fs::permissions(failing, fs::perms::owner_all);
  EXPECT_TRUE(imports_matplotlib((p.good / "python3").string()));
  EXPECT_FALSE(imports_matplotlib(failing.string()));
  EXPECT_FALSE(imports_matplotlib((p.root / "no-such-python").string()));
}

TEST(PythonChoice, NeitherSaysSo) {
  const Pythons p;
  const std::string path = p.empty.string() + ":" + p.plain.string();
  const PythonChoice c = choose_python(nullptr, path.c_str());
  EXPECT_EQ(c.path, "");
  EXPECT_EQ(c.problem, "no python3 on PATH and SMARTOBJ_PYTHON is not set");
  EXPECT_EQ(choose_python(nullptr, nullptr).path, "");
}

}  // namespace
}  // namespace smartobj::sim::batch
