#pragma once
// Which Python draws a batch's plots: $SMARTOBJ_PYTHON when it is set (a path, or a name looked up on $PATH),
// else the first python3 on $PATH.
// A Python without matplotlib is only found out when the script runs (plots.cpp says so then).
#include <string>

namespace smartobj::sim::batch {

struct PythonChoice {
  std::string path;     // empty when none could be used
  std::string problem;  // why not, naming the variable or PATH
};

// From the two variables' values (either may be null): exposed for tests.
PythonChoice choose_python(const char* smartobj_python, const char* path);
PythonChoice choose_python_from_environment();

}  // namespace smartobj::sim::batch
