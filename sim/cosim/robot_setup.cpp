#include "sim/cosim/robot_setup.hpp"

#include "core/ranging/calibration_table.hpp"
#include "sim/cosim/radio_setup.hpp"

namespace smartobj::sim::cosim {

core::ranging::WallLossModel slam_walls(const scenario::Scenario& s) {
  std::vector<core::ranging::AttenuatingWall> walls;
  for (const auto& w : radio_walls(s))
    walls.push_back({Eigen::Vector2d(w.a.x, w.a.y), Eigen::Vector2d(w.b.x, w.b.y), w.loss_db});
  return core::ranging::WallLossModel(std::move(walls));
}

core::robot::ExplorerConfig explorer_config(const scenario::Scenario& s) {
  core::robot::ExplorerConfig c;
  c.route = s.route;
  c.steer_by_slam = s.route.localisation == core::robot::Localisation::kSlam;
  // The robot's software knows only the nominal geometry, never the true (scaled) one.
  c.route.wheel_base_m = s.robot.wheel_base_m;
  c.route.max_wheel_speed_mps = s.robot.max_wheel_speed_mps;
  c.start = s.robot.start;
  c.control_period = core::common::Time::from_seconds(1.0 / s.run.controller_rate_hz);

  c.discovery = s.discovery;
  c.discovery.rssi_offset_dbm = s.radio.phy.rssi_offset_dbm;
  c.discovery.payload_bytes = s.radio.phy.payload_bytes;

  // The filter's settings as given; what it is told of the world is derived here.
  c.slam = s.slam;
  auto& slam = c.slam;
  // The robot believes eq. (1) with the radio's register offset, whatever the world's channel really is.
  slam.path_loss.rssi_offset_dbm = s.radio.phy.rssi_offset_dbm;
  if (!s.slam.calibration_file.empty())
    slam.calibration = core::ranging::CalibrationTable::from_csv_file(s.slam.calibration_file);
  slam.bounds = {s.bounds.min.x, s.bounds.min.y, s.bounds.max.x, s.bounds.max.y};
  if (s.slam.wall_losses) slam.walls = slam_walls(s);
  return c;
}

}  // namespace smartobj::sim::cosim
