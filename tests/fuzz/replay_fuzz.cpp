// libFuzzer target: any text as a replay log, through everything `smartobj replay` does before the filter runs
// (read_replay_log_text, apply_replay_meta, complete_replay_config, describe_assumptions).
// Properties checked (abort = finding): only ReplayLogError or CalibrationError (messages for the user) escape;
// a log that reads writes back and reads again to the same records (REPLAY_FORMAT.md: write -> read is
// bit-exact); a log whose meta applies yields a configuration whose box is finite and ordered.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "core/ranging/calibration_table.hpp"
#include "core/slam/replay_assumptions.hpp"
#include "core/slam/replay_log.hpp"
#include "core/slam/replay_meta.hpp"

namespace slam = smartobj::core::slam;

namespace {

void fail(const char* what, const std::string& text) {
  std::fprintf(stderr, "%s\n%s\n", what, text.c_str());
  std::abort();
}

std::string written(const slam::ReplayLog& log) {
  std::ostringstream out;
  slam::write_replay_log(out, log);
  return out.str();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  slam::ReplayLog log;
  try {
    log = slam::read_replay_log_text(text, "fuzz.csv");
  } catch (const slam::ReplayLogError&) {
    return 0;
  }
  const std::string first = written(log);
  try {
    const slam::ReplayLog again = slam::read_replay_log_text(first, "fuzz.csv");
    if (written(again) != first) fail("write -> read -> write changed the log", first);
    if (again.events.size() != log.events.size() || again.meta.size() != log.meta.size())
      fail("write -> read lost records", first);
  } catch (const slam::ReplayLogError& e) {
    fail(e.what(), first);
  }
  try {
    slam::RangeOnlySlamConfig config;
    slam::apply_replay_meta(log, config);
    const slam::ReplayAssumptions assumed = slam::complete_replay_config(log, config);
    const auto& b = config.bounds;
    if (!(std::isfinite(b.min_x) && std::isfinite(b.min_y) && std::isfinite(b.max_x) && std::isfinite(b.max_y)) ||
        !(b.min_x < b.max_x && b.min_y < b.max_y))
      fail("the filter's box is not a finite, ordered box", text);
    (void)slam::describe_assumptions(assumed, config);
  } catch (const slam::ReplayLogError&) {
  } catch (const smartobj::core::ranging::CalibrationError&) {
  }
  return 0;
}
