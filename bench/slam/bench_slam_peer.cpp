// This project's range-only SLAM side by side with a peer, MRPT's Rao-Blackwellised particle filter over a
// beacon map (mrpt_rbpf.hpp), on the same logs. Per log family and filter: logs, true beacons, beacons mapped,
// mean and RMS error of the mapped beacons against the truth (pooled over the family's logs), CPU seconds per
// log. One CSV row per (log, filter) first, then the summary table (Markdown).
//
// The families (each seed's log cached in --logs DIR when given, log_cache.hpp):
//   office_rssi            `smartobj run scenarios/office.yaml --seed N` exported whole (replay.csv): the
//                          CC2420's RSSI, odometry, compass headings, camera fixes and exclusions;
//   office_gaussian_range  the same office, its radio also ranging (UWB-like: 0.1 m + 2 % of the distance,
//                          2 % outliers up to 5 m, ranges 5 % long), the robot's filter of the gaussian_range kind;
//   office_table           the same radio with no scale error, the robot's filter of the table kind (the same
//                          sigma, as a table);
//   yard_gaussian_range    bench_range_sensors' yard (synthetic_source.hpp): 60 m x 40 m, beacons 20-65 m away,
//                          ranges 5 % long, 0.1 m noise, 2 % outliers up to 10 m, odometry of the filters' model;
//   yard_ideal             the same yard with an ideal ranging radio: no outliers, no scale error.
// The filters:
//   ours_full       (office_rssi) the export as `smartobj replay` reads it: everything it carries;
//   ours            odometry and packets only (and, for the RSSI office, the walls the export names);
//   ours_no_walls   (office_rssi) odometry and packets, the walls not told;
//   ours_nominal    (range families) odometry and packets, the ranges' scale and bias not estimated: the nominal
//                   calibration taken as exact, as MRPT takes it;
//   mrpt_mc         odometry and packets, as ranges with the sensor's range sigma (mrpt_rbpf.hpp), a new beacon
//                   inserted as a ring of Monte-Carlo samples (MRPT's default);
//   mrpt_sog        the same, a new beacon inserted as a ring of Gaussians (sum of Gaussians);
//   ..._told_scale  (with --told-scale, the families with a scale error) the same with the ranges divided by the
//                   radio's true scale (1 + 0.05): MRPT cannot estimate a scale; what it does when it is given it.
// A beacon counts as mapped by this project's filter when it is initialised, by MRPT when its position PDF's
// largest sigma is at most particle_filter.max_spread_m (1 m), the limit this project's initialiser converges to.
// Both filters take every setting from the log's meta rows (apply_replay_meta) and start from its start pose.
// Deterministic for a seed: the same logs, the same figures (CPU seconds aside).
//
//   bench_slam_peer [--seeds N] [--first-seed N] [--particles N] [--samples-per-metre N] [--told-scale]
//                   [--logs DIR] [--family NAME]...
#include <time.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/slam/log_cache.hpp"
#include "bench/slam/mrpt_rbpf.hpp"
#include "bench/slam/run_export_source.hpp"
#include "bench/slam/synthetic_source.hpp"
#include "core/ranging/calibration_table.hpp"
#include "core/slam/replay_assumptions.hpp"
#include "core/slam/replay_meta.hpp"
#include "core/slam/replay_run.hpp"
#include "sim/scenario/scenario.hpp"

