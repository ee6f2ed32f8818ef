#pragma once
// The scenario files of scenarios/ (run from the project root, as the tests are), sorted: the family every
// scenario test walks.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace smartobj::test {

inline std::vector<std::string> scenario_files() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator("scenarios"))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace smartobj::test
