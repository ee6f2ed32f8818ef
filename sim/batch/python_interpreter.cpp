#include "sim/batch/python_interpreter.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace smartobj::sim::batch {

namespace {

bool executable_file(const std::string& p) {
  std::error_code ec;
  return std::filesystem::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

}  // namespace

PythonChoice choose_python(const char* smartobj_python, const char* path) {
  if (smartobj_python && *smartobj_python) {
    if (executable_file(smartobj_python)) return {smartobj_python, ""};
    return {"", std::string("SMARTOBJ_PYTHON=") + smartobj_python + " is not an executable file"};
  }
  // An empty PATH entry is the current folder, as for the shell.
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/python3";
    if (executable_file(candidate)) return {candidate, ""};
  }
  return {"", "no python3 on PATH and SMARTOBJ_PYTHON is not set"};
}

PythonChoice choose_python_from_environment() {
  return choose_python(std::getenv("SMARTOBJ_PYTHON"), std::getenv("PATH"));
}

}  // namespace smartobj::sim::batch
