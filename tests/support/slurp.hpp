#pragma once
// A whole file as bytes (empty if it cannot be read): what the tests compare run outputs with.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace smartobj::test {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace smartobj::test
