#pragma once
// Something a scenario may sensibly hold but the model treats in a way its author may not expect (an object
// under a desk is inside the desk's solid block): the file loads, and `smartobj validate` prints it.
#include <string>

#include "sim/scenario/source_location.hpp"

namespace smartobj::sim::scenario {

struct ScenarioWarning {
  SourceLocation where;
  std::string message;
  // "file:line:column: warning: message", as a compiler prints it.
  std::string to_string() const { return where.to_string() + ": warning: " + message; }
};

}  // namespace smartobj::sim::scenario
