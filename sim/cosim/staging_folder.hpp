#pragma once
// A private temporary folder for files a run writes as it goes (camera frames, videos) before they are moved
// into the run directory; made on first use, removed with whatever is still in it.
#include <filesystem>
#include <optional>

namespace smartobj::sim::cosim {

class StagingFolder {
 public:
  StagingFolder() = default;
  ~StagingFolder();
  StagingFolder(const StagingFolder&) = delete;
  StagingFolder& operator=(const StagingFolder&) = delete;

  const std::filesystem::path& path();

 private:
  std::optional<std::filesystem::path> path_;
};

}  // namespace smartobj::sim::cosim
