#pragma once
// Where the SLAM benchmark gets its data: anything that, for a seed and a shadowing sigma, yields a
// replay log (odometry increments, RSSI observations, ground truth). Using the replay-log type as the
// interchange means a source can be a synthetic generator, the office scenario's simulated radio, or a
// recorded file, and the benchmark runs exactly what `smartobj replay` would.
//
// To add a source (e.g. the office scenario with the real simulated radio): implement SlamDataSource and
// add it to make_sources() in bench_slam_accuracy.cpp.
#include <cstdint>
#include <optional>
#include <string>
#include <variant>

#include "core/ranging/wall_loss_model.hpp"
#include "core/slam/environment_bounds.hpp"
#include "core/slam/motion_model.hpp"
#include "core/slam/replay_log.hpp"
#include "sim/scoring/slam_crlb.hpp"

namespace smartobj::bench::slam {

class SlamDataSource {
 public:
  virtual ~SlamDataSource() = default;
  virtual std::string name() const = 0;
  virtual core::slam::EnvironmentBounds bounds() const = 0;
  // The odometry noise model the filter should assume for this source's robot.
  virtual core::slam::MotionNoise odometry_noise() const = 0;
  // The walls the filter is told of (empty: the paper's free-space model).
  virtual core::ranging::WallLossModel filter_walls() const { return {}; }
  // The data's own shadowing decorrelation distance (0: independent per packet), for the correlated CRLB.
  virtual double shadowing_decorrelation_m() const { return 0.0; }
  // The odometry's true random error when it is not odometry_noise()'s law (the co-simulator's encoders),
  // for the bound with the path unknown (sim/scoring/slam_crlb.hpp).
  virtual std::optional<sim::scoring::WheelRandomWalk> true_wheel_noise() const { return std::nullopt; }
  // False for a source whose runs take many seconds each (a whole mission): --quick leaves it out unless named.
  virtual bool fits_quick_mode() const { return true; }
  // False for a source of range-sensor data: the tool runs the RSSI filter unless --set sensor.kind says
  // otherwise, so it is run only when named.
  virtual bool fits_the_default_filter() const { return true; }
  // Must fill truth_motes and a truth_pose at (or before) every observation's time. Deterministic in seed.
  virtual core::slam::ReplayLog generate(std::uint64_t seed, double sigma_db) const = 0;
};

// Drops what a camera told a run's filter (its fixes and exclusions): a range-only benchmark must not see where
// the objects are.
inline void keep_radio_only(core::slam::ReplayLog& log) {
  std::erase_if(log.events, [](const core::slam::ReplayEvent& e) {
    return std::holds_alternative<core::slam::CameraFix>(e) || std::holds_alternative<core::slam::MoteExclusion>(e);
  });
}

}  // namespace smartobj::bench::slam
