#pragma once
// Range-only SLAM data from the co-simulator itself: the scenario's robot drives its route in the Box2D
// world and hears its motes over the simulated radio (correlated shadowing, Rician fading, wall losses from
// ray casts, collisions and CSMA losses, the CC2420's RSSI register). The channel's shadowing sigma is set
// to the benchmark's sigma_dB; everything else is the scenario as written. This is the "real radio"
// counterpart of SyntheticSource: what the filter meets in a run, walls it does not model included.
//
// Two lengths of run:
// * kExploration: the scenario's route only (its mission dropped), about 134 s in the office. Fast, but the
//   route passes some corners once, metres away, and the data there cannot place a mote (bench/slam/README.md).
// * kMission: the whole scenario as `smartobj run` plays it, the paper's experiment: explore, then visit every
//   mote discovered, transfer its descriptors and look for its object from up to four viewpoints. The run's own
//   robot (its filter told the row's sigma_dB) chooses where to go; the benchmark then replays only what a
//   range-only filter may use: odometry, the RSSI of the packets and the floor compass's heading fixes. The
//   camera's fixes and its exclusions are dropped, as they carry the object's position.
#include <memory>
#include <string>

#include "bench/slam/slam_data_source.hpp"

namespace smartobj::bench::slam {

class CoSimSource final : public SlamDataSource {
 public:
  enum class Length { kExploration, kMission };
  // Loads the scenario now (throws the loader's error if it is invalid; kMission also if it has no mission).
  // filter_knows_walls: the filter gets the scenario's walls and losses (slam.wall_losses) or free space.
  CoSimSource(std::string name, const std::string& scenario_path, bool filter_knows_walls,
              Length length = Length::kExploration);
  ~CoSimSource() override;
  std::string name() const override { return name_; }
  core::slam::EnvironmentBounds bounds() const override;
  core::slam::MotionNoise odometry_noise() const override;
  core::ranging::WallLossModel filter_walls() const override;
  double shadowing_decorrelation_m() const override;
  std::optional<sim::scoring::WheelRandomWalk> true_wheel_noise() const override;
  bool fits_quick_mode() const override { return length_ == Length::kExploration; }
  core::slam::ReplayLog generate(std::uint64_t seed, double sigma_db) const override;

 private:
  struct Scenario;
  std::string name_;
  std::unique_ptr<Scenario> scenario_;
  bool filter_knows_walls_;
  Length length_;
};

}  // namespace smartobj::bench::slam
