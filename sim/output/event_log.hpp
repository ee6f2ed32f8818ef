#pragma once
// The run's event log (JSON Lines, sim/output/EVENTS.md): one object per event, "t" (seconds) and "type" first,
// then its fields in insertion order. Only the categories the scenario selects are logged, and a caller asks
// wants() before it builds an event's fields, so an event not logged costs a bit test. The lines go to a file
// as the run goes, through a buffer (the radio's packets alone are 40+ MB for a mission): an unnamed file
// (file_writer.hpp) outside the run directory, which does not exist yet; write_run() copies it in. A run that
// is killed leaves no event log behind.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/common/time.hpp"
#include "sim/output/file_writer.hpp"
#include "sim/scenario/event_selection.hpp"

namespace smartobj::sim::output {

class EventLog {
 public:
  EventLog() = default;  // logs nothing and has no file
  // Logs `selection` into an unnamed file in `folder` (made now, gzip-compressed if asked); nothing and no file
  // when the selection is empty.
  EventLog(scenario::EventSelection selection, scenario::EventCompression compression,
           const std::filesystem::path& folder);
  ~EventLog();
  EventLog(EventLog&& other) noexcept;
  EventLog& operator=(EventLog&& other) noexcept;

  bool wants(scenario::EventCategory category) const { return selection_.has(category); }
  // One line, unless `category` is not logged.
  void add(core::common::Time time, scenario::EventCategory category, std::string_view type,
           const nlohmann::ordered_json& fields = nlohmann::ordered_json::object());
  // Writes the last lines and closes the file: it is complete from then on. No add() after it.
  void finish();

  std::size_t size() const { return count_; }  // lines logged
  // Whether it has a file (a selection was logged), the name the file takes in a run directory, and, after
  // finish(), its bytes written to `path` (throws naming `path` when it cannot).
  bool has_file() const { return writer_ != nullptr; }
  std::string file_name() const;
  void copy_to(const std::filesystem::path& path) const;

 private:
  void flush();

  scenario::EventSelection selection_ = scenario::EventSelection::none();
  scenario::EventCompression compression_ = scenario::EventCompression::kNone;
  std::unique_ptr<FileWriter> writer_;
  std::string buffer_;
  std::size_t count_ = 0;
};

}  // namespace smartobj::sim::output
