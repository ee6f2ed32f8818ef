#pragma once
// Runs the built smartobj program (SMARTOBJ_BUILD_DIR, else build/release) with arguments, as a user would:
// what the command-line tests check is its exit code and what it printed.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace smartobj::test {

struct Result {
  int exit_code;
  std::string output;  // stdout and stderr together
};

inline std::string smartobj_exe() {
  const char* build = std::getenv("SMARTOBJ_BUILD_DIR");
  return std::string(build ? build : "build/release") + "/sim/cli/smartobj";
}

inline Result smartobj(const std::string& args) {
  FILE* pipe = ::popen((smartobj_exe() + " " + args + " 2>&1").c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int status = ::pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace smartobj::test
