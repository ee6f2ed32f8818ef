#pragma once
#include <string>

namespace smartobj::sim::cli {
// "smartobj X.Y.Z (git abcdef0)" from the CMake project version and the commit configured from, or
// "smartobj X.Y.Z" when not built from a git checkout. --version prints it and every run's scenario.yaml
// records it in its header.
inline std::string program_version() {
  const std::string commit = SMARTOBJ_GIT_COMMIT;
  return std::string("smartobj ") + SMARTOBJ_VERSION + (commit.empty() ? "" : " (git " + commit + ")");
}
}  // namespace smartobj::sim::cli
