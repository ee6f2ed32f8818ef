#include "sim/output/event_log.hpp"

namespace smartobj::sim::output {

void EventLog::add(core::common::Time time, const std::string& type, nlohmann::ordered_json fields) {
  if (!enabled_) return;
  nlohmann::ordered_json line;
  line["t"] = time.seconds();
  line["type"] = type;
  for (auto& [key, value] : fields.items()) line[key] = std::move(value);
  text_ += line.dump();
  text_ += '\n';
  ++count_;
}

}  // namespace smartobj::sim::output
