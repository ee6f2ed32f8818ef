#pragma once
// Which Python draws a batch's plots: $SMARTOBJ_PYTHON when it is set (a path, or a name looked up on $PATH),
// else the first python3 on $PATH that has matplotlib (a pyenv or venv python3 often lacks it while Debian's
// /usr/bin/python3 has python3-matplotlib), else the first python3 on $PATH, whose failure plots.cpp reports.
#include <functional>
#include <string>

namespace smartobj::sim::batch {

struct PythonChoice {
  std::string path;     // empty when none could be used
  std::string problem;  // why not, naming the variable or PATH
};

// Can this Python draw (does it import matplotlib)?
using PythonCheck = std::function<bool(const std::string& python)>;
bool imports_matplotlib(const std::string& python);

// From the two variables' values (either may be null): exposed for tests.
PythonChoice choose_python(const char* smartobj_python, const char* path,
                           const PythonCheck& can_draw = [](const std::string&) { return true; });
PythonChoice choose_python_from_environment();

}  // namespace smartobj::sim::batch
