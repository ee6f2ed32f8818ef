#pragma once
// The program's exit codes, documented in the README.
namespace smartobj::sim::cli {
inline constexpr int kExitOk = 0;
inline constexpr int kExitUsage = 1;     // bad flags or arguments
inline constexpr int kExitScenario = 2;  // a scenario (or other input file) is invalid
inline constexpr int kExitRun = 3;       // the run failed (I/O error, internal error)
}  // namespace smartobj::sim::cli
