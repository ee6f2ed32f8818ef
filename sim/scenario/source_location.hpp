#pragma once
#include <string>

namespace smartobj::sim::scenario {

// Where a value came from, so errors found after parsing (a duplicate id, a waypoint in a wall) can
// still point at file:line:column. Lines and columns are 1-based.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  // "file:line:column", or just "file" when the problem is the file itself (line 0).
  std::string to_string() const {
    return line == 0 ? file : file + ":" + std::to_string(line) + ":" + std::to_string(column);
  }
};

}  // namespace smartobj::sim::scenario
