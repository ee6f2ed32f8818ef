// Self-calibration of a range sensor, per seed: the yard (synthetic_source.hpp's yard_ranging_config: 60 m x
// 40 m, 4-8 beacons 20-65 m from the robot's loop, ranges over-reading by 5 %) replayed by three filters on
// the same data and the same random stream:
//   calibrated: the defaults plus sensor.kind gaussian_range (scale and bias estimated, sensor_calibration.hpp);
//   told:       the true calibration given (sensor.scale 0.05) and not estimated;
//   none:       the nominal calibration taken as exact.
// One CSV row per seed: beacons, mapped and mean error of each filter, the calibrated filter's scale and bias
// with their sigmas; a summary line after the rows.
//
//   bench_range_sensors [--runs N] [--first-seed N] [--set KEY=VALUE]...
// --set sets a filter setting of all three filters by its scenario name below `slam:` (e.g.
// --set self_calibration.range_bias_sigma_m=0), after everything else.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "bench/slam/synthetic_source.hpp"
#include "core/common/config_text.hpp"
#include "core/slam/replay_run.hpp"

#include <Eigen/Cholesky>

namespace {

using smartobj::core::slam::RangeOnlySlamConfig;
constexpr double kChi2Two95 = 5.991;  // chi^2(2) at 95 %

struct Score {
  int mapped = 0;
  double mean_error_m = 0.0;
  double mean_nees = 0.0;   // the mapped motes' position NEES (2 dof: 2 when consistent)
  int motes_inside = 0;     // mapped motes whose truth lies within their 95 % ellipse (NEES < 5.99)
  smartobj::core::slam::SensorCalibrationEstimate calibration;
};

Score run(const smartobj::core::slam::ReplayLog& log, const RangeOnlySlamConfig& cfg, std::uint64_t seed) {
  smartobj::core::slam::RangeOnlySlam slam(cfg, smartobj::core::common::Rng::stream(seed, "slam"));
  // As run_replay does, keeping the filter to read its calibration at the end.
  for (const auto& e : log.events) {
    if (const auto* u = std::get_if<smartobj::core::ports::OdometryIncrement>(&e)) slam.predict(*u);
    else if (const auto* r = std::get_if<smartobj::core::slam::RangeRecord>(&e))
      slam.observe({r->time, r->mote_id, 0.0, r->range_m});
  }
  Score s;
  s.calibration = slam.calibration_estimate();
  for (const auto& [id, truth] : log.truth_motes) {
    const auto m = slam.mote(id);
    if (!m || !m->initialised) continue;
    ++s.mapped;
    const Eigen::Vector2d e(m->mean.x() - truth.x, m->mean.y() - truth.y);
    s.mean_error_m += e.norm();
    const double nees = e.dot(m->cov.ldlt().solve(e));
    s.mean_nees += nees;
    s.motes_inside += nees < kChi2Two95;
  }
  if (s.mapped > 0) s.mean_error_m /= s.mapped, s.mean_nees /= s.mapped;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 20, first = 0;
  std::vector<std::pair<std::string, std::string>> settings;
  for (int i = 1; i < argc; ++i) {
    const std::string set = i + 1 < argc && !std::strcmp(argv[i], "--set") ? argv[i + 1] : "";
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) runs = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--first-seed") && i + 1 < argc) first = std::atoi(argv[++i]);
    else if (set.find('=') != std::string::npos) {
      settings.emplace_back(set.substr(0, set.find('=')), set.substr(set.find('=') + 1));
      ++i;
    } else {
      std::fprintf(stderr, "usage: bench_range_sensors [--runs N] [--first-seed N] [--set KEY=VALUE]...\n");
      return 2;
    }
  }
  const smartobj::bench::slam::SyntheticSource source(smartobj::bench::slam::yard_ranging_config());
  const double true_scale = source.config().ranging.scale;
  const double true_bias = source.config().ranging.bias_m;
  std::printf("seed,beacons,mapped,error_m,nees,told_mapped,told_error_m,told_nees,none_mapped,none_error_m,scale,"
              "scale_sigma,bias_m,bias_sigma_m\n");
  int all_mapped = 0, scale_inside = 0, bias_inside = 0, motes = 0, motes_inside = 0, told_motes = 0,
      told_inside = 0;
  double err = 0.0, told_err = 0.0, none_err = 0.0, scale_nees = 0.0, bias_nees = 0.0;
  for (int k = 0; k < runs; ++k) {
    const auto seed = static_cast<std::uint64_t>(first + k);
    const auto log = source.generate(seed, 0.0);
    RangeOnlySlamConfig base;
    base.bounds = source.bounds();
    base.motion = source.odometry_noise();
    base.initial_pose = log.truth_poses.front().pose;
    base.sensor.kind = smartobj::core::ranging::RangeSensorKind::kGaussianRange;
    for (const auto& [key, value] : settings) {
      bool found = false;
      const auto problem = smartobj::core::config::set_field(base, key, value, found);
      if (!found || problem) {
        std::fprintf(stderr, "--set %s: %s\n", key.c_str(), found ? problem->c_str() : "no such setting");
        return 2;
      }
    }
    RangeOnlySlamConfig told = base, none = base;
    told.sensor.scale = true_scale;
    told.self_calibration.range_scale_sigma = told.self_calibration.range_bias_sigma_m = 0.0;
    none.self_calibration.range_scale_sigma = none.self_calibration.range_bias_sigma_m = 0.0;
    const Score c = run(log, base, seed), t = run(log, told, seed), n = run(log, none, seed);
    const int beacons = static_cast<int>(log.truth_motes.size());
    std::printf("%llu,%d,%d,%.4f,%.2f,%d,%.4f,%.2f,%d,%.4f,%.5f,%.5f,%.4f,%.4f\n",
                static_cast<unsigned long long>(seed), beacons, c.mapped, c.mean_error_m, c.mean_nees, t.mapped,
                t.mean_error_m, t.mean_nees, n.mapped, n.mean_error_m, c.calibration.first, c.calibration.first_sigma,
                c.calibration.second, c.calibration.second_sigma);
    std::fflush(stdout);
    all_mapped += c.mapped == beacons;
    motes += c.mapped, motes_inside += c.motes_inside, told_motes += t.mapped, told_inside += t.motes_inside;
    // Normalised squared errors of the calibration states (1 dof each: 1 when consistent), where estimated.
    const double ds = c.calibration.first - true_scale, db = c.calibration.second - true_bias;
    if (c.calibration.first_sigma > 0.0) {
      scale_inside += std::abs(ds) < 2.0 * c.calibration.first_sigma;
      scale_nees += ds * ds / (c.calibration.first_sigma * c.calibration.first_sigma) / runs;
    }
    if (c.calibration.second_sigma > 0.0) {
      bias_inside += std::abs(db) < 2.0 * c.calibration.second_sigma;
      bias_nees += db * db / (c.calibration.second_sigma * c.calibration.second_sigma) / runs;
    }
    err += c.mean_error_m / runs;
    told_err += t.mean_error_m / runs;
    none_err += n.mean_error_m / runs;
  }
  std::printf("# %d seeds: all beacons mapped in %d; mean error %.3f m calibrated, %.3f m told (ratio %.2f), %.3f m none\n",
              runs, all_mapped, err, told_err, err / told_err, none_err);
  std::printf("# scale within 2 sigma in %d, mean NEES %.2f; bias within 2 sigma in %d, mean NEES %.2f\n", scale_inside,
              scale_nees, bias_inside, bias_nees);
  std::printf("# motes within their 95 %% ellipse: %d of %d calibrated, %d of %d told\n", motes_inside, motes,
              told_inside, told_motes);
  return 0;
}
