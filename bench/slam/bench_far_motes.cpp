// Where do the data point for the motes that end far off? For every mote of the co-simulated office (walls
// known) whose particle-filter estimate ends more than --threshold m off, the log-likelihood of all its
// packets on a 0.1 m grid under three models, each along the true robot path and along the filter's own:
//   inflated: each packet independent with its variance times (1 + rho) / (1 - rho), rho from 1 m
//             (the filter's alternative to tracking the shadowing);
//   tracked:  the exact AR(1) likelihood with the channel's 2 m and 2 dB of independent noise
//             (core/slam/correlated_shadowing.hpp).
//   filter:   the filter's own likelihood (the outlier floor of --outlier-probability, default the filter's, the
//             packets it skips as too correlated; tracked or inflated as the filter examined), read off the grid
//             of a particle filter given all the packets as evidence (0.2 m cells; the robot positions exact).
// One CSV row per (mote, path, model): where the grid's best cell is, how far from the truth, and how much
// less likely the truth and the filter's estimate are than that cell. The filter whose far-off motes are
// examined is the inflated one (1 m) or, with --tracked 1, the tracked one (2 m, 2 dB).
//
// --scenario office_mission examines the whole mission instead of the exploration route (cosim_source.hpp), and
// --logs DIR replays the missions saved there by bench_slam_accuracy --logs (log_cache.hpp; a missing one is
// generated and saved), so the motes a benchmark row left far off can be looked at on the very same data.
//
//   bench_far_motes [--runs N] [--first-seed N] [--sigma S] [--threshold M] [--tracked 0|1]
//                   [--scenario office_cosim_walls|office_mission] [--logs DIR] [--outlier-probability P]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include "bench/slam/cosim_source.hpp"
#include "bench/slam/log_cache.hpp"
#include "core/slam/correlated_shadowing.hpp"
#include "core/slam/replay_run.hpp"
#include "core/slam/ring_particle_filter.hpp"
#include "core/slam/range_only_slam.hpp"

