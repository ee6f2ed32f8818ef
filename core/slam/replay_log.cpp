#include "core/slam/replay_log.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <ostream>
#include <sstream>
#include <string_view>
#include <type_traits>

#include "core/common/quoted_value.hpp"

namespace smartobj::core::slam {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split_fields(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const auto c = s.find(',', start);
    out.push_back(trim(s.substr(start, c == std::string_view::npos ? std::string_view::npos : c - start)));
    if (c == std::string_view::npos) break;
    start = c + 1;
  }
  return out;
}

class LineParser {
 public:
  LineParser(const std::string& source, std::size_t line) : source_(source), line_(line) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw ReplayLogError(source_ + ":" + std::to_string(line_) + ": " + what);
  }
  double number(std::string_view f, const char* name) const {
    double v = 0.0;
    const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
    if (f.empty() || r.ec != std::errc() || r.ptr != f.data() + f.size() || !std::isfinite(v))
      fail(std::string("expected ") + name + " as a finite number, got " + core::common::quoted_value(f));
    return v;
  }
  std::int64_t integer(std::string_view f, const char* name) const {
    std::int64_t v = 0;
    const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
    if (f.empty() || r.ec != std::errc() || r.ptr != f.data() + f.size())
      fail(std::string("expected ") + name + " as an integer, got " + core::common::quoted_value(f));
    return v;
  }
  std::uint16_t mote_id(std::string_view f) const {
    const auto v = integer(f, "mote_id");
    if (v < 0 || v > 0xFFFF) fail("expected mote_id in 0..65535, got " + core::common::quoted_value(f));
    return static_cast<std::uint16_t>(v);
  }
  common::Time time(std::string_view f) const { return common::Time::ns(integer(f, "time_ns")); }
  void arity(const std::vector<std::string_view>& f, std::size_t n, const char* layout) const {
    if (f.size() != n)
      fail("expected " + std::to_string(n) + " fields '" + layout + "', got " + std::to_string(f.size()));
  }

 private:
  const std::string& source_;
  std::size_t line_;
};

std::string fmt(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace

const std::string* ReplayLog::find_meta(const std::string& key) const {
  for (const auto& row : meta)
    if (row.key == key) return &row.value;
  return nullptr;
}

common::Time event_time(const ReplayEvent& e) {
  return std::visit([](const auto& x) { return x.time; }, e);
}

ReplayLog read_replay_log_text(const std::string& text, const std::string& source_name) {
  ReplayLog log;
  log.source = source_name;
  std::istringstream in(text);
  std::string raw;
  std::size_t line_no = 0;
  bool header = false;
  common::Time last = common::Time::ns(std::numeric_limits<std::int64_t>::min());
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string_view line = trim(raw);
    if (line.empty() || line.front() == '#') continue;
    const LineParser p(source_name, line_no);
    const auto f = split_fields(line);
    if (!header) {
      if (f.size() != 2 || f[0] != "smartobj-replay")
        p.fail("expected header 'smartobj-replay," + std::to_string(kReplayFormatVersion) + "'");
      const auto version = p.integer(f[1], "format version");
      if (version < kOldestReplayFormatVersion || version > kReplayFormatVersion)
        p.fail("unsupported format version '" + std::string(f[1]) + "', this reader knows " +
               std::to_string(kOldestReplayFormatVersion) + " to " + std::to_string(kReplayFormatVersion));
      log.version = static_cast<int>(version);
      header = true;
      continue;
    }
    const std::string_view kind = f[0];
    auto check_order = [&](common::Time t) {
      if (t < last) p.fail("expected time_ns >= previous event's (" + std::to_string(last.count_ns()) + ")");
      last = t;
    };
    if (kind == "odom") {
      p.arity(f, 4, "odom,time_ns,delta_distance_m,delta_theta_rad");
      ports::OdometryIncrement u{p.time(f[1]), p.number(f[2], "delta_distance_m"), p.number(f[3], "delta_theta_rad")};
      check_order(u.time);
      log.events.emplace_back(u);
    } else if (kind == "rssi") {
      p.arity(f, 4, "rssi,time_ns,mote_id,rssi_dbm");
      RangeObservation o{p.time(f[1]), p.mote_id(f[2]), p.number(f[3], "rssi_dbm")};
      check_order(o.time);
      log.events.emplace_back(o);
    } else if (kind == "range") {
      p.arity(f, 4, "range,time_ns,mote_id,range_m");
      RangeRecord r{p.time(f[1]), p.mote_id(f[2]), p.number(f[3], "range_m")};
      if (!(r.range_m > 0.0)) p.fail("expected range_m > 0, got " + core::common::quoted_value(f[3]));
      check_order(r.time);
      log.events.emplace_back(r);
    } else if (kind == "camera_fix") {
      p.arity(f, 7, "camera_fix,time_ns,mote_id,range_m,bearing_rad,sigma_range_m,sigma_bearing_rad");
      CameraFix c{p.time(f[1]), p.mote_id(f[2]), p.number(f[3], "range_m"), p.number(f[4], "bearing_rad"),
                  p.number(f[5], "sigma_range_m"), p.number(f[6], "sigma_bearing_rad")};
      if (!(c.range_m > 0.0)) p.fail("expected range_m > 0, got " + core::common::quoted_value(f[3]));
      if (!(c.sigma_range_m > 0.0) || !(c.sigma_bearing_rad > 0.0)) p.fail("expected sigmas > 0");
      check_order(c.time);
      log.events.emplace_back(c);
    } else if (kind == "heading_fix") {
      p.arity(f, 4, "heading_fix,time_ns,heading_rad,sigma_rad");
      HeadingFix h{p.time(f[1]), p.number(f[2], "heading_rad"), p.number(f[3], "sigma_rad")};
      if (!(h.sigma_rad > 0.0)) p.fail("expected sigma_rad > 0, got " + core::common::quoted_value(f[3]));
      check_order(h.time);
      log.events.emplace_back(h);
    } else if (kind == "exclusion") {
      p.arity(f, 6, "exclusion,time_ns,mote_id,x_m,y_m,radius_m");
      MoteExclusion x{p.time(f[1]), p.mote_id(f[2]), p.number(f[3], "x_m"), p.number(f[4], "y_m"),
                      p.number(f[5], "radius_m")};
      if (!(x.radius_m > 0.0)) p.fail("expected radius_m > 0, got " + core::common::quoted_value(f[5]));
      check_order(x.time);
      log.events.emplace_back(x);
    } else if (kind == "truth_pose") {
      p.arity(f, 5, "truth_pose,time_ns,x_m,y_m,theta_rad");
      log.truth_poses.push_back({p.time(f[1]), {p.number(f[2], "x_m"), p.number(f[3], "y_m"), p.number(f[4], "theta_rad")}});
    } else if (kind == "truth_mote") {
      p.arity(f, 4, "truth_mote,mote_id,x_m,y_m");
      const auto id = p.mote_id(f[1]);
      if (log.truth_motes.count(id) != 0) p.fail("duplicate truth_mote for mote " + std::to_string(id));
      log.truth_motes[id] = {p.number(f[2], "x_m"), p.number(f[3], "y_m")};
    } else if (kind == "meta") {
      if (f.size() < 3 || f[1].empty()) p.fail("expected 'meta,key,value'");
      // The value is the rest of the line after "meta,key," (it may hold commas).
      const auto first = line.find(',');
      const auto second = line.find(',', first + 1);
      log.meta.push_back({std::string(f[1]), std::string(trim(line.substr(second + 1))), line_no});
    } else {
      p.fail("expected a record kind (odom, rssi, range, camera_fix, heading_fix, exclusion, truth_pose, truth_mote, meta), got " + core::common::quoted_value(kind));
    }
  }
  if (!header) throw ReplayLogError(source_name + ":" + std::to_string(line_no) + ": expected header 'smartobj-replay," + std::to_string(kReplayFormatVersion) + "', file is empty");
  return log;
}

