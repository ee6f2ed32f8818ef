#pragma once
// A fresh folder for one test in one process, removed at the end: ctest runs tests side by side, and two
// build trees may run the same test at once, so a fixed /tmp path would be shared.
#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace smartobj::test {

class ScratchDir {
 public:
  ScratchDir()
      : path_(std::filesystem::temp_directory_path() /
              ("smartobj-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name()) +
               "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name() + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace smartobj::test
