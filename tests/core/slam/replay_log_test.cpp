#include "core/slam/replay_log.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "core/slam/replay_run.hpp"

namespace smartobj::core::slam {
namespace {

using common::Time;

ReplayLog sample_log() {
  ReplayLog log;
  log.meta = {{"source", "unit test"}, {"sigma_db", "4"}, {"bounds_m", "0,0,12,12"}};
  log.truth_motes[3] = {6.1, 7.25};
  log.truth_motes[9] = {1.0 / 3.0, 11.0};
  common::Rng r(4);
  common::Pose2D pose{2, 2, 0};
  const ranging::PathLossModel model;
  log.truth_poses.push_back({Time::zero(), pose});
  for (int k = 1; k <= 300; ++k) {
    const Time t = Time::ms(100 * k);
    const double dth = (k % 40 == 0) ? 1.5707963267948966 : 0.0;
    const double d = dth == 0.0 ? 0.2 : 0.0;
    pose = apply_odometry(pose, d, dth);
    log.truth_poses.push_back({t, pose});
    log.events.emplace_back(ports::OdometryIncrement{t, d + r.normal(0, 0.003), dth + r.normal(0, 0.002)});
    const double dist = std::hypot(pose.x - 6.1, pose.y - 7.25);
    if (k % 2 == 0) log.events.emplace_back(RangeObservation{t, 3, model.expected_dbm(dist) + r.normal(0, 4)});
    if (k % 7 == 0) log.events.emplace_back(RangeRecord{t, 9, 3.0 + r.uniform()});
    const double bearing = std::atan2(7.25 - pose.y, 6.1 - pose.x) - pose.theta;
    if (k % 50 == 49) log.events.emplace_back(CameraFix{t, 3, dist + r.normal(0, 0.1), bearing + r.normal(0, 0.02), 0.15, 0.03});
    if (k % 30 == 11) log.events.emplace_back(HeadingFix{t, pose.theta + r.normal(0, 0.01), 0.01});
    if (k == 150) log.events.emplace_back(MoteExclusion{t, 3, 2.0 + 1.0 / 3.0, 10.0, 0.5});  // far from the mote
  }
  return log;
}

std::string to_text(const ReplayLog& log) {
  std::ostringstream s;
  write_replay_log(s, log);
  return s.str();
}

TEST(ReplayLog, WriteThenReadGivesIdenticalRecords) {
  const ReplayLog a = sample_log();
  const ReplayLog b = read_replay_log_text(to_text(a), "mem");
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    ASSERT_EQ(a.events[i].index(), b.events[i].index());
    if (const auto* u = std::get_if<ports::OdometryIncrement>(&a.events[i])) {
      const auto& v = std::get<ports::OdometryIncrement>(b.events[i]);
      EXPECT_EQ(u->time, v.time);
      EXPECT_EQ(u->delta_distance_m, v.delta_distance_m);  // bit-exact
      EXPECT_EQ(u->delta_theta_rad, v.delta_theta_rad);
    } else if (const auto* o = std::get_if<RangeObservation>(&a.events[i])) {
      const auto& p = std::get<RangeObservation>(b.events[i]);
      EXPECT_EQ(o->time, p.time);
      EXPECT_EQ(o->mote_id, p.mote_id);
      EXPECT_EQ(o->rssi_dbm, p.rssi_dbm);
    } else if (const auto* c = std::get_if<CameraFix>(&a.events[i])) {
      const auto& f = std::get<CameraFix>(b.events[i]);
      EXPECT_EQ(c->time, f.time);
      EXPECT_EQ(c->mote_id, f.mote_id);
      EXPECT_EQ(c->range_m, f.range_m);
      EXPECT_EQ(c->bearing_rad, f.bearing_rad);
      EXPECT_EQ(c->sigma_range_m, f.sigma_range_m);
      EXPECT_EQ(c->sigma_bearing_rad, f.sigma_bearing_rad);
    } else if (const auto* h = std::get_if<HeadingFix>(&a.events[i])) {
      const auto& g = std::get<HeadingFix>(b.events[i]);
      EXPECT_EQ(h->time, g.time);
      EXPECT_EQ(h->heading_rad, g.heading_rad);
      EXPECT_EQ(h->sigma_rad, g.sigma_rad);
    } else if (const auto* e = std::get_if<MoteExclusion>(&a.events[i])) {
      const auto& g = std::get<MoteExclusion>(b.events[i]);
      EXPECT_EQ(e->time, g.time);
      EXPECT_EQ(e->mote_id, g.mote_id);
      EXPECT_EQ(e->x_m, g.x_m);
      EXPECT_EQ(e->y_m, g.y_m);
      EXPECT_EQ(e->radius_m, g.radius_m);
    } else {
      const auto& x = std::get<RangeRecord>(a.events[i]);
      const auto& y = std::get<RangeRecord>(b.events[i]);
      EXPECT_EQ(x.time, y.time);
      EXPECT_EQ(x.mote_id, y.mote_id);
      EXPECT_EQ(x.range_m, y.range_m);
    }
  }
  ASSERT_EQ(a.truth_poses.size(), b.truth_poses.size());
  for (std::size_t i = 0; i < a.truth_poses.size(); ++i) {
    EXPECT_EQ(a.truth_poses[i].time, b.truth_poses[i].time);
    EXPECT_EQ(a.truth_poses[i].pose.x, b.truth_poses[i].pose.x);
    EXPECT_EQ(a.truth_poses[i].pose.theta, b.truth_poses[i].pose.theta);
  }
  EXPECT_EQ(b.truth_motes.at(9).x, 1.0 / 3.0);
  EXPECT_EQ(a.meta, b.meta);
  EXPECT_EQ(to_text(b), to_text(a));  // and the text is a fixed point
}

TEST(ReplayLog, RunningTwiceGivesIdenticalEstimates) {
  const ReplayLog log = read_replay_log_text(to_text(sample_log()), "mem");
  RangeOnlySlamConfig cfg;
  apply_replay_meta(log, cfg);
  EXPECT_EQ(cfg.sigma_db, 4.0);
  EXPECT_EQ(cfg.bounds.max_x, 12.0);
  cfg.initial_pose = {2, 2, 0};
  const ReplayResult a = run_replay(log, cfg, 77);
  const ReplayResult b = run_replay(log, cfg, 77);
  ASSERT_EQ(a.motes.size(), 2u);
  ASSERT_EQ(a.motes.size(), b.motes.size());
  for (std::size_t i = 0; i < a.motes.size(); ++i) {
    EXPECT_EQ(a.motes[i].id, b.motes[i].id);
    EXPECT_EQ(a.motes[i].mean, b.motes[i].mean);
    EXPECT_EQ(a.motes[i].cov, b.motes[i].cov);
    EXPECT_EQ(a.motes[i].initialised, b.motes[i].initialised);
  }
  EXPECT_EQ(a.final_pose_cov, b.final_pose_cov);
  EXPECT_EQ(a.trajectory.size(), 300u);
  EXPECT_TRUE(a.motes[0].initialised);
  EXPECT_LT(std::hypot(a.motes[0].mean.x() - 6.1, a.motes[0].mean.y() - 7.25), 1.5);
}

std::string read_error(const std::string& text) {
  try {
    read_replay_log_text(text, "run.csv");
  } catch (const ReplayLogError& e) {
    return e.what();
  }
  return "";
}

TEST(ReplayLog, ErrorsNameSourceLineAndExpectation) {
  EXPECT_NE(read_error("odom,1,2,3\n").find("run.csv:1: expected header 'smartobj-replay,2'"), std::string::npos);
  EXPECT_NE(read_error("smartobj-replay,3\n").find("run.csv:1: unsupported format version"), std::string::npos);
  EXPECT_NE(read_error("smartobj-replay,1\nodom,1,0.1\n").find("run.csv:2: expected 4 fields 'odom,time_ns,delta_distance_m,delta_theta_rad'"), std::string::npos);
  EXPECT_NE(read_error("smartobj-replay,1\n# c\nrssi,5,70000,-60\n").find("run.csv:3: expected mote_id in 0..65535"), std::string::npos);
  EXPECT_NE(read_error("smartobj-replay,1\nrssi,5,1,loud\n").find("run.csv:2: expected rssi_dbm as a finite number"), std::string::npos);
  EXPECT_NE(read_error("smartobj-replay,1\nodom,9,0,0\nodom,8,0,0\n").find("run.csv:3: expected time_ns >= previous"), std::string::npos);
  EXPECT_NE(read_error("smartobj-replay,1\nrange,1,2,-1\n").find("run.csv:2: expected range_m > 0"), std::string::npos);
  EXPECT_NE(read_error("smartobj-replay,1\ncamera_fix,1,2,1.5,0.1,0.2\n").find("run.csv:2: expected 7 fields 'camera_fix,"), std::string::npos);
  EXPECT_NE(read_error("smartobj-replay,1\ncamera_fix,1,2,1.5,0.1,0,0.03\n").find("run.csv:2: expected sigmas > 0"), std::string::npos);
  EXPECT_NE(read_error("smartobj-replay,1\nheading_fix,1,0.3\n").find("run.csv:2: expected 4 fields 'heading_fix,time_ns,heading_rad,sigma_rad'"), std::string::npos);
  EXPECT_NE(read_error("smartobj-replay,1\nheading_fix,1,0.3,0\n").find("run.csv:2: expected sigma_rad > 0"), std::string::npos);
  EXPECT_NE(read_error("smartobj-replay,1\nheading_fix,1,north,0.01\n").find("run.csv:2: expected heading_rad as a finite number"), std::string::npos);
  EXPECT_NE(read_error("smartobj-replay,1\nexclusion,1,2,3,4\n").find("run.csv:2: expected 6 fields 'exclusion,time_ns,mote_id,x_m,y_m,radius_m'"), std::string::npos);
  EXPECT_NE(read_error("smartobj-replay,1\nexclusion,1,2,3,4,0\n").find("run.csv:2: expected radius_m > 0"), std::string::npos);
  EXPECT_NE(read_error("smartobj-replay,1\nexclusion,1,2,3,nan,1\n").find("run.csv:2: expected y_m as a finite number"), std::string::npos);
  EXPECT_NE(read_error("smartobj-replay,1\nwheel,1,2\n").find("run.csv:2: expected a record kind"), std::string::npos);
  EXPECT_NE(read_error("smartobj-replay,1\ntruth_mote,1,0,0\ntruth_mote,1,1,1\n").find("run.csv:3: duplicate truth_mote"), std::string::npos);
  EXPECT_THROW(read_replay_log_file("tests/core/slam/data/no_such_log.csv"), ReplayLogError);
}

TEST(ReplayLog, ExampleFileParses) {
  const ReplayLog log = read_replay_log_file("tests/core/slam/data/example_replay.csv");
  EXPECT_EQ(log.events.size(), 5u);
  EXPECT_EQ(log.truth_motes.size(), 1u);
  EXPECT_EQ(log.truth_poses.size(), 2u);
}

TEST(ReplayLog, BadMetaIsReported) {
  ReplayLog log;
  log.meta = {{"bounds_m", "0,0,-1,5"}};
  RangeOnlySlamConfig cfg;
  EXPECT_THROW(apply_replay_meta(log, cfg), ReplayLogError);
}

}  // namespace
}  // namespace smartobj::core::slam