namespace {

using namespace smartobj;

struct Packet {
  Eigen::Vector2d robot;
  double rssi_dbm;
  double moved_m;  // robot travel since this mote's previous packet
};

// The packets of one mote, heard from the true robot positions or from the filter's.
std::vector<Packet> packets_of(const core::slam::ReplayLog& log, const core::slam::ReplayResult& res, std::uint16_t id,
                               bool true_path) {
  std::vector<Packet> out;
  std::size_t k = 0, j = 0;
  double travelled = 0.0, at_last = 0.0;
  for (const auto& e : log.events) {
    const auto* o = std::get_if<core::slam::RangeObservation>(&e);
    if (!o || o->mote_id != id) continue;
    while (k + 1 < log.truth_poses.size() && log.truth_poses[k + 1].time <= o->time) {
      travelled += std::hypot(log.truth_poses[k + 1].pose.x - log.truth_poses[k].pose.x,
                              log.truth_poses[k + 1].pose.y - log.truth_poses[k].pose.y);
      ++k;
    }
    while (j + 1 < res.trajectory.size() && res.trajectory[j + 1].time <= o->time) ++j;
    const auto& p = true_path ? log.truth_poses[k].pose : res.trajectory[j].pose;
    out.push_back({{p.x, p.y}, o->rssi_dbm, travelled - at_last});
    at_last = travelled;
  }
  return out;
}

double log_likelihood(const std::vector<Packet>& packets, const Eigen::Vector2d& mote, const core::slam::RangeOnlySlamConfig& cfg,
                      bool tracked) {
  double ll = 0.0, mu = 0.0;
  core::slam::ShadowingVariance var(cfg.sigma_db, 2.0);
  for (std::size_t k = 0; k < packets.size(); ++k) {
    const Packet& q = packets[k];
    const double e = q.rssi_dbm - (cfg.path_loss.expected_dbm(std::max((mote - q.robot).norm(), 0.05)) -
                                   cfg.walls.loss_db(q.robot, mote));
    if (!tracked) {
      const double rho = k == 0 ? 0.0 : std::exp(-q.moved_m / 1.0);
      if (rho > core::slam::kMaxShadowingCorrelation) continue;
      const double v = cfg.sigma_db * cfg.sigma_db * (1.0 + rho) / (1.0 - rho);
      ll += -0.5 * e * e / v - 0.5 * std::log(v);
      continue;
    }
    if (k > 0) {
      const double rho = std::exp(-q.moved_m / 2.0);
      var.predict(rho);
      mu *= rho;
    }
    const double s = var.innovation_variance(), nu = e - mu;
    ll += -0.5 * nu * nu / s - 0.5 * std::log(s);
    mu += var.gain() * nu;
    var.update();
  }
  return ll;
}

// The best place for a log-likelihood f(place) on a 0.1 m grid over the bounds, and its value.
template <class F>
std::pair<Eigen::Vector2d, double> best_place(const core::slam::EnvironmentBounds& b, F&& f) {
  double best = -1e300;
  Eigen::Vector2d at(0, 0);
  for (double x = b.min_x + 0.05; x < b.max_x; x += 0.1)
    for (double y = b.min_y + 0.05; y < b.max_y; y += 0.1)
      if (const double l = f(Eigen::Vector2d(x, y)); l > best) {
        best = l;
        at = {x, y};
      }
  return {at, best};
}

// The filter's own model of all the packets (RangeOnlySlam's decorrelation rule, RingParticleFilter's likelihood).
core::slam::LikelihoodGrid filter_grid(const std::vector<Packet>& packets, const core::slam::RangeOnlySlamConfig& cfg) {
  core::slam::RingParticleFilterConfig pf = cfg.particle_filter;
  pf.track_shadowing = cfg.track_shadowing;
  pf.independent_noise_db = cfg.independent_noise_db;
  core::slam::RingParticleFilter filter(pf, cfg.bounds, core::slam::MeasurementDomain::kDb, cfg.path_loss,
                                        core::ranging::CalibrationTable::analytic(cfg.path_loss, cfg.sigma_db),
                                        cfg.sigma_db, cfg.walls);
  double since_used_m = 0.0;
  bool first = true;
  for (const Packet& q : packets) {
    since_used_m += q.moved_m;
    const double rho = first ? 0.0 : std::exp(-since_used_m / cfg.shadowing_decorrelation_m);
    if (rho > core::slam::kMaxShadowingCorrelation) continue;
    core::slam::RingMeasurement m;
    m.robot_xy = q.robot;
    m.rssi_dbm = q.rssi_dbm;
    m.shadowing_rho = rho;
    m.noise_variance_scale = (1.0 + rho) / (1.0 - rho);
    filter.add_evidence(m);
    since_used_m = 0.0;
    first = false;
  }
  return filter.likelihood_grid();
}

int usage(const char* argv0) {
  std::fprintf(stderr,
               "usage: %s [--runs N] [--first-seed N] [--sigma S] [--threshold M] [--tracked 0|1] "
               "[--scenario office_cosim_walls|office_mission] [--logs DIR] [--outlier-probability P]\n",
               argv0);
  return 2;
}

}  // namespace

