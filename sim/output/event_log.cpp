#include "sim/output/event_log.hpp"

#include <cassert>
#include <utility>

namespace smartobj::sim::output {

namespace {
// Big enough that the file is written in a few dozen pieces for a mission's 50 MB, small beside a run's memory.
constexpr std::size_t kBufferBytes = 1 << 20;
}  // namespace

EventLog::EventLog(scenario::EventSelection selection, scenario::EventCompression compression,
                   const std::filesystem::path& folder)
    : selection_(selection), compression_(compression) {
  if (selection_.empty()) return;
  writer_ = std::make_unique<FileWriter>(folder, "the event log", compression);
  buffer_.reserve(kBufferBytes + 4096);
}

EventLog::~EventLog() = default;
EventLog::EventLog(EventLog&& other) noexcept = default;
EventLog& EventLog::operator=(EventLog&& other) noexcept = default;

void EventLog::add(core::common::Time time, scenario::EventCategory category, std::string_view type,
                   const nlohmann::ordered_json& fields) {
  if (!wants(category)) return;
  assert(writer_ && !writer_->closed() && "add() after finish()");
  assert(fields.is_object() && !fields.contains("t") && !fields.contains("type"));
  buffer_ += "{\"t\":";
  buffer_ += nlohmann::ordered_json(time.seconds()).dump();
  buffer_ += ",\"type\":\"";
  buffer_ += type;  // the types are identifiers of this program's own: nothing to escape
  buffer_ += '"';
  if (!fields.empty()) {
    const std::string rest = fields.dump();
    buffer_ += ',';
    buffer_.append(rest, 1, std::string::npos);  // without its '{'
  } else {
    buffer_ += '}';
  }
  buffer_ += '\n';
  ++count_;
  if (buffer_.size() >= kBufferBytes) flush();
}

void EventLog::flush() {
  writer_->write(buffer_);
  buffer_.clear();
}

void EventLog::finish() {
  if (!writer_ || writer_->closed()) return;
  flush();
  writer_->close();
}

void EventLog::copy_to(const std::filesystem::path& path) const {
  assert(writer_ && writer_->closed() && "copy_to() before finish()");
  writer_->copy_to(path);
}

std::string EventLog::file_name() const {
  return compression_ == scenario::EventCompression::kGzip ? "events.jsonl.gz" : "events.jsonl";
}

}  // namespace smartobj::sim::output
