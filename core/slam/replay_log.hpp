#pragma once
// Replay log: the CSV format for recorded range-only SLAM data (odometry increments, RSSI or range
// observations, optional ground truth), its reader and writer. Format: core/slam/REPLAY_FORMAT.md.
// Why our own CSV: it must be writable by hand, by a spreadsheet and by a TinyOS serial logger, and
// diffable; one record kind per row keeps every row self-describing.
#include <cstdint>
#include <iosfwd>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "core/common/pose2d.hpp"
#include "core/common/time.hpp"
#include "core/ports/odometry.hpp"
#include "core/slam/camera_fix.hpp"
#include "core/slam/heading_fix.hpp"
#include "core/slam/mote_exclusion.hpp"
#include "core/slam/range_observation.hpp"

namespace smartobj::core::slam {

// Raised by the reader; what() is "<source>:<line>: <what was expected>".
class ReplayLogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Version 2 names its meta keys as the scenario's `slam:` section does (core/slam/replay_meta.hpp); version 1
// logs are still read, their keys renamed.
inline constexpr int kReplayFormatVersion = 2;
inline constexpr int kOldestReplayFormatVersion = 1;

// A range already converted by the recorder (e.g. a UWB or ultrasonic sensor, or an old dataset).
struct RangeRecord {
  common::Time time;
  std::uint16_t mote_id = 0;
  double range_m = 0.0;
};

using ReplayEvent =
    std::variant<ports::OdometryIncrement, RangeObservation, RangeRecord, CameraFix, HeadingFix, MoteExclusion>;

struct TruthPose {
  common::Time time;
  common::Pose2D pose;
};

// A `meta,key,value` row; `line` is its line in the file (0 for rows made in memory).
struct MetaRow {
  std::string key;
  std::string value;
  std::size_t line = 0;
  bool operator==(const MetaRow& o) const { return key == o.key && value == o.value; }
};

struct ReplayLog {
  std::string source;                                     // the file name, for messages
  int version = kReplayFormatVersion;                     // of the file it was read from
  std::vector<MetaRow> meta;                              // in file order
  std::vector<ReplayEvent> events;                        // time-ordered, as processed
  std::vector<TruthPose> truth_poses;
  std::map<std::uint16_t, common::Point2D> truth_motes;

  const std::string* find_meta(const std::string& key) const;
};

ReplayLog read_replay_log_text(const std::string& text, const std::string& source_name);
ReplayLog read_replay_log_file(const std::string& path);
// Doubles are written in shortest round-trip form, so write -> read reproduces every bit.
void write_replay_log(std::ostream& out, const ReplayLog& log);
void write_replay_log_file(const std::string& path, const ReplayLog& log);

common::Time event_time(const ReplayEvent& e);

}  // namespace smartobj::core::slam
