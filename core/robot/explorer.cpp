#include "core/robot/explorer.hpp"

namespace smartobj::core::robot {

Explorer::Explorer(ExplorerConfig config, ports::Drive& drive, ports::Odometry& odometry, ports::Radio& radio,
                   ports::Timer& timer, common::Rng slam_rng)
    : driver_(drive, timer, std::move(config.route), config.start, config.control_period),
      discovery_(config.discovery, radio, timer),
      slam_([&] {
        config.slam.initial_pose = config.start;
        return std::move(config.slam);
      }(), std::move(slam_rng)) {
  if (config.steer_by_slam) driver_.steer_by([this] { return slam_.pose(); });
  odometry.set_handler([this](const ports::OdometryIncrement& inc) {
    driver_.on_odometry(inc);
    {
      const common::WorkScope scope(meter_, common::CoreWork::kSlam);
      slam_.predict(inc);
    }
    relay_.on_odometry(inc);
  });
  discovery_.set_observer(&relay_);
}

void Explorer::DiscoveryRelay::on_rssi(const RssiObservation& o) {
  const slam::RangeObservation obs{o.time, o.mote_id, o.rssi_dbm, o.range_m};
  {
    const common::WorkScope scope(explorer.meter_, common::CoreWork::kSlam);
    explorer.slam_.observe(obs);
  }
  on_range_observation(obs);
}

void Explorer::start() {
  discovery_.start();
  driver_.start();
}

}  // namespace smartobj::core::robot
