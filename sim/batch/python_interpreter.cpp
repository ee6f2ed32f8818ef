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

// The first executable NAME in the folders of `path`; an empty entry is the current folder, as for the shell.
std::string on_path(const std::string& name, const char* path) {
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + name;
    if (executable_file(candidate)) return candidate;
  }
  return "";
}

}  // namespace

PythonChoice choose_python(const char* smartobj_python, const char* path) {
  if (smartobj_python && *smartobj_python) {
    // A bare name (python3.11) is looked up on PATH, as the shell would.
    const std::string chosen = std::string(smartobj_python).find('/') == std::string::npos
                                   ? on_path(smartobj_python, path)
                                   : std::string(smartobj_python);
    if (!chosen.empty() && executable_file(chosen)) return {chosen, ""};
    return {"", std::string("SMARTOBJ_PYTHON=") + smartobj_python + " is not an executable file"};
  }
  if (std::string found = on_path("python3", path); !found.empty()) return {found, ""};
  return {"", "no python3 on PATH and SMARTOBJ_PYTHON is not set"};
}

PythonChoice choose_python_from_environment() {
  return choose_python(std::getenv("SMARTOBJ_PYTHON"), std::getenv("PATH"));
}

}  // namespace smartobj::sim::batch