namespace {

using namespace smartobj;
using core::slam::ReplayLog;
using core::slam::RangeOnlySlamConfig;

constexpr double kRadioScale = 0.05;  // the office's ranging radio's scale error, as the yard's

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The office's radio ranging as well as it receives: UWB-like two-way ranging on every frame.
void give_ranging_radio(sim::scenario::Scenario& s, core::ranging::RangeSensorKind kind, double scale,
                        const std::string& table) {
  s.radio.ranging.enabled = true;
  s.radio.ranging.sigma_m = 0.1;
  s.radio.ranging.sigma_per_m = 0.02;
  s.radio.ranging.outlier_probability = 0.02;
  s.radio.ranging.outlier_max_m = 5.0;
  s.radio.ranging.scale = scale;
  s.slam.sensor.kind = kind;
  s.slam.sensor.sigma_m = 0.1;
  s.slam.sensor.sigma_per_m = 0.02;
  if (kind == core::ranging::RangeSensorKind::kTable) s.slam.calibration_file = table;
}

// The table sensor's calibration: the same sigma as gaussian_range's 0.1 m + 2 % of the distance, as rows.
std::string write_range_table(const std::string& dir) {
  std::filesystem::create_directories(dir);
  const std::string path = (std::filesystem::path(dir) / "bench_slam_peer_range_sigma.csv").string();
  std::ofstream(path) << "distance_m,sigma_m\n0,0.1\n10,0.3\n20,0.5\n40,0.9\n80,1.7\n";
  return path;
}

struct Family {
  std::string name;
  std::unique_ptr<bench::slam::SlamDataSource> source;
  bool rssi = false;      // RSSI office: the walls and full variants apply
  bool synthetic = false; // a synthetic source's log has no meta: the bench writes it (as bench_range_sensors sets)
  double radio_scale = 0.0;  // the ranging radio's true scale error (not told to either filter)
};

// The synthetic yard's log made self-describing: the filter settings bench_range_sensors gives, as meta rows in
// place of the generator's few (its sigma_db row is the RSSI generator's, 0 for ranges).
void describe_yard(ReplayLog& log, const bench::slam::SlamDataSource& source, std::uint64_t seed) {
  if (log.find_meta("start_pose")) return;  // described already (read back from the cache)
  std::erase_if(log.meta, [](const core::slam::MetaRow& m) { return m.key != "source"; });
  RangeOnlySlamConfig c;
  c.bounds = source.bounds();
  c.motion = source.odometry_noise();
  c.initial_pose = log.truth_poses.front().pose;
  c.sensor.kind = core::ranging::RangeSensorKind::kGaussianRange;
  core::slam::write_slam_meta(log, c, seed);
}

struct Score {
  int beacons = 0;
  int mapped = 0;
  std::vector<double> errors;
  double cpu_s = 0.0;
  double pose_error_m = NAN;  // the final robot position's error
  std::string failure;  // the peer aborted
};

double final_position_error(const ReplayLog& log, const core::common::Pose2D& end) {
  if (log.truth_poses.empty()) return NAN;
  const auto& t = log.truth_poses.back().pose;
  return std::hypot(end.x - t.x, end.y - t.y);
}

template <class Estimates>
void score(const ReplayLog& log, const Estimates& mapped, Score& s) {
  s.beacons = static_cast<int>(log.truth_motes.size());
  for (const auto& [id, truth] : log.truth_motes) {
    const auto it = mapped.find(id);
    if (it == mapped.end()) continue;
    ++s.mapped;
    s.errors.push_back(std::hypot(it->second.x - truth.x, it->second.y - truth.y));
  }
}

struct Config {
  RangeOnlySlamConfig slam;
  std::uint64_t seed = 1;
};

Config config_of(const ReplayLog& log) {
  Config c;
  if (const auto given = core::slam::apply_replay_meta(log, c.slam)) c.seed = *given;
  core::slam::complete_replay_config(log, c.slam);
  return c;
}

Score run_ours(const ReplayLog& log, const Config& c) {
  Score s;
  const double t0 = cpu_seconds();
  const core::slam::ReplayResult r = core::slam::run_replay(log, c.slam, c.seed);
  s.cpu_s = cpu_seconds() - t0;
  s.pose_error_m = final_position_error(log, r.final_pose);
  std::map<std::uint16_t, core::common::Point2D> mapped;
  for (const auto& m : r.motes)
    if (m.initialised) mapped[m.id] = {m.mean.x(), m.mean.y()};
  score(log, mapped, s);
  return s;
}

struct PeerOptions {
  int particles = 20;
  unsigned samples_per_metre = 1000;
};

// mapped: a beacon whose position PDF's largest sigma is within the convergence limit the project's initialiser
// applies (particle_filter.max_spread_m, the log's), whatever form MRPT holds it in.
Score run_mrpt(const ReplayLog& log, const Config& c, const PeerOptions& peer, bool monte_carlo, double range_divisor) {
  bench::slam::MrptRbpfSettings m;
  m.particles = peer.particles;
  m.monte_carlo = monte_carlo;
  m.samples_per_metre = peer.samples_per_metre;
  m.seed = c.seed;
  m.start = c.slam.initial_pose;
  m.motion = c.slam.motion;
  m.path_loss = c.slam.path_loss;
  const core::ranging::CalibrationTable table =
      c.slam.calibration ? *c.slam.calibration : core::ranging::CalibrationTable::analytic(c.slam.path_loss, c.slam.sigma_db);
  const core::ranging::RangeSensorModel sensor = c.slam.sensor;
  // The range sigma the project's filter is told, at the read range: the range kinds' model, or for RSSI the range
  // sigma its log-normal shadowing implies (the calibration table, analytic from sigma_db unless the log gives one).
  if (sensor.measures_range()) m.range_sigma = [sensor, table](double r) { return sensor.range_sigma(r, table); };
  else m.range_sigma = [table](double r) { return table.sigma_at(r); };
  ReplayLog scaled = log;
  if (range_divisor != 1.0)
    for (auto& e : scaled.events)
      if (auto* r = std::get_if<core::slam::RangeRecord>(&e)) r->range_m /= range_divisor;
  Score s;
  const double t0 = cpu_seconds();
  try {
    const bench::slam::MrptRbpfResult r = bench::slam::run_mrpt_rbpf(scaled, m);
    s.cpu_s = cpu_seconds() - t0;
    s.pose_error_m = final_position_error(log, r.final_pose);
    std::map<std::uint16_t, core::common::Point2D> mapped;
    for (const auto& [id, b] : r.beacons)
      if (b.max_sigma_m <= c.slam.particle_filter.max_spread_m) mapped[id] = b.mean;
    score(log, mapped, s);
  } catch (const std::exception& e) {
    s.cpu_s = cpu_seconds() - t0;
    s.beacons = static_cast<int>(log.truth_motes.size());
    s.failure = e.what();
    for (char& ch : s.failure)
      if (ch == '\n' || ch == ',') ch = ' ';
  }
  return s;
}

struct Total {
  int logs = 0, beacons = 0, mapped = 0, failures = 0;
  std::vector<double> errors;
  double cpu_s = 0.0;
  void add(const Score& s) {
    ++logs;
    beacons += s.beacons;
    mapped += s.mapped;
    failures += !s.failure.empty();
    errors.insert(errors.end(), s.errors.begin(), s.errors.end());
    cpu_s += s.cpu_s;
  }
};

int usage() {
  std::fprintf(stderr,
               "usage: bench_slam_peer [--seeds N] [--first-seed N] [--particles N] [--samples-per-metre N] "
               "[--told-scale] [--logs DIR] [--family office_rssi|office_gaussian_range|office_table|yard_gaussian_range|yard_ideal]...\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 5, first = 1;
  PeerOptions peer;
  bool told_scale = false;
  std::string logs;
  std::vector<std::string> only;
  for (int i = 1; i < argc; ++i) {
    const bool more = i + 1 < argc;
    if (!std::strcmp(argv[i], "--seeds") && more) seeds = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--first-seed") && more) first = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--particles") && more) peer.particles = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--samples-per-metre") && more) peer.samples_per_metre = static_cast<unsigned>(std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--told-scale")) told_scale = true;
    else if (!std::strcmp(argv[i], "--logs") && more) logs = argv[++i];
    else if (!std::strcmp(argv[i], "--family") && more) only.emplace_back(argv[++i]);
    else return usage();
  }
  if (seeds < 1 || peer.particles < 1 || peer.samples_per_metre < 1) return usage();
  try {
    using Kind = core::ranging::RangeSensorKind;
    const std::string table = write_range_table(logs.empty() ? std::filesystem::temp_directory_path().string() : logs);
    std::vector<Family> families;
    families.push_back(
        {"office_rssi", std::make_unique<bench::slam::RunExportSource>("office_rssi", "scenarios/office.yaml"), true});
    families.push_back({"office_gaussian_range", std::make_unique<bench::slam::RunExportSource>(
        "office_gaussian_range", "scenarios/office.yaml",
        [&](sim::scenario::Scenario& s) { give_ranging_radio(s, Kind::kGaussianRange, kRadioScale, table); }),
        false, false, kRadioScale});
    families.push_back({"office_table", std::make_unique<bench::slam::RunExportSource>(
        "office_table", "scenarios/office.yaml",
        [&](sim::scenario::Scenario& s) { give_ranging_radio(s, Kind::kTable, 0.0, table); })});
    families.push_back({"yard_gaussian_range",
                        std::make_unique<bench::slam::SyntheticSource>(bench::slam::yard_ranging_config()), false, true,
                        bench::slam::yard_ranging_config().ranging.scale});
    auto ideal = bench::slam::yard_ranging_config();
    ideal.name = "yard_ideal";
    ideal.ranging.outlier_probability = 0.0;
    ideal.ranging.scale = 0.0;
    families.push_back({"yard_ideal", std::make_unique<bench::slam::SyntheticSource>(ideal), false, true, 0.0});
    for (const std::string& name : only) {
      bool known = false;
      for (const auto& f : families) known |= f.name == name;
      if (!known) {
        std::fprintf(stderr, "--family %s: no such family\n", name.c_str());
        return usage();
      }
    }
    std::printf("family,seed,filter,beacons,mapped,mean_error_m,final_pose_error_m,cpu_s,failure\n");
    std::vector<std::pair<std::string, std::map<std::string, Total>>> totals;
    for (const Family& f : families) {
      if (!only.empty() && std::find(only.begin(), only.end(), f.name) == only.end()) continue;
      auto& by_filter = totals.emplace_back(f.name, std::map<std::string, Total>{}).second;
      for (int k = 0; k < seeds; ++k) {
        const auto seed = static_cast<std::uint64_t>(first + k);
        ReplayLog whole = logs.empty() ? f.source->generate(seed, 0.0)
                                       : bench::slam::cached_or_generated(*f.source, seed, 0.0, logs,
                                                                          bench::slam::LogContent::kWhole);
        if (f.synthetic) describe_yard(whole, *f.source, seed);
        ReplayLog ranges = whole;
        bench::slam::keep_ranges_only(ranges);
        const Config c = config_of(ranges);
        std::vector<std::pair<std::string, Score>> rows;
        if (f.rssi) rows.emplace_back("ours_full", run_ours(whole, config_of(whole)));
        rows.emplace_back("ours", run_ours(ranges, c));
        if (f.rssi) {
          Config no_walls = c;
          no_walls.slam.walls = {};
          rows.emplace_back("ours_no_walls", run_ours(ranges, no_walls));
        } else {
          Config nominal = c;  // as MRPT takes the ranges: the nominal calibration exact
          nominal.slam.self_calibration.range_scale_sigma = nominal.slam.self_calibration.range_bias_sigma_m = 0.0;
          rows.emplace_back("ours_nominal", run_ours(ranges, nominal));
        }
        for (const bool mc : {true, false}) {
          const std::string name = mc ? "mrpt_mc" : "mrpt_sog";
          rows.emplace_back(name, run_mrpt(ranges, c, peer, mc, 1.0));
          if (f.radio_scale != 0.0 && told_scale) rows.emplace_back(name + "_told_scale", run_mrpt(ranges, c, peer, mc, 1.0 + f.radio_scale));
        }
        for (const auto& [filter, s] : rows) {
          double mean = 0.0;
          for (double e : s.errors) mean += e / static_cast<double>(s.errors.size());
          std::printf("%s,%llu,%s,%d,%d,%.4f,%.4f,%.3f,%s\n", f.name.c_str(), static_cast<unsigned long long>(seed),
                      filter.c_str(), s.beacons, s.mapped, s.errors.empty() ? NAN : mean, s.pose_error_m, s.cpu_s,
                      s.failure.c_str());
          by_filter[filter].add(s);
        }
        std::fflush(stdout);
      }
    }
    std::printf("\n| family | filter | logs | beacons | mapped | mean error (m) | RMS error (m) | CPU s / log | aborted |\n"
                "|---|---|---|---|---|---|---|---|---|\n");
    for (const auto& [family, by_filter] : totals)
      for (const auto& [filter, t] : by_filter) {
        double mean = 0.0, ms = 0.0;
        for (double e : t.errors) {
          mean += e / static_cast<double>(t.errors.size());
          ms += e * e / static_cast<double>(t.errors.size());
        }
        std::printf("| %s | %s | %d | %d | %d | %.2f | %.2f | %.2f | %d |\n", family.c_str(), filter.c_str(), t.logs,
                    t.beacons, t.mapped, t.errors.empty() ? NAN : mean, t.errors.empty() ? NAN : std::sqrt(ms),
                    t.cpu_s / t.logs, t.failures);
      }
    std::printf("# MRPT: %d RBPF particles, %u Monte-Carlo samples per metre of a new beacon's range\n", peer.particles,
                peer.samples_per_metre);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_slam_peer: %s\n", e.what());
    return 1;
  }
  return 0;
}
