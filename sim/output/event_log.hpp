#pragma once
// The run's event log (JSON Lines): one object per event, fields in insertion order, time first.
#include <string>

#include <nlohmann/json.hpp>

#include "core/common/time.hpp"

namespace smartobj::sim::output {

class EventLog {
 public:
  explicit EventLog(bool enabled = true) : enabled_(enabled) {}
  // `fields` is an object; "t" (seconds) and "type" are put first.
  void add(core::common::Time time, const std::string& type, nlohmann::ordered_json fields = nlohmann::ordered_json::object());
  bool enabled() const { return enabled_; }
  std::size_t size() const { return count_; }
  const std::string& text() const { return text_; }

 private:
  bool enabled_;
  std::size_t count_ = 0;
  std::string text_;
};

}  // namespace smartobj::sim::output
