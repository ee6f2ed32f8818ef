#pragma once
#include <string>

namespace smartobj::sim::cli {
// "smartobj X.Y.Z", from the CMake project version.
inline std::string program_version() { return std::string("smartobj ") + SMARTOBJ_VERSION; }
}  // namespace smartobj::sim::cli
