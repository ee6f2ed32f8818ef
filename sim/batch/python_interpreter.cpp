#include "sim/batch/python_interpreter.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <vector>

namespace smartobj::sim::batch {

namespace {

bool executable_file(const std::string& p) {
  std::error_code ec;
  return std::filesystem::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

// Every executable NAME in the folders of `path`, in order; an empty entry is the current folder, as for the shell.
std::vector<std::string> all_on_path(const std::string& name, const char* path) {
  std::vector<std::string> found;
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + name;
    if (executable_file(candidate)) found.push_back(candidate);
  }
  return found;
}

std::string on_path(const std::string& name, const char* path) {
  const auto found = all_on_path(name, path);
  return found.empty() ? "" : found.front();
}

}  // namespace

PythonChoice choose_python(const char* smartobj_python, const char* path, const PythonCheck& can_draw) {
  if (smartobj_python && *smartobj_python) {
    // A bare name (python3.11) is looked up on PATH, as the shell would.
    const bool bare = std::string(smartobj_python).find('/') == std::string::npos;
    const std::string chosen = bare ? on_path(smartobj_python, path) : std::string(smartobj_python);
    if (!chosen.empty() && executable_file(chosen)) return {chosen, ""};
    return {"", std::string("SMARTOBJ_PYTHON=") + smartobj_python +
                    (bare ? " is not found on PATH" : " is not an executable file")};
  }
  const std::vector<std::string> found = all_on_path("python3", path);
  for (const std::string& python : found)
    if (can_draw(python)) return {python, ""};
  if (!found.empty()) return {found.front(), ""};
  return {"", "no python3 on PATH and SMARTOBJ_PYTHON is not set"};
}

bool imports_matplotlib(const std::string& python) {
  const pid_t pid = ::fork();
  if (pid < 0) return false;
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) {
      ::dup2(null, STDOUT_FILENO);
      ::dup2(null, STDERR_FILENO);
    }
    ::execl(python.c_str(), python.c_str(), "-c", "import matplotlib", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return false;
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

PythonChoice choose_python_from_environment() {
  return choose_python(std::getenv("SMARTOBJ_PYTHON"), std::getenv("PATH"), imports_matplotlib);
}

}  // namespace smartobj::sim::batch
