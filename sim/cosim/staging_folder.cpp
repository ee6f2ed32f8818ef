#include "sim/cosim/staging_folder.hpp"

#include <unistd.h>

#include <atomic>
#include <string>

namespace smartobj::sim::cosim {

namespace fs = std::filesystem;

StagingFolder::~StagingFolder() {
  std::error_code ec;
  if (path_) fs::remove_all(*path_, ec);
}

const fs::path& StagingFolder::path() {
  if (!path_) {
    // Unique among the runs of this process (a batch runs several at once) and among processes.
    static std::atomic<int> counter{0};
    path_ = fs::temp_directory_path() / ("smartobj-staging-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(*path_);
    fs::create_directories(*path_);
  }
  return *path_;
}

}  // namespace smartobj::sim::cosim
