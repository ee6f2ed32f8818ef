#pragma once
// A fresh folder for one test in one process, removed at the end: ctest runs tests side by side, and two
// build trees may run the same test at once, so a fixed /tmp path would be shared.
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include <gtest/gtest.h>

namespace smartobj::test {

// A path in the temporary folder that is this process's own: `name` with the process id before its
// extension (smartobj-x.png -> smartobj-x-1234.png). Whatever is there is removed when the process exits,
// so a test that stops at a failed assertion leaves nothing behind either.
inline std::filesystem::path temp_path(const std::string& name) {
  struct RemovedAtExit {
    std::vector<std::filesystem::path> paths;
    ~RemovedAtExit() {
      std::error_code ignored;
      for (const auto& p : paths) std::filesystem::remove_all(p, ignored);
    }
  };
  static RemovedAtExit owned;
  const std::filesystem::path name_path(name);
  const std::filesystem::path p = std::filesystem::temp_directory_path() /
                                  (name_path.stem().string() + "-" + std::to_string(::getpid()) +
                                   name_path.extension().string());
  owned.paths.push_back(p);
  return p;
}

class ScratchDir {
 public:
  ScratchDir()
      : path_(temp_path("smartobj-" +
                        std::string(::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name()) + "-" +
                        ::testing::UnitTest::GetInstance()->current_test_info()->name())) {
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