int run_benchmark(int argc, char** argv) {
  int runs = 100, first_seed = 0;
  double sigma = 4.0, threshold = 3.0;
  bool tracked_filter = false;
  double outlier_probability = core::slam::RingParticleFilterConfig{}.outlier_probability;
  std::string scenario = "office_cosim_walls", log_dir;
  if (argc % 2 == 0) return usage(argv[0]);
  for (int i = 1; i + 1 < argc; i += 2) {
    const char* flag = argv[i];
    const char* text = argv[i + 1];
    char* end = nullptr;
    const double parsed = std::strtod(text, &end);
    const double v = *text != '\0' && *end == '\0' ? parsed : std::nan("");  // not a number: no flag accepts it
    if (std::strcmp(flag, "--runs") == 0 && v >= 1) runs = static_cast<int>(v);
    else if (std::strcmp(flag, "--first-seed") == 0 && v >= 0) first_seed = static_cast<int>(v);
    else if (std::strcmp(flag, "--sigma") == 0 && v > 0) sigma = v;
    else if (std::strcmp(flag, "--threshold") == 0 && v > 0) threshold = v;
    else if (std::strcmp(flag, "--tracked") == 0 && (v == 0 || v == 1)) tracked_filter = v == 1;
    else if (std::strcmp(flag, "--scenario") == 0 &&
             (std::strcmp(text, "office_cosim_walls") == 0 || std::strcmp(text, "office_mission") == 0))
      scenario = text;
    else if (std::strcmp(flag, "--logs") == 0 && *text != '\0') log_dir = text;
    else if (std::strcmp(flag, "--outlier-probability") == 0 && v > 0 && v < 1) outlier_probability = v;
    else return usage(argv[0]);
  }
  const bench::slam::CoSimSource source(scenario, "scenarios/office.yaml", true,
                                        scenario == "office_mission" ? bench::slam::CoSimSource::Length::kMission
                                                                     : bench::slam::CoSimSource::Length::kExploration);
  std::printf("seed,mote,error_m,est_x,est_y,joined,path,model,best_x,best_y,best_from_truth_m,truth_below_best,estimate_below_best\n");
  for (int run = first_seed; run < first_seed + runs; ++run) {
    const auto seed = static_cast<std::uint64_t>(run);
    const core::slam::ReplayLog log =
        log_dir.empty() ? source.generate(seed, sigma) : bench::slam::cached_or_generated(source, seed, sigma, log_dir);
    core::slam::RangeOnlySlamConfig cfg;
    cfg.sigma_db = sigma;
    cfg.bounds = source.bounds();
    cfg.motion = source.odometry_noise();
    cfg.walls = source.filter_walls();
    cfg.shadowing_decorrelation_m = tracked_filter ? 2.0 : 1.0;
    cfg.track_shadowing = tracked_filter;
    cfg.independent_noise_db = 2.0;
    cfg.initial_pose = log.truth_poses.front().pose;
    cfg.particle_filter.outlier_probability = outlier_probability;
    const core::slam::ReplayResult res = core::slam::run_replay(log, cfg, seed);
    for (const auto& est : res.motes) {
      const auto t = log.truth_motes.at(est.id);
      const Eigen::Vector2d truth(t.x, t.y);
      const double err = (est.mean - truth).norm();
      if (err < threshold) continue;
      for (const bool true_path : {true, false}) {
        const std::vector<Packet> packets = packets_of(log, res, est.id, true_path);
        const auto print = [&](const char* model, const Eigen::Vector2d& at, double best, double at_truth, double at_estimate) {
          std::printf("%d,%d,%.3f,%.2f,%.2f,%d,%s,%s,%.2f,%.2f,%.3f,%.2f,%.2f\n", run, est.id, err, est.mean.x(),
                      est.mean.y(), est.initialised ? 1 : 0, true_path ? "true" : "estimated", model, at.x(), at.y(),
                      (at - truth).norm(), best - at_truth, best - at_estimate);
        };
        for (const bool tracked : {false, true}) {
          const auto ll = [&](const Eigen::Vector2d& p) { return log_likelihood(packets, p, cfg, tracked); };
          const auto [at, best] = best_place(cfg.bounds, ll);
          print(tracked ? "tracked" : "inflated", at, best, ll(truth), ll(est.mean));
        }
        const core::slam::LikelihoodGrid grid = filter_grid(packets, cfg);
        const auto ll = [&](const Eigen::Vector2d& p) { return grid.log_likelihood_at(p.x(), p.y()); };
        const auto [at, best] = best_place(cfg.bounds, ll);
        print("filter", at, best, ll(truth), ll(est.mean));
      }
    }
    std::fflush(stdout);
  }
  return 0;
}

int main(int argc, char** argv) {
  try {
    return run_benchmark(argc, argv);
  } catch (const std::exception& e) {  // e.g. scenarios/office.yaml not found: run from the project root
    std::fprintf(stderr, "bench_far_motes: %s\n", e.what());
    return 1;
  }
}
