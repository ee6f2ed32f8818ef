#pragma once
// MRPT's Rao-Blackwellised particle-filter range-only SLAM (CMetricMapBuilderRBPF over a CBeaconMap, the method
// of MRPT's rbpf-slam application) run over a replay log, as a peer to compare this project's filter with.
// Only built when Debian's libmrpt-dev is installed (bench/slam/CMakeLists.txt); nothing else includes MRPT.
//
// What it is given, and how (bench/slam/README.md, "MRPT peer"):
//  - odometry: the increments between two packets composed into one action, with the covariance this project's
//    motion model (core/slam/motion_model.hpp, the log's motion_noise.*) propagates over them, as MRPT's Gaussian
//    pose-change PDF;
//  - one beacon-range observation per packet: a range row as it is, an rssi row turned into metres by inverting
//    eq. (1) with the log's path_loss.*; its sigma from `range_sigma` at the read range (the same sensor model
//    the project's filter is told);
//  - the start pose the project's filter starts from; the seed of MRPT's random generator.
// CBeaconMap serialises only its generic options, and the particle filter copies maps when it resamples: the
// copies would fall back to a 0.08 m range sigma and the default Monte-Carlo insertion settings. The runner
// re-applies the configured options to every particle's map after the particle filter's step and before the
// observation is inserted, so every particle always uses them.
#include <cstdint>
#include <functional>
#include <map>

#include "core/common/pose2d.hpp"
#include "core/ranging/path_loss.hpp"
#include "core/slam/motion_model.hpp"
#include "core/slam/replay_log.hpp"

namespace smartobj::bench::slam {

struct MrptRbpfSettings {
  int particles = 20;                             // robot-path particles of the RBPF
  // A new beacon: a ring of Monte-Carlo samples (MRPT's default; the ICRA 2008 method) or a ring of Gaussians
  // (sum of Gaussians, the IROS 2008 method).
  bool monte_carlo = true;
  unsigned samples_per_metre = 1000;              // Monte-Carlo ring: samples per metre of range (MRPT's default)
  float max_std_to_gauss_m = 0.4f;                // the samples collapse to one Gaussian below this sigma (default)
  std::uint64_t seed = 1;
  core::common::Pose2D start;
  core::slam::MotionNoise motion;
  core::ranging::PathLossModel path_loss;         // rssi rows -> metres
  std::function<double(double range_m)> range_sigma;  // the sensor's range sigma at a read range
};

struct MrptBeacon {
  core::common::Point2D mean;
  double max_sigma_m = 0.0;  // the largest standard deviation of its position PDF (samples, Gaussians or one)
};

struct MrptRbpfResult {
  std::map<std::uint16_t, MrptBeacon> beacons;  // the most likely particle's map, by mote id
  core::common::Pose2D final_pose;              // the particles' mean pose at the end
  int steps = 0;                                // observations processed
};

// Throws std::exception with MRPT's message when MRPT aborts. Its Monte-Carlo fusion sums exp(log w) of the
// samples before normalising: a reading tens of sigmas from every sample (an outlier; a range scale error at
// long range) makes the sum 0 and the weights non-finite, and the next likelihood fails its finiteness check.
MrptRbpfResult run_mrpt_rbpf(const core::slam::ReplayLog& log, const MrptRbpfSettings& settings);

}  // namespace smartobj::bench::slam
