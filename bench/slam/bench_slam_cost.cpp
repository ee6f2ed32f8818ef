// Cost of the range-only SLAM filters: one EKF scalar update for 8..1024 motes (expected O(n^2):
// the Joseph update touches the live n x n covariance once), one EKF prediction (O(n)), and one particle
// filter update against the particle count (expected O(N)). Google Benchmark's Complexity() fits and
// prints the growth rate; for the EKF, the exponent between consecutive sizes is printed at the end.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <map>
#include <vector>

#include <Eigen/Core>

#include "core/common/rng.hpp"
#include "core/ranging/calibration_table.hpp"
#include "core/slam/ekf_slam.hpp"
#include "core/slam/measurement_model.hpp"
#include "core/slam/ring_particle_filter.hpp"

namespace {

using namespace smartobj::core;

slam::EkfSlam make_map(int motes) {
  slam::EkfSlam ekf({0, 0, 0}, Eigen::Matrix3d::Identity() * 1e-4, slam::MotionNoise{});
  common::Rng rng(1);
  for (int i = 0; i < motes; ++i) {
    ekf.add_mote(static_cast<std::uint16_t>(i), {rng.uniform(-50, 50), rng.uniform(-50, 50)},
                 Eigen::Matrix2d::Identity() * 0.5);
    ekf.predict({common::Time::ms(i), 0.01, 0.001});  // correlate the map through the robot
  }
  return ekf;
}

void BM_EkfUpdate(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  slam::EkfSlam ekf = make_map(n);
  const ranging::PathLossModel model;
  std::uint16_t id = 0;
  for (auto _ : state) {
    const auto pred = slam::predict_db(ekf.robot_xy(), ekf.mote_mean(id), model);
    // Zero innovation keeps the state where it is, so every iteration does the same work.
    benchmark::DoNotOptimize(ekf.update(id, {0.0, 16.0, pred.d_robot, pred.d_mote}, 0.0));
    id = static_cast<std::uint16_t>((id + 1) % n);
  }
  state.SetComplexityN(n);
}
BENCHMARK(BM_EkfUpdate)->Arg(8)->Arg(64)->Arg(256)->Arg(1024)->Complexity();

void BM_EkfPredict(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  slam::EkfSlam ekf = make_map(n);
  for (auto _ : state) {
    ekf.predict({common::Time::ms(1), 0.0, 0.0});
    benchmark::ClobberMemory();
  }
  state.SetComplexityN(n);
}
BENCHMARK(BM_EkfPredict)->Arg(8)->Arg(64)->Arg(256)->Arg(1024)->Complexity();

void BM_ParticleFilterUpdate(benchmark::State& state) {
  const ranging::PathLossModel model;
  slam::RingParticleFilterConfig cfg;
  cfg.particles = static_cast<int>(state.range(0));
  cfg.max_spread_m = 0.0;  // never converge: keep updating
  const auto table = ranging::CalibrationTable::analytic(model, 4.0);
  slam::RingParticleFilter pf(cfg, {0, 0, 20, 20}, slam::MeasurementDomain::kDb, model, table, 4.0);
  common::Rng rng(3), noise(4);
  const Eigen::Vector2d mote(12, 7);
  int k = 0;
  // A few packets first, so the steady state (re-injection, likelihood grid) is measured.
  auto step = [&] {
    const Eigen::Vector2d r(2.0 + 0.1 * (k % 160), 3.0 + 0.05 * (k % 200));
    pf.update({r, Eigen::Matrix2d::Identity() * 0.01, model.expected_dbm((mote - r).norm()) + noise.normal(0, 4)}, rng);
    ++k;
  };
  for (int i = 0; i < 31; ++i) step();
  for (auto _ : state) step();
  state.SetComplexityN(cfg.particles);
}
BENCHMARK(BM_ParticleFilterUpdate)->RangeMultiplier(4)->Range(256, 16384)->Complexity();

// What a joined mote's packet costs beyond its EKF update: it enters the mote's likelihood grid,
// one likelihood per cell (RingParticleFilter::add_evidence), so that a restart can start from all its packets.
// Against the grid's cell count; tracked (1) or independent (0) shadowing. Expected O(cells), independent of the
// particle count and of the map's size.
void BM_JoinedMoteEvidence(benchmark::State& state) {
  const ranging::PathLossModel model;
  slam::RingParticleFilterConfig cfg;
  cfg.ambiguity_grid_cells = static_cast<int>(state.range(0));
  cfg.track_shadowing = state.range(1) == 1;
  const auto table = ranging::CalibrationTable::analytic(model, 4.0);
  slam::RingParticleFilter pf(cfg, {0, 0, 20, 20}, slam::MeasurementDomain::kDb, model, table, 4.0);
  common::Rng noise(4);
  const Eigen::Vector2d mote(12, 7);
  int k = 0;
  for (auto _ : state) {
    const Eigen::Vector2d r(2.0 + 0.1 * (k % 160), 3.0 + 0.05 * (k % 200));
    pf.add_evidence({r, Eigen::Matrix2d::Identity() * 0.01, model.expected_dbm((mote - r).norm()) + noise.normal(0, 4),
                     1.0, 0.8});
    ++k;
  }
  state.counters["cells"] = pf.likelihood_grid().cells();
}
BENCHMARK(BM_JoinedMoteEvidence)->ArgsProduct({{512, 2048, 8192}, {0, 1}});

// The console report, then the growth exponent of each EKF benchmark between consecutive sizes:
// log(t2 / t1) / log(n2 / n1) on the median CPU time of its repetitions, 2 for O(n^2).
class ExponentReporter : public benchmark::ConsoleReporter {
 public:
  ExponentReporter() : ConsoleReporter(OO_Tabular) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      const std::string& name = r.run_name.function_name;
      if (r.run_type != Run::RT_Iteration || r.error_occurred || name.rfind("BM_Ekf", 0) != 0) continue;
      times_[name][std::stod(r.run_name.args)].push_back(r.GetAdjustedCPUTime());
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    for (auto& [name, by_size] : times_) {
      double n1 = 0.0, t1 = 0.0;
      for (auto& [n, t] : by_size) {
        std::sort(t.begin(), t.end());
        const double median = t[t.size() / 2];
        if (n1 > 0.0)
          std::printf("%s %g -> %g motes: %.2fx the CPU time, exponent %.2f\n", name.c_str(), n1, n, median / t1,
                      std::log(median / t1) / std::log(n / n1));
        n1 = n;
        t1 = median;
      }
    }
  }

 private:
  std::map<std::string, std::map<double, std::vector<double>>> times_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  ExponentReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