ReplayLog read_replay_log_file(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw ReplayLogError(path + ":0: cannot open replay log");
  std::ostringstream ss;
  ss << f.rdbuf();
  return read_replay_log_text(ss.str(), path);
}

void write_replay_log(std::ostream& out, const ReplayLog& log) {
  out << "smartobj-replay," << kReplayFormatVersion << "\n";
  for (const auto& row : log.meta) out << "meta," << row.key << "," << row.value << "\n";
  for (const auto& [id, p] : log.truth_motes) out << "truth_mote," << id << "," << fmt(p.x) << "," << fmt(p.y) << "\n";
  // Truth poses are interleaved with the events by time so the file reads as a chronicle.
  std::size_t t = 0;
  auto flush_truth = [&](common::Time upto) {
    for (; t < log.truth_poses.size() && log.truth_poses[t].time <= upto; ++t) {
      const auto& tp = log.truth_poses[t];
      out << "truth_pose," << tp.time.count_ns() << "," << fmt(tp.pose.x) << "," << fmt(tp.pose.y) << ","
          << fmt(tp.pose.theta) << "\n";
    }
  };
  for (const auto& e : log.events) {
    flush_truth(event_time(e));
    std::visit(
        [&](const auto& x) {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, ports::OdometryIncrement>)
            out << "odom," << x.time.count_ns() << "," << fmt(x.delta_distance_m) << "," << fmt(x.delta_theta_rad) << "\n";
          else if constexpr (std::is_same_v<T, RangeObservation>)
            out << "rssi," << x.time.count_ns() << "," << x.mote_id << "," << fmt(x.rssi_dbm) << "\n";
          else if constexpr (std::is_same_v<T, CameraFix>)
            out << "camera_fix," << x.time.count_ns() << "," << x.mote_id << "," << fmt(x.range_m) << ","
                << fmt(x.bearing_rad) << "," << fmt(x.sigma_range_m) << "," << fmt(x.sigma_bearing_rad) << "\n";
          else if constexpr (std::is_same_v<T, HeadingFix>)
            out << "heading_fix," << x.time.count_ns() << "," << fmt(x.heading_rad) << "," << fmt(x.sigma_rad) << "\n";
          else if constexpr (std::is_same_v<T, MoteExclusion>)
            out << "exclusion," << x.time.count_ns() << "," << x.mote_id << "," << fmt(x.x_m) << "," << fmt(x.y_m) << ","
                << fmt(x.radius_m) << "\n";
          else
            out << "range," << x.time.count_ns() << "," << x.mote_id << "," << fmt(x.range_m) << "\n";
        },
        e);
  }
  flush_truth(common::Time::max());
}

void write_replay_log_file(const std::string& path, const ReplayLog& log) {
  std::ofstream f(path);
  if (!f) throw ReplayLogError(path + ":0: cannot open replay log for writing");
  write_replay_log(f, log);
  if (!f) throw ReplayLogError(path + ":0: write failed");
}

}  // namespace smartobj::core::slam
